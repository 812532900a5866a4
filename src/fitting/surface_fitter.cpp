// Multi-level fitting of seed 002 ("Interpolation of dowels" and Appendix A):
//  - a plan of (level, DF) steps; at each step the residual at every bound constraint is scaled by
//    the step's displacement fraction and fitted at that level; what remains goes to the next step;
//  - the scattered route distributes each step by equations 6–8 (positions) and then 10–11 (the u
//    and v partials, toward their projections onto the target tangent plane: the smallest change that
//    puts each partial in the plane, which shortens it; see tangentCorrection);
//  - the least-norm route solves, per step, for the smallest displacement of the level's unknowns
//    meeting every position row and moving each partial to the same projected target;
//  - the last step iterates until the largest residual is within tolerance or the iteration cap.
#include "fitting/surface_fitter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>

#include "core/error.h"
#include "core/stopwatch.h"
#include "fitting/anderson_acceleration.h"
#include "fitting/least_norm_solver.h"
#include "fitting/scattered_update.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

namespace likeness::fitting {
namespace {

double angleDeg(const Vec3& a, const Vec3& b) {
    return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

// Appendix A: the partial projected onto the target tangent plane is the required partial.
// Returns required - current = -(partial . n) n, the smallest change that puts the partial in the
// plane. (Rescaling the projection back to the partial's length, one reading of the seed's
// "normalized", makes the target follow the surface, and the interleaved passes then cycle
// instead of converging where few unknowns act, e.g. next to the crown.)
Vec3 tangentCorrection(const Vec3& partial, const Vec3& normal) {
    return -partial.dot(normal) * normal;
}

// Share of a point's basis weight carried by unknowns of the level (1 on level 0 and inside a
// refined region; less at its rim and beside the locked crown rows, where few unknowns act).
double coverage(int level, const spline::DofStencil& s) {
    if (level == 0) return s.count > 0 ? 1.0 : 0.0;
    double sum = 0.0;
    for (int e = 0; e < s.count; ++e) sum += s.w[e];
    return sum;
}

void validateConstraints(std::vector<Constraint>& cs) {
    for (std::size_t k = 0; k < cs.size(); ++k) {
        Constraint& c = cs[k];
        const std::string where = "constraint " + std::to_string(k);
        if (!(c.weight > 0.0) || !std::isfinite(c.weight)) throw Error(where + ": weight must be positive");
        if (!c.uv.allFinite() || !c.target.allFinite()) throw Error(where + ": (u,v) and target must be finite");
        if (c.uv.y() < 0.0 || c.uv.y() > 1.0)
            throw Error(where + ": v = " + std::to_string(c.uv.y()) + " is outside [0, 1]");
        if (c.normal) {
            const double len = c.normal->norm();
            if (!(len > 0.0) || !std::isfinite(len)) throw Error(where + ": target normal has no direction");
            *c.normal /= len;
        }
    }
}

}  // namespace

struct SurfaceFitter::LevelCache {
    int level = 0;
    std::vector<int> members;                  // constraint indices bound to this level
    std::vector<spline::DofStencil> stencils;  // per member, when few enough to keep (else recomputed)
    std::vector<int> tangentMembers;           // positions in `members` with a target normal
    std::vector<int> finestPoints;             // finest control points the members read (small sets only)
    ScatteredUpdate update;
    // Least-norm route.
    bool solverBuilt = false;
    bool coupled = false;
    std::vector<int> compactDofs;
    LeastNormSolver solver;
};

SurfaceFitter::SurfaceFitter(const spline::HierarchicalSurface& base, std::vector<Constraint> constraints, FitPlan plan,
                             FitOptions options)
    : constraints_(std::move(constraints)), plan_(std::move(plan)), options_(options) {
    validateConstraints(constraints_);
    setBase(base);
}

SurfaceFitter::~SurfaceFitter() = default;
SurfaceFitter::SurfaceFitter(SurfaceFitter&&) noexcept = default;
SurfaceFitter& SurfaceFitter::operator=(SurfaceFitter&&) noexcept = default;

void SurfaceFitter::setBase(const spline::HierarchicalSurface& base) {
    plan_.validate(base.levelCount());
    base_ = base;
    surface_ = base;
    caches_.clear();
    caches_.resize(base.levelCount());
    finalExtra_.clear();
    finalBuilt_ = false;
    finest_.clear();
    if (constraints_.size() <= kStencilCacheLimit) {
        const spline::SurfaceDomain& fd = base.flattened().domain();
        for (const Constraint& c : constraints_) finest_.push_back(spline::makeStencil(fd, c.uv.x(), c.uv.y()));
    }
    current_.assign(constraints_.size(), {});
    evaluatedVersion_.assign(constraints_.size(), 0);
    evaluatedDepth_.assign(constraints_.size(), Depth::None);
    ++version_;
}

void SurfaceFitter::setTargets(const std::vector<Vec3>& targets) {
    if (targets.size() != constraints_.size())
        throw Error("refit: " + std::to_string(targets.size()) + " targets for " + std::to_string(constraints_.size()) +
                    " constraints");
    for (std::size_t k = 0; k < targets.size(); ++k) {
        if (!targets[k].allFinite()) throw Error("refit: target " + std::to_string(k) + " is not finite");
        constraints_[k].target = targets[k];
    }
}

void SurfaceFitter::setNormals(const std::vector<std::optional<Vec3>>& normals) {
    if (normals.size() != constraints_.size())
        throw Error("refit: " + std::to_string(normals.size()) + " normals for " + std::to_string(constraints_.size()) +
                    " constraints");
    for (std::size_t k = 0; k < normals.size(); ++k) constraints_[k].normal = normals[k];
    validateConstraints(constraints_);
    for (auto& c : caches_) c.reset();  // tangent membership and rows change
    finalExtra_.clear();
    finalBuilt_ = false;
}

std::unique_ptr<SurfaceFitter::LevelCache> SurfaceFitter::makeCache(int level,
                                                                    const std::vector<int>& candidates) const {
    auto cache = std::make_unique<LevelCache>();
    LevelCache& c = *cache;
    c.level = level;
    const bool keep = candidates.size() <= kStencilCacheLimit;
    std::vector<spline::DofStencil> stencils(keep ? candidates.size() : 0);
    std::vector<std::uint8_t> member(candidates.size(), 0);
    auto body = [&](std::size_t begin, std::size_t end) {
        for (std::size_t q = begin; q < end; ++q) {
            const Vec2& uv = constraints_[candidates[q]].uv;
            if (!keep) {
                member[q] = base_.coverage(level, uv.x(), uv.y()) >= options_.minimumCoverage;
                continue;
            }
            const spline::DofStencil s = base_.dofStencil(level, uv.x(), uv.y());
            member[q] = coverage(level, s) >= options_.minimumCoverage;  // not outside or at the rim
            stencils[q] = s;
        }
    };
    if (candidates.size() < 4096)
        body(0, candidates.size());
    else
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, candidates.size(), 2048),
                          [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
    for (std::size_t q = 0; q < candidates.size(); ++q) {
        if (!member[q]) continue;
        const int k = candidates[q];
        if (constraints_[k].normal) c.tangentMembers.push_back(static_cast<int>(c.members.size()));
        c.members.push_back(k);
        if (keep) c.stencils.push_back(stencils[q]);
    }
    if (!finest_.empty()) {
        std::vector<std::uint8_t> seen(base_.flattened().controlPoints().size(), 0);
        for (int k : c.members)
            for (int e = 0; e < finest_[k].count; ++e)
                if (!seen[finest_[k].index[e]]) {
                    seen[finest_[k].index[e]] = 1;
                    c.finestPoints.push_back(finest_[k].index[e]);
                }
    }
    return cache;
}

SurfaceFitter::LevelCache& SurfaceFitter::cacheFor(int level) {
    auto& slot = caches_[level];
    if (!slot) {
        std::vector<int> bound;
        for (std::size_t k = 0; k < constraints_.size(); ++k)
            if (plan_.bindsToLevel(constraints_[k].dataSet, level)) bound.push_back(static_cast<int>(k));
        slot = makeCache(level, bound);
    }
    return *slot;
}

std::vector<SurfaceFitter::LevelCache*> SurfaceFitter::finalGroups() {
    LevelCache& last = cacheFor(plan_.steps.back().level);
    if (!finalBuilt_) {
        // Constraints the last level cannot move (outside its region, or data sets not bound to it)
        // iterate at the finest planned level that can.
        std::vector<bool> covered(constraints_.size(), false);
        for (int k : last.members) covered[k] = true;
        std::map<int, std::vector<int>> byLevel;
        for (std::size_t k = 0; k < constraints_.size(); ++k) {
            if (covered[k] || plan_.softDataSets.count(constraints_[k].dataSet)) continue;
            for (auto it = plan_.steps.rbegin(); it != plan_.steps.rend(); ++it) {
                if (it->level == last.level || !plan_.bindsToLevel(constraints_[k].dataSet, it->level)) continue;
                const Vec2& uv = constraints_[k].uv;
                if (base_.coverage(it->level, uv.x(), uv.y()) < options_.minimumCoverage) continue;
                byLevel[it->level].push_back(static_cast<int>(k));
                break;
            }
        }
        finalExtra_.clear();
        for (auto& [level, ks] : byLevel) finalExtra_.push_back(makeCache(level, ks));
        finalBuilt_ = true;
    }
    std::vector<LevelCache*> groups;
    for (auto& g : finalExtra_) groups.push_back(g.get());
    groups.push_back(&last);
    return groups;
}

void SurfaceFitter::evaluateConstraint(int k, Depth depth) {
    spline::SurfacePoint& sp = current_[k];
    const Vec2& uv = constraints_[k].uv;
    if (finest_.empty()) {  // large sets: the whole surface is up to date (evaluateMembers)
        const spline::TensorSurface& flat = surface_.flattened();
        if (depth == Depth::Position)
            sp.position = flat.evaluatePosition(uv.x(), uv.y());
        else
            sp = flat.evaluate(spline::makeStencil(flat.domain(), uv.x(), uv.y()), depth == Depth::Normal);
    } else if (depth == Depth::Position) {
        sp.position = surface_.evaluateFinestPosition(finest_[k]);
    } else {
        sp = surface_.evaluateFinest(finest_[k], depth == Depth::Normal);
    }
    evaluatedVersion_[k] = version_;
    evaluatedDepth_[k] = depth;
}

void SurfaceFitter::evaluateMembers(const LevelCache& c, const std::vector<int>& members, Depth depth) {
    // The passes defer the finer levels' updates; only what the members read is brought up to date.
    if (finest_.empty())
        surface_.refresh();
    else
        surface_.refreshFinest(c.finestPoints);
    auto body = [&](std::size_t begin, std::size_t end) {
        for (std::size_t m = begin; m < end; ++m) {
            const int k = members[m];
            if (evaluatedVersion_[k] != version_ || evaluatedDepth_[k] < depth) evaluateConstraint(k, depth);
        }
    };
    if (members.size() < 4096) {
        body(0, members.size());
        return;
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, members.size(), 2048),
                      [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
}

void SurfaceFitter::evaluateAll() {
    surface_.refresh();
    auto body = [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            const Depth depth = constraints_[k].normal ? Depth::Normal : Depth::Position;
            if (evaluatedVersion_[k] != version_ || evaluatedDepth_[k] < depth)
                evaluateConstraint(static_cast<int>(k), depth);
        }
    };
    if (constraints_.size() < 4096) {
        body(0, constraints_.size());
        return;
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, constraints_.size(), 2048),
                      [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
}

template <typename Delta>
void SurfaceFitter::accumulate(LevelCache& c, const std::vector<int>* positions, BasisKind kind, Delta delta) {
    const std::size_t count = positions ? positions->size() : c.members.size();
    auto member = [&](std::size_t t) { return positions ? static_cast<std::size_t>((*positions)[t]) : t; };
    const int dofCount = surface_.dofCount(c.level);
    c.update.begin(dofCount);
    if (!c.stencils.empty()) {
        for (std::size_t t = 0; t < count; ++t) {
            const std::size_t m = member(t);
            c.update.add(c.stencils[m], kind, delta(m), constraints_[c.members[m]].weight);
        }
        return;
    }
    // Large sets: the stencils are computed on the fly (position rows need no derivative weights).
    constexpr std::size_t kBlocks = 8;
    thread_local std::vector<ScatteredUpdate> scratch(kBlocks);
    std::vector<ScatteredUpdate>& blocks = scratch;  // the calling thread's, shared with the workers
    const bool derivatives = kind != BasisKind::Position;
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, kBlocks, 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t b = r.begin(); b < r.end(); ++b) {
                ScatteredUpdate& u = blocks[b];
                u.begin(dofCount);
                for (std::size_t t = count * b / kBlocks; t < count * (b + 1) / kBlocks; ++t) {
                    const std::size_t m = member(t);
                    const Constraint& k = constraints_[c.members[m]];
                    u.add(base_.dofStencil(c.level, k.uv.x(), k.uv.y(), derivatives), kind, delta(m), k.weight);
                }
            }
        },
        tbb::simple_partitioner());
    for (ScatteredUpdate& u : blocks) c.update.absorb(u);
}

