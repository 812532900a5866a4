#pragma once
// A case: what a reconstruction is a pure function of — the skull, its placed dowels, one depth set per
// variant, the method and its options — and the files each came from, for the report's input digests. The
// CLI, the studio, `likeness project` and the benchmarks all build one (loadCase, or the studio's document
// from its project) and reconstruct it through makeMethod().

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "forensic/depth_lookup.h"
#include "forensic/dowel.h"
#include "forensic/skull_model.h"
#include "methods/reconstruction_method.h"
#include "methods/reconstructor.h"
#include "methods/template_free.h"
#include "methods/template_head.h"

namespace likeness::reconstruction {

// One variant's depths: a depth per dowel, where each came from, and the fills the table needed.
struct DepthVariant {
    std::string name;                   // label in node, file and report names ("obese")
    std::string tableId;                // the resolved table id
    std::vector<double> depths;         // per dowel, mm
    std::vector<std::string> sources;   // per dowel: "dowel file" or the table id the depth came from
    std::vector<std::optional<int>> n;  // per dowel, the table cell's N (none for a dowel's own depth)
    std::vector<forensic::DepthFill> fills;
};

struct Case {
    std::string skullPath;                              // the skull mesh file
    std::shared_ptr<const forensic::SkullModel> skull;  // mm
    std::string dowelsPath;                             // the dowel file; empty when the dowels come from a project
    std::string projectPath;                            // the studio project the case was made from; empty otherwise
    forensic::DowelSet dowels;                          // placed on the skull: bases snapped, every direction resolved
    std::vector<double> snapMm;                         // per dowel: how far its base moved onto the skull
    std::vector<DepthVariant> variants;                 // at least one
    std::string fillPolicy = "none";                    // forensic::FillPolicy name
    std::vector<std::string> tableFiles;                // the user's depth-table CSVs

    methods::Method method = methods::Method::HSpline;
    // The H-spline fit (seed 002).
    std::string templatePath;
    std::shared_ptr<const methods::TemplateHead> templateHead;
    std::string prior = "modes";  // "modes" or "none" (CaseInputs::prior)
    int modeCount = -1;
    methods::ReconstructionOptions hspline;
    // The template-free method (seed 000): the reference network file (the catalogue's by default).
    std::string networkPath;
    methods::TemplateFreeOptions templateFree;
    // The cylinder method (seed 001): the user's hole outlines, closed polygons of skull points (mm).
    std::vector<std::vector<Vec3>> cylinderOutlines;
};

}  // namespace likeness::reconstruction
