#pragma once
// Fits a hierarchical surface to constraints by a multi-level plan (seed 002: multi-level
// scattered-data interpolation with a displacement fraction per level, plus tangent-plane
// fitting), by either route of FitOptions.
//
// fitSurface() is the one-shot call. SurfaceFitter keeps, per level, the basis of every
// constraint and the least-norm factorisations, so refitting after only the targets change (a
// new tissue-depth set) skips all of that set-up.

#include <memory>
#include <optional>
#include <vector>

#include "fitting/constraint.h"
#include "fitting/fit_plan.h"
#include "fitting/fit_result.h"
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
    spline::SurfacePoint evaluateAt(int constraint, bool withNormal) const;
    const spline::DofStencil& rowOf(const LevelCache& cache, std::size_t member, spline::DofStencil& scratch) const;
    // Fills current_ for `members` of `cache` (normals only when asked: the passes need positions and
    // partials).
    void evaluateMembers(const LevelCache& cache, const std::vector<int>& members, bool withNormals);
    // One pass at the cache's level; returns the largest position residual before it.
    double scatteredStep(LevelCache& cache, double fraction);
    double leastNormStep(LevelCache& cache, double fraction);
    template <typename Body>
    void forRows(const LevelCache& cache, const std::vector<int>* positions, Body body);
    FitResult summarise(FitResult result) const;

    spline::HierarchicalSurface base_;
    spline::HierarchicalSurface surface_;
    std::vector<Constraint> constraints_;
    FitPlan plan_;
    FitOptions options_;
    std::vector<spline::Stencil> finest_;  // per constraint on the finest domain (small sets only)
    std::vector<std::unique_ptr<LevelCache>> caches_;
    std::vector<std::unique_ptr<LevelCache>> finalExtra_;
    bool finalBuilt_ = false;
    // Per-constraint evaluation scratch.
    std::vector<spline::SurfacePoint> current_;
    std::vector<spline::DofStencil> chunk_;  // stencils of large sets, computed a chunk at a time
};

// One-shot: fits `surface` in place and returns the result.
FitResult fitSurface(spline::HierarchicalSurface& surface, const std::vector<Constraint>& constraints,
                     const FitPlan& plan, const FitOptions& options = {});

}  // namespace likeness::fitting
