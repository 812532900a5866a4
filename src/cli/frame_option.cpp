#include "cli/frame_option.h"

#include <cmath>

#include "core/error.h"

namespace likeness::cli {

Mat3 parseFrameOption(const std::string& text) {
    Mat3 R = Mat3::Zero();
    int row = 0;
    std::size_t i = 0;
    while (i < text.size() && row < 3) {
        double sign = 1.0;
        if (text[i] == '-' || text[i] == '+') sign = text[i++] == '-' ? -1.0 : 1.0;
        if (i >= text.size() || text[i] < 'x' || text[i] > 'z')
            throw Error("--frame: expected three signed axes like \"x,-z,y\", got \"" + text + "\"");
        R(row++, text[i++] - 'x') = sign;
        if (i < text.size() && text[i] == ',') ++i;
    }
    if (row != 3 || i != text.size() || std::abs(std::abs(R.determinant()) - 1.0) > 1e-9)
        throw Error("--frame: expected three distinct signed axes like \"x,-z,y\", got \"" + text + "\"");
    if (R.determinant() < 0)
        throw Error("--frame \"" + text + "\" mirrors the skull; a rigid frame keeps the handedness");
    return R;
}

}  // namespace likeness::cli