struct SurfaceFitter::MoveLog {
    std::map<int, std::vector<int>> slotOf;  // per level: control point -> slot, or -1
    std::vector<std::pair<int, int>> slots;  // (level, control point) per slot
    std::vector<double> moves;               // x, y, z per slot: what the current pass moved

    void begin() { moves.assign(3 * slots.size(), 0.0); }
    Eigen::VectorXd vector() const { return Eigen::Map<const Eigen::VectorXd>(moves.data(), std::ssize(moves)); }
    void add(const spline::HierarchicalSurface& surface, int level, const std::vector<int>& dofs,
             const std::vector<Vec3>& m) {
        std::vector<int>& map = slotOf[level];
        if (map.empty()) map.assign(static_cast<std::size_t>(surface.dofCount(level)), -1);
        for (std::size_t k = 0; k < dofs.size(); ++k) {
            int& slot = map[static_cast<std::size_t>(dofs[k])];
            if (slot < 0) {
                slot = static_cast<int>(slots.size());
                slots.emplace_back(level, dofs[k]);
                moves.resize(3 * slots.size(), 0.0);
            }
            for (int a = 0; a < 3; ++a) moves[3 * static_cast<std::size_t>(slot) + a] += m[k][a];
        }
    }
};

void SurfaceFitter::displace(LevelCache& c) {
    c.update.finish(dofs_, moves_);
    if (log_) log_->add(surface_, c.level, dofs_, moves_);
    displace(c.level, dofs_, moves_);
}

