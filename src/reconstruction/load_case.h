#pragma once
// Reading and checking a case's inputs: the depth tables first (an unknown id fails before any heavy work),
// then the skull, the dowels snapped onto it, a depth per dowel per variant and the method's own files.

#include <string>
#include <vector>

#include "forensic/depth_lookup.h"
#include "forensic/dowel.h"
#include "forensic/tissue_depth_library.h"
#include "reconstruction/case.h"
#include "reconstruction/case_inputs.h"

namespace likeness::reconstruction {

// The shipped tables (assets/tissue-depth) and then the user's CSVs. Throws Error naming a bad file.
forensic::TissueDepthLibrary depthLibrary(const std::vector<std::string>& tableFiles);

// A depth per dowel from table `tableId`: a dowel's own depth_mm where it has one, else the table's value
// for its name (`options` give the fill policy and the catalogue). `context` names the dowels' origin in
// errors. Throws Error for an unnamed dowel without a depth, or a missing value the policy cannot fill.
DepthVariant depthVariant(const forensic::TissueDepthLibrary& library, const VariantChoice& choice,
                          const std::vector<forensic::Dowel>& dowels, const forensic::DepthLookupOptions& options,
                          const std::string& context);

// The cheap checks of `inputs`, made before anything heavy is read: every variant's table resolves (in the
// shipped tables and the user's CSVs) and the fill policy is known. Returns the library. Throws Error.
forensic::TissueDepthLibrary checkTables(const CaseInputs& inputs);

// The case for `inputs`. Logs a warning per doubtful dowel (forensic::validateDowels, with the first
// variant's depths). Throws Error naming the file and what is wrong.
Case loadCase(const CaseInputs& inputs);

}  // namespace likeness::reconstruction
