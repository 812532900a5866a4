#pragma once
// A document made from a case on disk (project::projectFromCase): what the studio opens first and what the
// tests refit.

#include "document/document.h"
#include "project/project_case.h"

namespace likeness::document {

// The case as a document (project::projectFromCase). Throws Error for an unreadable file, a dowel that
// misses the skull or an unknown table.
Document documentFromCase(const project::CaseFiles& files);

}  // namespace likeness::document
