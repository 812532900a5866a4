#pragma once
// A document made from a case on disk (a skull, a dowel file, a template head and the depth tables the
// reconstruct command uses), and the sample case: what the studio opens first, what the tests refit and
// what `likeness project new` writes.

#include <string>
#include <vector>

#include "studio/document.h"

namespace likeness::studio {

struct CaseFiles {
    std::string skull;                                                   // mesh, any supported format
    double skullScale = 1.0;                                             // its units -> mm
    std::string dowels;                                                  // likeness-dowels/1
    std::string templateHead;                                            // likeness-template/1
    std::string table = "rhine:american-caucasian:male:normal";          // the active variant's table
    std::vector<std::string> groups = {"emaciated", "normal", "obese"};  // one variant per group of `table`
};

// The case as a document: the skull loaded, the dowels snapped onto it (directions and depths as the file
// gives them), one variant per group (active: the table's own group when listed, else the first), the skull
// oriented from the landmarks when they allow, and steps 1 (Skull) and 2 (Dowels) complete, at step 3 (Fit).
// Throws Error for an unreadable file, a dowel that misses the skull or an unknown table.
Document documentFromCase(const CaseFiles& files);

// The sample case: `sampleDir`/skull.ply and template.json (tools/setup.sh prepares them) with the dowels
// of assets/cases/cgal-skull/dowels.json and Rhine's American Caucasian male builds.
CaseFiles sampleCase(const std::string& sampleDir);

}  // namespace likeness::studio
