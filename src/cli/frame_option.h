#pragma once
// The --frame option of `likeness place` and `likeness render`: which skull axes are the anatomical ones.

#include <string>

#include "core/types.h"

namespace likeness::cli {

// "a,b,c": the signed skull axes that become the anatomical X (subject's left), Y (up) and Z (anterior),
// e.g. "x,z,-y" for a skull lying face towards -Y with the crown towards +Z. Returns the rotation
// anatomical = R × skull. Throws Error for malformed text, repeated axes or a mirroring frame.
Mat3 parseFrameOption(const std::string& text);

}  // namespace likeness::cli
