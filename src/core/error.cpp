#include "core/error.h"

namespace likeness {

void throwFileError(const std::string& file, const std::string& what) { throw Error(file + ": " + what); }

}  // namespace likeness
