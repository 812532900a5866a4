#include "render/standard_view.h"

#include "core/error.h"

namespace likeness::render {

StandardView standardViewNamed(std::string_view name) {
    if (name == "front") return StandardView::Front;
    if (name == "back") return StandardView::Back;
    if (name == "left") return StandardView::Left;
    if (name == "right") return StandardView::Right;
    if (name == "top") return StandardView::Top;
    if (name == "three-quarter" || name == "oblique") return StandardView::ThreeQuarter;
    throw Error("unknown view '" + std::string(name) + "' (front, back, left, right, top, three-quarter)");
}

std::string_view standardViewName(StandardView view) {
    switch (view) {
        case StandardView::Front:
            return "front";
        case StandardView::Back:
            return "back";
        case StandardView::Left:
            return "left";
        case StandardView::Right:
            return "right";
        case StandardView::Top:
            return "top";
        case StandardView::ThreeQuarter:
            return "three-quarter";
    }
    return "front";
}

ViewDirection viewDirection(StandardView view, const AnatomicalFrame& frame) {
    const Vec3 up = frame.up(), anterior = frame.anterior(), left = frame.left();
    switch (view) {
        case StandardView::Front:
            return {anterior, up};
        case StandardView::Back:
            return {-anterior, up};
        case StandardView::Left:
            return {left, up};
        case StandardView::Right:
            return {-left, up};
        case StandardView::Top:
            return {up, anterior};
        case StandardView::ThreeQuarter:
            return {(anterior + left).normalized(), up};
    }
    return {anterior, up};
}

}  // namespace likeness::render
