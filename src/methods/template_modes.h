#pragma once
// The identity modes of a morphable head model carried onto a template built from its mean mesh: each
// mode's vertex displacements are taken to the template frame (the landmarks' rotation and scale) and
// projected onto the template's H-spline with the fit's own parameterisation (head_modes.h).

#include <vector>

#include "forensic/skin_landmarks.h"
#include "methods/head_modes.h"
#include "methods/template_head.h"

namespace likeness::methods {

// Displacements in the mesh's frame and units -> the template frame, mm (scale and rotation).
std::vector<std::vector<Vec3>> modesInTemplateFrame(const forensic::HeadTransform& transform,
                                                    std::vector<std::vector<Vec3>> sourceModes);

// `localModes[k][i]`: mode k's displacement of vertex i of build.mesh, template frame. Throws Error when a
// mode's vertex count is not the mesh's.
HeadModes templateModes(const TemplateBuild& build, const std::vector<std::vector<Vec3>>& localModes,
                        const ModeProjectionOptions& options = {});

// How well the projected modes reproduce the model's own: at each vertex of `mesh` (template frame) inside
// `face`, the vertex's closest point on the surface, the modes' displacement there against the vertex's.
struct ModeFidelity {
    int vertices = 0;
    std::vector<double> rmsErrorMm;  // per mode: rms |basis(uv) e_k - mode_k(vertex)|
    std::vector<double> rmsModeMm;   // per mode: rms |mode_k(vertex)|
};
ModeFidelity modeFidelity(const spline::HierarchicalSurface& surface, const HeadModes& modes,
                          const mesh::TriangleMesh& mesh, const std::vector<std::vector<Vec3>>& localModes,
                          const FaceBox& face);

}  // namespace likeness::methods
