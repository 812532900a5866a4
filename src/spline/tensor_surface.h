#pragma once
// A single-level uniform bicubic B-spline surface Q(u,v) = B_u P B_v^T (seed 002, equations 4–5)
// over a SurfaceDomain: periodic or open in u, open in v, optionally closed at a crown pole.

#include <vector>

#include "core/types.h"
#include "spline/surface_domain.h"

namespace likeness::spline {

// Position, first partials (per unit u and v, mm) and unit normal at one parameter.
struct SurfacePoint {
    Vec3 position = Vec3::Zero();
    Vec3 du = Vec3::Zero();
    Vec3 dv = Vec3::Zero();
    Vec3 normal = Vec3::Zero();  // du x dv normalised; at the crown pole the limit normal
};

class TensorSurface {
  public:
    TensorSurface() = default;
    // A surface with all control points at the origin.
    explicit TensorSurface(const SurfaceDomain& domain);
    TensorSurface(const SurfaceDomain& domain, std::vector<Vec3> controlPoints);

    const SurfaceDomain& domain() const { return domain_; }
    // Stored control points, storage order (see SurfaceDomain).
    const std::vector<Vec3>& controlPoints() const { return points_; }
    std::vector<Vec3>& controlPoints() { return points_; }
    Vec3& controlPoint(int i, int j) { return points_[domain_.storageIndex(i, j)]; }
    const Vec3& controlPoint(int i, int j) const { return points_[domain_.storageIndex(i, j)]; }

    SurfacePoint evaluate(double u, double v) const;
    Vec3 evaluatePosition(double u, double v) const;
    // Evaluates with a precomputed stencil of this surface's domain; without the normal (left zero)
    // when only the position and partials are needed.
    SurfacePoint evaluate(const Stencil& stencil, bool withNormal = true) const;
    // The position alone (the stencil's w; bitwise the position of evaluate()).
    Vec3 evaluatePosition(const Stencil& stencil) const;

    // Evaluates on the grid us x vs (result index = iv * us.size() + iu), separably:
    // O(|vs| * columns + |us| * |vs|) per coordinate rather than 16 terms per point.
    void evaluateGrid(const std::vector<double>& us, const std::vector<double>& vs,
                      std::vector<SurfacePoint>& out) const;
    // The same, writing only positions (and normals unless null) into arrays of |us| * |vs|.
    void evaluateGrid(const std::vector<double>& us, const std::vector<double>& vs, Vec3* positions,
                      Vec3* normals) const;

    // The same surface on the refined domain (knot spacing halved): exact knot insertion by the
    // cubic subdivision masks (1,6,1)/8 and (1,1)/2, applied in u then v.
    TensorSurface subdivided() const;
    // The same into `out`, reusing its storage (no allocation when `out` already has the size).
    void subdivideInto(TensorSurface& out) const;
    // Control point (i,j) (logical, refined domain, a stored row) of subdivided(), computed alone from
    // at most 3 x 3 control points; bitwise equal to the whole-net route.
    Vec3 subdividedControlPoint(int i, int j) const;

  private:
    SurfaceDomain domain_;
    std::vector<Vec3> points_;
};

// Unit normal from partials; at a pole (du vanishing) from dv x duv, the limit of du x dv.
Vec3 surfaceNormal(const Vec3& du, const Vec3& dv, const Vec3& duv);

}  // namespace likeness::spline
