#pragma once
// Fits a hierarchical surface to constraints by a multi-level plan (seed 002: multi-level
// scattered-data interpolation with a displacement fraction per level, plus tangent-plane
// fitting), by either route of FitOptions.
//
// fitSurface() is the one-shot call. SurfaceFitter keeps, per level, the basis of every
// constraint and the least-norm factorisations, so refitting after only the targets change (a
// new tissue-depth set) skips all of that set-up.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "fitting/constraint.h"
#include "fitting/fit_plan.h"
#include "fitting/fit_result.h"
#include "fitting/scattered_update.h"
#include "spline/hierarchical_surface.h"

namespace likeness::fitting {

class SurfaceFitter {
  public:
    // `base` is the surface every fit starts from (the template); it is copied.
    SurfaceFitter(const spline::HierarchicalSurface& base, std::vector<Constraint> constraints, FitPlan plan,
                  FitOptions options = {});
    ~SurfaceFitter();
    SurfaceFitter(SurfaceFitter&&) noexcept;
    SurfaceFitter& operator=(SurfaceFitter&&) noexcept;

    // Replaces the target points (same count and order); (u,v), normals, weights stay.
    void setTargets(const std::vector<Vec3>& targets);
    // Replaces target normals (same count; nullopt for none); the least-norm factorisations with
    // tangent rows are rebuilt at the next fit.
    void setNormals(const std::vector<std::optional<Vec3>>& normals);
    // Replaces the starting surface (for example after sculpting); its level structure may differ.
    void setBase(const spline::HierarchicalSurface& base);

    // Fits a fresh copy of the base surface; the result surface is surface().
    FitResult fit();

    const spline::HierarchicalSurface& surface() const { return surface_; }
    const spline::HierarchicalSurface& base() const { return base_; }
    const std::vector<Constraint>& constraints() const { return constraints_; }
    const FitPlan& plan() const { return plan_; }
    const FitOptions& options() const { return options_; }

  private:
    struct LevelCache;
    std::unique_ptr<LevelCache> makeCache(int level, const std::vector<int>& candidates) const;
    LevelCache& cacheFor(int level);
    // The groups the last step iterates: its own level's constraints, plus those it cannot move,
    // each at the finest planned level that can.
    std::vector<LevelCache*> finalGroups();
    // Per-constraint stencils are kept up to this many constraints, recomputed beyond (memory).
    static constexpr std::size_t kStencilCacheLimit = 8192;
    // What an evaluation at a constraint computes (each includes the ones before).
    enum class Depth : std::uint8_t { None, Position, Partials, Normal };
    const spline::DofStencil& rowOf(const LevelCache& cache, std::size_t member, spline::DofStencil& scratch) const;
    // Fills current_ for `members` of `cache` to `depth`, skipping those evaluated since the surface
    // last moved.
    void evaluateMembers(const LevelCache& cache, const std::vector<int>& members, Depth depth);
    // The same for every constraint (normals where they have a target normal), on the whole surface.
    void evaluateAll();
    void evaluateConstraint(int constraint, Depth depth);
    // One pass at the cache's level; returns the largest position residual before it.
    double scatteredStep(LevelCache& cache, double fraction);
    double leastNormStep(LevelCache& cache, double fraction);
    // Adds to cache.update the rows of its members (those at `positions`, or all): row m asks for
    // delta(m) on the basis `kind`. Large sets accumulate fixed blocks of rows in parallel and merge
    // them in order, so results do not depend on the threads.
    template <typename Delta>
    void accumulate(LevelCache& cache, const std::vector<int>* positions, BasisKind kind, Delta delta);
    // Applies cache.update to the surface (deferred: see HierarchicalSurface::addDisplacementsDeferred).
    void displace(LevelCache& cache);
    void displace(int level, const std::vector<int>& dofs, const std::vector<Vec3>& moves);
    FitResult summarise(FitResult result) const;
    // The moves the passes of the last step make, per (level, control point), for the acceleration.
    struct MoveLog;
    MoveLog* log_ = nullptr;  // recording while set
    // Applies the acceleration's extra move (3 entries per slot of `log`).
    void applyExtra(const MoveLog& log, const Eigen::VectorXd& extra);

    spline::HierarchicalSurface base_;
    spline::HierarchicalSurface surface_;
    std::vector<Constraint> constraints_;
    FitPlan plan_;
    FitOptions options_;
    std::vector<spline::Stencil> finest_;  // per constraint on the finest domain (small sets only)
    std::vector<std::unique_ptr<LevelCache>> caches_;
    std::vector<std::unique_ptr<LevelCache>> finalExtra_;
    bool finalBuilt_ = false;
    // Per-constraint evaluations, each stamped with the surface version it was made at and its depth.
    std::vector<spline::SurfacePoint> current_;
    std::vector<std::uint64_t> evaluatedVersion_;
    std::vector<Depth> evaluatedDepth_;
    std::uint64_t version_ = 1;  // changes whenever surface_ moves
    std::vector<int> dofs_;      // scratch of displace()
    std::vector<Vec3> moves_;
};

// One-shot: fits `surface` in place and returns the result.
FitResult fitSurface(spline::HierarchicalSurface& surface, const std::vector<Constraint>& constraints,
                     const FitPlan& plan, const FitOptions& options = {});

}  // namespace likeness::fitting