void SurfaceFitter::displace(int level, const std::vector<int>& dofs, const std::vector<Vec3>& moves) {
    surface_.addDisplacementsDeferred(level, dofs, moves);
    ++version_;
}

const spline::DofStencil& SurfaceFitter::rowOf(const LevelCache& c, std::size_t m, spline::DofStencil& scratch) const {
    if (!c.stencils.empty()) return c.stencils[m];
    const Vec2& uv = constraints_[c.members[m]].uv;
    scratch = base_.dofStencil(c.level, uv.x(), uv.y());
    return scratch;
}

double SurfaceFitter::scatteredStep(LevelCache& c, double fraction) {
    evaluateMembers(c, c.members, Depth::Position);
    double maxBefore = 0.0;
    for (int k : c.members) maxBefore = std::max(maxBefore, (constraints_[k].target - current_[k].position).norm());
    accumulate(c, nullptr, BasisKind::Position, [&](std::size_t m) {
        const int id = c.members[m];
        return Vec3(fraction * (constraints_[id].target - current_[id].position));
    });
    displace(c);
    if (!options_.fitTangents || c.tangentMembers.empty()) return maxBefore;

    std::vector<int> tangentIds(c.tangentMembers.size());
    for (std::size_t t = 0; t < tangentIds.size(); ++t) tangentIds[t] = c.members[c.tangentMembers[t]];
    for (BasisKind kind : {BasisKind::DerivativeU, BasisKind::DerivativeV}) {
        evaluateMembers(c, tangentIds, Depth::Partials);
        accumulate(c, &c.tangentMembers, kind, [&](std::size_t m) {
            const int id = c.members[m];
            const spline::SurfacePoint& sp = current_[id];
            const Vec3& partial = kind == BasisKind::DerivativeU ? sp.du : sp.dv;
            return Vec3(fraction * tangentCorrection(partial, *constraints_[id].normal));
        });
        displace(c);
    }
    return maxBefore;
}

