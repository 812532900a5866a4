#pragma once
// A case's reconstruction method, set up (the one place the CLI, the studio, `likeness project` and the
// benchmarks make it), and the pieces of that set-up the studio's document reuses.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "methods/cylinder_frame.h"
#include "methods/cylinder_method.h"
#include "methods/reconstruction_method.h"
#include "methods/template_head.h"
#include "reconstruction/case.h"

namespace likeness::reconstruction {

// The template's landmark parameters by name: the (u,v) each named dowel pulls.
std::map<std::string, Vec2> landmarkParameters(const methods::TemplateHead& head);

// The cylinder options for the user's outlines (skull points) in `frame`: each point's (θ, h), θ unwrapped
// along the outline so that one crossing θ = ±π stays one polygon.
methods::CylinderOptions cylinderOptions(const methods::CylinderFrame& frame,
                                         const std::vector<std::vector<Vec3>>& outlines);

// The H-spline options with the statistical prior `prior` ("modes": the template's identity modes, the first
// `modeCount` or all when negative; "none", or a template without modes: no prior).
methods::ReconstructionOptions withPrior(methods::ReconstructionOptions options, const methods::TemplateHead& head,
                                         const std::string& prior, int modeCount);

// The method of `c`, set up on its skull and dowels (the H-spline aligned with the first variant's depths).
// Throws Error when the set-up cannot be made (see each method).
std::unique_ptr<methods::ReconstructionMethod> makeMethod(const Case& c);

// One face per variant of `c`, in order.
std::vector<methods::MethodFace> reconstructVariants(const Case& c, methods::ReconstructionMethod& method);

}  // namespace likeness::reconstruction
