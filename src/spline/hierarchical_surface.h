#pragma once
// A hierarchical B-spline surface (H-spline, Forsey & Bartels), the generic head of seed 002.
//
// Level 0 is a uniform bicubic control net. Level L+1 halves the knot spacing of level L over a
// region (a set of level-L knot cells) and stores, sparsely, an offset per control point in the
// local frame (orthonormalised du, dv, normal) of the level-L surface at that control point's
// Greville parameter. Moving coarse control points therefore carries finer detail along.
//
// The surface is S = S_0 + sum_{L>=1} sum_k B^L_k R_k o_k. Because uniform cubic refinement is
// exact, it is kept flattened per level: cumulative(L) is the single tensor surface through level
// L (refine cumulative(L-1), add the world displacements R_k o_k), so evaluation costs one
// 16-term tensor evaluation whatever the number of levels.
//
// Closed crown: the pole row of level 0 is one point C, and the row below it is an ellipse
// P_i = M + cos(th_i) A + sin(th_i) B (th_i = 2 pi i / cellsU), so the ring is planar and centrally
// symmetric and the pole has a well-defined tangent plane (spanned by A, B). Level 0's unknowns
// are therefore the free rows plus C, M, A, B. On finer levels the two rows at the pole are locked
// (offsets stay zero), which keeps the closure: the crown is shaped at level 0.

#include <array>
#include <cassert>
#include <cstdint>
#include <vector>

#include "core/types.h"
#include "spline/tensor_surface.h"

namespace likeness::spline {

// The fittable unknowns ("degrees of freedom") acting at one parameter on one level, with the
// weights that map a world-space displacement of each unknown to a displacement of the surface
// point and of its partials. Level 0: control points / crown unknowns; level L >= 1: active
// control points, whose displacement is expressed in world space (converted to offsets).
struct DofStencil {
    int count = 0;
    std::array<int, 16> dof{};
    std::array<double, 16> w{}, wu{}, wv{};
};

// The most levels a surface may have (0 to kMaxLevels - 1). Each level is held densely with 4 times the
// control points of the one before: level 7 of a 16 x 12 head is 3.1 M points, about 150 MB in all. A file
// or command asking for more is refused.
constexpr int kMaxLevels = 8;

class HierarchicalSurface {
  public:
    HierarchicalSurface() = default;
    // Level 0 from a control net; with a closed crown the two crown rows are projected onto the
    // closure form (pole: mean; ring: least-squares ellipse).
    explicit HierarchicalSurface(const TensorSurface& level0);

    // ===== Structure =====
    int levelCount() const { return static_cast<int>(cumulative_.size()); }
    const SurfaceDomain& domain(int level) const { return cumulative_[level].domain(); }
    // Adds level parentLevel+1 if needed and marks `cells` (level-parentLevel knot cells, (cu, cv))
    // as refined; newly active control points get zero offsets (the surface does not change).
    void refine(int parentLevel, const std::vector<std::array<int, 2>>& cells);
    void refineAll(int parentLevel);
    // Cells of level-1 refined into `level` (level >= 1), sorted.
    std::vector<std::array<int, 2>> refinedCells(int level) const;
    // Whether control point (i,j) of `level` can be edited/fitted. Level 0: always.
    bool isActive(int level, int i, int j) const;
    // Logical indices of the active control points of `level` >= 1, in slot order.
    std::vector<std::array<int, 2>> activeControlPoints(int level) const;

    // ===== Evaluation =====
    SurfacePoint evaluate(double u, double v) const { return flattened().evaluate(u, v); }
    // The surface through `level` as one tensor surface; flattened() is the finest.
    const TensorSurface& cumulative(int level) const {
        assert(upToDate());
        return cumulative_[level];
    }
    const TensorSurface& flattened() const {
        assert(upToDate());
        return cumulative_.back();
    }
    // Level `level`'s own world-space contribution as a tensor surface on its domain (level 0: its
    // control net; finer levels: R_k o_k at active points, zero elsewhere). Summing the evaluations
    // of all levels gives the surface; used to check the flattening.
    TensorSurface levelContribution(int level) const;

    // ===== Editing =====
    // World position of control point (i,j) in the cumulative net of `level`.
    Vec3 controlPoint(int level, int i, int j) const;
    // Moves control point (i,j) of `level` by a world-space delta (crown points of level 0 move their
    // crown unknowns by the smallest change that moves that point by `delta`). Throws Error when the
    // point is not active.
    void moveControlPoint(int level, int i, int j, const Vec3& delta);
    // Moves many control points of `level` at once (one update of the finer levels); a point listed twice
    // moves by the sum. Throws Error, before moving any, when a point is not active.
    void moveControlPoints(int level, const std::vector<std::array<int, 2>>& points, const std::vector<Vec3>& deltas);
    // Offset of an active point of level >= 1 in its local frame (x: du, y: dv, z: normal), mm.
    Vec3 offset(int level, int i, int j) const;
    void setOffset(int level, int i, int j, const Vec3& localOffset);
    // Sets many offsets at once (one update of the finer levels).
    void setOffsets(int level, const std::vector<std::array<int, 2>>& points, const std::vector<Vec3>& localOffsets);
    // Columns: orthonormalised du, dv and the normal of level-1 at the point's Greville parameter.
    Mat3 frame(int level, int i, int j) const;
    // Moves level 0 rigidly; all detail rides along.
    void transform(const RigidTransform& motion);
    // Maps level 0 by x -> linear x + translation (an affine map keeps the crown an ellipse) and scales
    // every finer level's local offsets by `detailScale` (for a similarity, its scale).
    void transform(const Mat3& linear, const Vec3& translation, double detailScale);

