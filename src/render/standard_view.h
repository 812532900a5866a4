#pragma once
// The standard views of a head and the anatomical frame they are taken in. As in `likeness snapshot`
// and `likeness place --frame`: the anatomical frame has +X towards the subject's left, +Y up and +Z
// anterior; "front" looks at the face from in front (the subject's left on the right of the image),
// "left" at the subject's left side, "top" down on the crown with the face towards the top of the image,
// and "three-quarter" from in front and to the subject's left, 45° round (snapshot's "oblique").

#include <string>
#include <string_view>

#include "core/anatomical_frame.h"
#include "core/types.h"

namespace likeness::render {

enum class StandardView { Front, Back, Left, Right, Top, ThreeQuarter };

// "front", "back", "left", "right", "top", "three-quarter" (also "oblique"). Throws Error listing them.
StandardView standardViewNamed(std::string_view name);
std::string_view standardViewName(StandardView view);

// Where the eye is seen from the target (unit) and the image's up direction, for `view` in `frame`.
struct ViewDirection {
    Vec3 toEye;
    Vec3 up;
};
ViewDirection viewDirection(StandardView view, const AnatomicalFrame& frame = {});

}  // namespace likeness::render
