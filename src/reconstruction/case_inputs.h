#pragma once
// The inputs of a case as files and choices (what the CLI's options and a studio project name), before
// anything is read. loadCase() reads and checks them and makes the Case.

#include <optional>
#include <string>
#include <vector>

#include "forensic/dowel.h"
#include "methods/reconstruction_method.h"
#include "methods/reconstructor.h"
#include "methods/template_free.h"

namespace likeness::reconstruction {

// One face per depth table: a label ("obese") and a table id ("rhine:american-caucasian:male:obese").
struct VariantChoice {
    std::string name;
    std::string table;
    bool operator==(const VariantChoice&) const = default;
};

// The variants for the builds or age groups `groups` of `table` (its last part replaced), or for the explicit
// table ids `tables` when given: each named by its group (forensic::tableLabel), or by its id where two
// share a label.
std::vector<VariantChoice> variantChoices(const std::string& table, const std::vector<std::string>& groups,
                                          const std::vector<std::string>& tables = {});

struct CaseInputs {
    std::string skull;                           // mesh, any supported format
    double skullScale = 1.0;                     // its units -> mm
    std::string dowels;                          // likeness-dowels/1 file; or, when empty, `dowelSet`
    std::optional<forensic::DowelSet> dowelSet;  // dowels given inline (a project's)
    std::string projectPath;                     // the project they come from, for the report
    std::vector<VariantChoice> variants;         // at least one
    std::string fill = "none";                   // missing depths: none, nearest-build, nearest-age-group
    std::vector<std::string> tableFiles;         // the user's depth-table CSVs, loaded after the shipped tables
    methods::Method method = methods::Method::HSpline;
    std::string templateHead = "ict";  // a template_library.h name or a likeness-template/1 file (the H-spline fit)
    std::string sampleDir;             // where the library's cgal template lies (empty: $LIKENESS_SAMPLE_DIR)
    // The H-spline's statistical prior: "modes" (the template's identity modes, when it has them) or
    // "none" (the template alone); how many modes (-1: all the template has).
    std::string prior = "modes";
    int modeCount = -1;
    methods::ReconstructionOptions hspline;
    std::string network;  // template-free: reference network file; empty: the catalogue's
    methods::TemplateFreeOptions templateFree;
    std::vector<std::vector<Vec3>> cylinderOutlines;  // cylinder: hole outlines, skull points (mm)
};

// The sample case: `sampleDir`/skull.ply and template.json (tools/setup.sh prepares them), the dowels of
// assets/cases/cgal-skull/dowels.json and Rhine's American Caucasian male builds (emaciated, normal, obese).
CaseInputs sampleCaseInputs(const std::string& sampleDir);

}  // namespace likeness::reconstruction
