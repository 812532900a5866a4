#include "document/case_document.h"

namespace likeness::document {

Document documentFromCase(const project::CaseFiles& files) {
    return Document(project::projectFromCase(files));
}

}  // namespace likeness::document