double SurfaceFitter::leastNormStep(LevelCache& c, double fraction) {
    // Rows, all on the same scalar basis so x, y and z solve together: one per position
    // (B_u B_v), and per target normal one for each partial (dB_u B_v / cellsU, B_u dB_v / cellsV),
    // asking it to move to its projection onto the target tangent plane (as in the scattered route).
    const spline::SurfaceDomain& d = surface_.domain(c.level);
    const bool tangents = options_.fitTangents && !c.tangentMembers.empty();
    const std::size_t m = c.members.size();
    const std::size_t nt = tangents ? c.tangentMembers.size() : 0;
    if (!c.solverBuilt || c.coupled != tangents) {
        std::vector<int> compactOf(surface_.dofCount(c.level), -1);
        c.compactDofs.clear();
        spline::DofStencil scratch;
        for (std::size_t r = 0; r < m; ++r) {
            const auto& st = rowOf(c, r, scratch);
            for (int e = 0; e < st.count; ++e)
                if (compactOf[st.dof[e]] < 0) {
                    compactOf[st.dof[e]] = static_cast<int>(c.compactDofs.size());
                    c.compactDofs.push_back(st.dof[e]);
                }
        }
        std::vector<Eigen::Triplet<double>> triplets;
        for (std::size_t r = 0; r < m; ++r) {
            const double sw = std::sqrt(constraints_[c.members[r]].weight);
            const auto& st = rowOf(c, r, scratch);
            for (int e = 0; e < st.count; ++e)
                if (st.w[e] != 0.0) triplets.emplace_back(r, compactOf[st.dof[e]], sw * st.w[e]);
        }
        for (std::size_t t = 0; t < nt; ++t) {
            const int r = c.tangentMembers[t];
            const double sw = std::sqrt(constraints_[c.members[r]].weight);
            const auto& st = rowOf(c, r, scratch);
            const Eigen::Index rowU = static_cast<Eigen::Index>(m + 2 * t);
            for (int e = 0; e < st.count; ++e) {
                if (st.wu[e] != 0.0) triplets.emplace_back(rowU, compactOf[st.dof[e]], sw * st.wu[e] / d.cellsU);
                if (st.wv[e] != 0.0) triplets.emplace_back(rowU + 1, compactOf[st.dof[e]], sw * st.wv[e] / d.cellsV);
            }
        }
        LeastNormSolver::Sparse J(static_cast<Eigen::Index>(m + 2 * nt),
                                  static_cast<Eigen::Index>(c.compactDofs.size()));
        J.setFromTriplets(triplets.begin(), triplets.end());
        c.solver.factorize(J, options_.damping);
        c.coupled = tangents;
        c.solverBuilt = true;
    }
    evaluateMembers(c, c.members, tangents ? Depth::Partials : Depth::Position);
    double maxBefore = 0.0;
    for (int k : c.members) maxBefore = std::max(maxBefore, (constraints_[k].target - current_[k].position).norm());
    if (!c.solver.ready()) return maxBefore;  // reported through the residuals
    Eigen::MatrixXd rhs(static_cast<Eigen::Index>(m + 2 * nt), 3);
    for (std::size_t r = 0; r < m; ++r) {
        const Constraint& k = constraints_[c.members[r]];
        rhs.row(r) = (std::sqrt(k.weight) * fraction * (k.target - current_[c.members[r]].position)).transpose();
    }
    for (std::size_t t = 0; t < nt; ++t) {
        const int id = c.members[c.tangentMembers[t]];
        const Constraint& k = constraints_[id];
        const double sw = std::sqrt(k.weight);
        rhs.row(m + 2 * t) = (sw * fraction / d.cellsU * tangentCorrection(current_[id].du, *k.normal)).transpose();
        rhs.row(m + 2 * t + 1) = (sw * fraction / d.cellsV * tangentCorrection(current_[id].dv, *k.normal)).transpose();
    }
    const Eigen::MatrixXd x = c.solver.solve(rhs);
    std::vector<Vec3> moves(c.compactDofs.size());
    for (std::size_t a = 0; a < moves.size(); ++a) moves[a] = x.row(static_cast<Eigen::Index>(a)).transpose();
    displace(c.level, c.compactDofs, moves);
    return maxBefore;
}