    // ===== Unknowns for fitting =====
    int dofCount(int level) const;
    // Share of the basis weight at (u, v) carried by unknowns of `level`: 1 on level 0 and where all
    // 16 control points are active (exactly), less at a region's rim and beside the locked crown rows.
    double coverage(int level, double u, double v) const;
    // Without `derivatives` only the position weights w are filled.
    DofStencil dofStencil(int level, double u, double v, bool derivatives = true) const;
    // Adds world-space displacements to unknowns of `level` and updates everything finer.
    void addDisplacements(int level, const std::vector<int>& dofs, const std::vector<Vec3>& deltas);
    // The same, but the finer control points that depend on the change are only marked stale: a fit
    // that edits many times between looks at a few surface points brings just those up to date
    // (refreshFinest, evaluateFinest) and the rest once at the end (refresh). Until then, read the
    // surface only through evaluateFinest.
    void addDisplacementsDeferred(int level, const std::vector<int>& dofs, const std::vector<Vec3>& deltas);
    // Brings the finest level's control points `points` (storage indices) and what they depend on up
    // to date; costs about as much as those points and their parents, a whole level where most is needed.
    void refreshFinest(const std::vector<int>& points);
    // Evaluates the finest level with a stencil of its domain whose control points are up to date
    // (the position alone: evaluateFinestPosition).
    SurfacePoint evaluateFinest(const Stencil& stencil, bool withNormal = true) const;
    Vec3 evaluateFinestPosition(const Stencil& stencil) const;
    // Brings every stale control point up to date; upToDate() tells whether any is stale.
    void refresh();
    bool upToDate() const;
    // Level 0 unknowns (free control points, then C, M, A, B with a closed crown).
    const std::vector<Vec3>& level0Unknowns() const { return dofs0_; }
    void setLevel0Unknowns(const std::vector<Vec3>& values);

    // ===== Rebuilds =====
    // Every edit recomputes only what depends on what it changed: on each finer level, the control
    // points whose subdivision masks or Greville frames read a moved coarser point. rebuild()
    // recomputes every level whole from the level-0 unknowns and the offsets instead; both give the
    // same surface to rounding (for tests, and after changing many offsets at once).
    void rebuild();

  private:
    struct Overlay {
        std::vector<std::uint8_t> refined;  // parent cells, index cv * parentCellsU + cu
        std::vector<int> slotOf;            // storage index -> slot, -1 when inactive
        std::vector<int> storage;           // slot -> storage index
        std::vector<Vec3> offset;           // slot -> local offset
        std::vector<Vec3> world;            // slot -> R * offset
        std::vector<Mat3> frame;            // slot -> R, where frameValid
        std::vector<std::uint8_t> frameValid;
        std::vector<std::uint8_t> fullCell;  // cell cv * cellsU + cu -> its 4 x 4 control points all active
        std::vector<std::uint8_t> stale;     // storage index -> not yet recomputed after a deferred edit
        std::size_t staleCount = 0;
    };

    Mat3 computeFrame(int level, int slot) const;
    const Mat3& frameFor(int level, int slot);

    int freeRows() const;
    std::vector<Vec3> netFromUnknowns() const;
    // Whole levels from `level` on (the coarser ones up to date).
    void rebuildFrom(int level);
    // Sets cumulative control point `st` of `level` >= 1 to `subdivided` (its subdivided parent) plus
    // R * offset, recomputing the frame where the offset is not zero (unless `frameReady`).
    void setPoint(int level, int st, Vec3 subdivided, bool frameReady = false);
    // Recomputes level >= 1 from its parent at the storage indices `region` (all when null; only the
    // stale ones with `staleOnly`).
    void recompute(int level, const std::vector<int>* region, bool staleOnly = false);
    // Marks stale, on every finer level, what depends on the cumulative control points `changed`
    // (storage indices) of `level`; `changed` is used as scratch.
    void markStale(int level, std::vector<int>& changed);
    void markAllStale(int level);
    // Brings the points `points` (storage indices) of `level` and what they read up to date.
    void refreshPoints(int level, const std::vector<int>& points);
    void refreshLevel(int level);
    bool finestUpToDate(const Stencil& stencil) const;
    // Level 0's net from its unknowns; marks stale what depends on the points that moved.
    void updateLevel0();
    void updateActiveSlots(int level);
    int slot(int level, int i, int j) const;

    SurfaceDomain domain0_;
    std::vector<Vec3> dofs0_;
    std::vector<TensorSurface> cumulative_;
    std::vector<Overlay> overlays_;  // index = level; overlays_[0] unused
};

}  // namespace likeness::spline
