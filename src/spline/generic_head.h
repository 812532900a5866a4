#pragma once
// A generic closed head-like H-spline (level 0 only): an ellipsoidal skull cap on a neck, u around
// the vertical axis, v from the neck (v = 0) to the crown (v = 1). Used by `likeness demo`, the
// tests and the benchmarks until a template is built from a real head mesh.
//
// Axes (mm): +Y up, +Z anterior (the face), +X the subject's left. u = 0 is at the back of the
// head, u = 0.5 at the front; du x dv points outward.

#include <functional>
#include <utility>

#include "spline/hierarchical_surface.h"

namespace likeness::spline {

struct GenericHeadOptions {
    int cellsU = 16;          // knot cells around
    int cellsV = 12;          // knot cells from neck to crown
    double width = 150.0;     // head breadth (x), mm
    double length = 190.0;    // head length (z), mm
    double height = 220.0;    // head height above the chin (y), mm
    double neckLength = 80.0; // neck below the head, mm
    double neckFraction = 0.25;  // share of v taken by the neck
};

HierarchicalSurface makeGenericHead(const GenericHeadOptions& options = {});

// A shape given as a height field over a surface: the point S(u,v) + height(u,v) N(u,v) and its
// unit normal (by central differences of the displaced point, step 1e-5 in u and v). Used to make
// demo, test and benchmark targets with consistent positions and tangent planes.
std::pair<Vec3, Vec3> displacedPoint(const HierarchicalSurface& surface,
                                     const std::function<double(double, double)>& height, double u, double v);

// Direction of the horizontal ring at angle parameter u (unit vector in the xz plane).
Vec3 headRingDirection(double u);

}  // namespace likeness::spline
