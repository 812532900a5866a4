#pragma once
// The camera's ray at a pixel as a raycast query: the studio picks on the skull's and face's ray scenes.

#include "raycast/ray.h"
#include "render/camera.h"

namespace likeness::studio {

// The ray through `pixel` (pixel coordinates of render::Camera), from the near to the far plane, mm.
inline raycast::Ray pickRay(const render::Camera& camera, const Vec2& pixel) {
    const render::ViewRay view = camera.rayThrough(pixel);
    raycast::Ray ray;
    ray.origin = view.origin;
    ray.direction = view.direction;
    ray.tNear = view.tNear;
    ray.tFar = view.tFar;
    return ray;
}

}  // namespace likeness::studio
