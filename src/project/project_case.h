#pragma once
// A project as a case: the inputs it names, the H-spline options its fit plan gives, and a project made
// from a case's files (what the studio opens first and `likeness project new` writes).

#include <optional>
#include <string>
#include <vector>

#include "forensic/dowel.h"
#include "methods/reconstructor.h"
#include "project/project.h"
#include "reconstruction/case.h"
#include "reconstruction/case_inputs.h"

namespace likeness::project {

// The H-spline options `plan` gives for a template of `levels` levels and these dowels: data sets by name
// (standard 0, extra 1, vault 2, then the dowels' and the plan's other sets in name order), the plan's steps
// (or the template's default plan, methods::defaultPlan) with each set's levels, extra dowels and tangent
// planes as the plan says; the other options are methods::ReconstructionOptions' defaults.
methods::ReconstructionOptions hsplineOptions(const PlanSpec& plan, int levels,
                                              const std::vector<forensic::Dowel>& dowels);

// The inputs project `p` names (saved at `path`; empty when unsaved): its skull, its dowels inline, the
// variants and the artist's tables, the method, the template and the cylinder outlines. Throws Error when
// it has no skull yet.
reconstruction::CaseInputs caseInputs(const Project& p, const std::string& path);

// Project `p`'s case read from disk: reconstruction::loadCase(caseInputs(p, path)) with the plan's H-spline
// options for the template it loaded. Throws Error naming what is missing or broken.
reconstruction::Case loadProjectCase(const Project& p, const std::string& path);

// The skull's orientation from the named dowels (the face region's front and up), or none when they do not
// give one (too few, or not the landmarks a face region needs).
std::optional<SkullOrientation> orientationFromDowels(const std::vector<forensic::Dowel>& dowels);

// A case on disk, as `likeness project new` and the studio take it.
struct CaseFiles {
    std::string skull;                                                   // mesh, any supported format
    double skullScale = 1.0;                                             // its units -> mm
    std::string dowels;                                                  // likeness-dowels/1
    std::string templateHead;                                            // a template name (template_library.h) or a likeness-template/1 file
    std::string table = "rhine:american-caucasian:male:normal";          // the active variant's table
    std::vector<std::string> groups = {"emaciated", "normal", "obese"};  // one variant per group of `table`
};

// The sample case's files (reconstruction::sampleCaseInputs): the CGAL sample skull and template in
// `sampleDir`, the shipped dowels, Rhine's American Caucasian male builds.
CaseFiles sampleCase(const std::string& sampleDir);

// The case as a project: the dowels snapped onto the skull (directions and depths as the file gives them),
// one variant per group (active: the table's own group when listed, else the first), the skull oriented
// from the landmarks when they allow, and steps 1 (Skull) and 2 (Dowels) complete, at step 3 (Fit). Reads
// every file to check it: throws Error for an unreadable file, a dowel that misses the skull or an unknown
// table.
Project projectFromCase(const CaseFiles& files);

}  // namespace likeness::project