FitResult SurfaceFitter::fit() {
    Stopwatch total;
    surface_ = base_;
    ++version_;
    FitResult result;
    bool lastConverged = true;
    // Residual statistics of `groups`' members after a pass; true when all are within tolerance.
    auto measure = [&](const std::vector<LevelCache*>& groups, StepStatistics& st) {
        double maxD = 0.0, sumD = 0.0, maxA = 0.0;
        std::size_t n = 0;
        for (const LevelCache* c : groups) {
            evaluateMembers(*c, c->members,
                            options_.fitTangents && !c->tangentMembers.empty() ? Depth::Normal : Depth::Position);
            for (int k : c->members) {
                const double dist = (current_[k].position - constraints_[k].target).norm();
                maxD = std::max(maxD, dist);
                sumD += dist;
                ++n;
                if (options_.fitTangents && constraints_[k].normal)
                    maxA = std::max(maxA, angleDeg(current_[k].normal, *constraints_[k].normal));
            }
        }
        st.maxAfter = maxD;
        st.meanAfter = n == 0 ? 0.0 : sumD / n;
        st.maxAngleAfterDeg = maxA;
        return maxD <= options_.tolerance && maxA <= options_.normalToleranceDeg;
    };
    auto pass = [&](LevelCache& c, double fraction) {
        if (c.members.empty()) return 0.0;
        return options_.route == FitRoute::Scattered ? scatteredStep(c, fraction) : leastNormStep(c, fraction);
    };
    for (std::size_t s = 0; s < plan_.steps.size(); ++s) {
        Stopwatch t;
        const FitStep& step = plan_.steps[s];
        const bool last = s + 1 == plan_.steps.size();
        const std::vector<LevelCache*> groups = last ? finalGroups() : std::vector<LevelCache*>{&cacheFor(step.level)};
        StepStatistics st;
        st.level = step.level;
        st.displacementFraction = step.displacementFraction;
        for (const LevelCache* c : groups) st.constraints += static_cast<int>(c->members.size());
        if (st.constraints > 0) {
            // The last step completes the fit: its DF applies to the first pass, then it iterates.
            const int cap = last ? std::max(1, options_.maxIterations) : 1;
            // Passes after the first (DF 1, the same map each time) are accelerated on the scattered route.
            const bool accelerate = last && options_.route == FitRoute::Scattered && options_.accelerationDepth > 0;
            std::optional<AndersonAcceleration> anderson;
            MoveLog log;
            if (accelerate) anderson.emplace(options_.accelerationDepth);
            double previous = std::numeric_limits<double>::infinity(), best = previous;
            int sinceBest = 0;
            bool measured = false, ok = false;
            for (int it = 0; it < cap; ++it) {
                if (it > 0) {
                    ok = measure(groups, st);
                    if (ok) {
                        measured = true;
                        break;
                    }
                    // Stalled (e.g. more constraints than the level can meet): stop, not converged. The
                    // accelerated passes need not improve every time: they stall when the best residual
                    // has not improved for more passes than they remember.
                    if (!anderson && st.maxAfter > previous * (1.0 - options_.stallTolerance)) {
                        measured = true;
                        break;
                    }
                    if (anderson) {
                        if (st.maxAfter < best * (1.0 - options_.stallTolerance)) {
                            best = st.maxAfter;
                            sinceBest = 0;
                        } else if (++sinceBest > options_.accelerationDepth + 2) {
                            measured = true;
                            break;
                        }
                        if (st.maxAfter > 2.0 * best) anderson->reset();  // a combination that overshot
                    }
                    previous = st.maxAfter;
                }
                if (anderson && it > 0) {
                    log.begin();
                    log_ = &log;
                }
                for (LevelCache* c : groups) {
                    const double before = pass(*c, it == 0 && c->level == step.level ? step.displacementFraction : 1.0);
                    if (it == 0) st.maxBefore = std::max(st.maxBefore, before);
                }
                log_ = nullptr;
                if (anderson && it > 0) applyExtra(log, anderson->step(log.vector()));
                ++st.iterations;
            }
            if (!measured) ok = measure(groups, st);
            if (last) lastConverged = ok;
        }
        result.iterations += st.iterations;
        st.timeMs = t.elapsedMs();
        result.steps.push_back(st);
    }
    result.converged = lastConverged;
    evaluateAll();
    result = summarise(std::move(result));
    result.timeMs = total.elapsedMs();
    return result;
}

void SurfaceFitter::applyExtra(const MoveLog& log, const Eigen::VectorXd& extra) {
    std::map<int, std::pair<std::vector<int>, std::vector<Vec3>>> byLevel;
    for (std::size_t slot = 0; slot < log.slots.size(); ++slot) {
        const Vec3 move = extra.segment<3>(static_cast<Eigen::Index>(3 * slot));
        if (move == Vec3::Zero()) continue;
        auto& [dofs, moves] = byLevel[log.slots[slot].first];
        dofs.push_back(log.slots[slot].second);
        moves.push_back(move);
    }
    for (const auto& [level, dm] : byLevel) displace(level, dm.first, dm.second);
}

FitResult SurfaceFitter::summarise(FitResult r) const {
    r.residuals.resize(constraints_.size());
    double sum = 0.0;
    for (std::size_t k = 0; k < constraints_.size(); ++k) {
        const spline::SurfacePoint& sp = current_[k];  // evaluateAll()
        ConstraintResidual& cr = r.residuals[k];
        cr.distance = (sp.position - constraints_[k].target).norm();
        cr.normalAngleDeg = constraints_[k].normal ? angleDeg(sp.normal, *constraints_[k].normal) : -1.0;
        r.maxResidual = std::max(r.maxResidual, cr.distance);
        if (options_.fitTangents) r.maxNormalAngleDeg = std::max(r.maxNormalAngleDeg, cr.normalAngleDeg);
        sum += cr.distance;
    }
    r.meanResidual = constraints_.empty() ? 0.0 : sum / constraints_.size();
    return r;
}

FitResult fitSurface(spline::HierarchicalSurface& surface, const std::vector<Constraint>& constraints,
                     const FitPlan& plan, const FitOptions& options) {
    SurfaceFitter fitter(surface, constraints, plan, options);
    FitResult r = fitter.fit();
    surface = fitter.surface();
    return r;
}

}  // namespace likeness::fitting
