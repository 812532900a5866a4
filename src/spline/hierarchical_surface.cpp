// Hierarchical B-splines (Forsey & Bartels, "Hierarchical B-spline refinement", 1988), the surface
// model of seed 002 ("Generic head model"): offsets referenced to the local frame of the coarser
// level, and exact refinement so that every level can be flattened to one tensor surface.
#include "spline/hierarchical_surface.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "spline/cubic_basis.h"

namespace likeness::spline {
namespace {

Mat3 localFrame(const Vec3& du, const Vec3& dv) {
    Vec3 e1 = du;
    const double l1 = e1.norm();
    e1 = l1 > 0.0 ? Vec3(e1 / l1) : Vec3::UnitX();
    Vec3 e2 = dv - dv.dot(e1) * e1;
    const double l2 = e2.norm();
    e2 = l2 > 0.0 ? Vec3(e2 / l2) : e1.unitOrthogonal();
    Mat3 r;
    r.col(0) = e1;
    r.col(1) = e2;
    r.col(2) = e1.cross(e2);
    return r;
}

double ringAngle(int column, int cellsU) {
    return 2.0 * std::numbers::pi * column / cellsU;
}

// The cubic weights of the parent at the Greville abscissa of refined index k, t = k/2 in parent knot
// units: a knot (s = 0) or a cell midpoint (s = 1/2), or past an open end (s = -1/2, 1, 3/2 in the
// first or last cell). Taps with zero value and derivative are dropped.
struct GrevilleTaps {
    int first = 0;  // logical parent index of the first tap
    int count = 0;
    std::array<double, 4> value{}, d1{};
};

GrevilleTaps grevilleTaps(int k, int cells, bool periodic) {
    // s = k/2 - cell takes five values; their taps are computed once.
    static const std::array<GrevilleTaps, 5> table = [] {
        std::array<GrevilleTaps, 5> t;
        for (int n = 0; n < 5; ++n) {
            const CubicWeights w = cubicWeights(0.5 * (n - 1));
            int lo = 0, hi = 4;
            while (lo < hi && w.value[lo] == 0.0 && w.d1[lo] == 0.0) ++lo;
            while (hi > lo && w.value[hi - 1] == 0.0 && w.d1[hi - 1] == 0.0) --hi;
            t[n].first = lo - 1;  // relative to the cell
            t[n].count = hi - lo;
            for (int a = 0; a < t[n].count; ++a) {
                t[n].value[a] = w.value[lo + a];
                t[n].d1[a] = w.d1[lo + a];
            }
        }
        return t;
    }();
    const int cell = periodic ? k >> 1 : std::clamp(k >> 1, 0, cells - 1);
    GrevilleTaps t = table[k - 2 * cell + 1];  // k - 2 cell = 2 s
    t.first += cell;
    return t;
}

// The parent cell of refined index k: its subdivision mask and its Greville taps read parent indices
// cell-1 .. cell+2 (at most).
int parentCell(int k, int cells, bool periodic) {
    return periodic ? wrapIndex(k >> 1, cells) : std::clamp(k >> 1, 0, cells - 1);
}

// The local frame of `parent` at the Greville parameter of refined control point (i, j): the
// orthonormalised partials there (their scale per parameter unit does not change the frame).
Mat3 grevilleFrame(const TensorSurface& parent, int i, int j) {
    const SurfaceDomain& pd = parent.domain();
    const GrevilleTaps tu = grevilleTaps(i, pd.cellsU, pd.periodicU), tv = grevilleTaps(j, pd.cellsV, false);
    const int cols = pd.columns();
    std::array<int, 4> col{}, mirrored{};
    for (int a = 0; a < tu.count; ++a) col[a] = pd.periodicU ? wrapIndex(tu.first + a, cols) : tu.first + a + 1;
    const bool mirror = pd.closedCrown && tv.first + tv.count - 1 == pd.cellsV + 1;  // reads row cellsV + 1
    if (mirror)
        for (int a = 0; a < tu.count; ++a) mirrored[a] = wrapIndex(tu.first + a + pd.cellsU / 2, cols);
    const std::vector<Vec3>& net = parent.controlPoints();
    Vec3 du = Vec3::Zero(), dv = Vec3::Zero();
    for (int b = 0; b < tv.count; ++b) {
        int row = tv.first + b;
        const int* cs = col.data();
        if (mirror && row == pd.cellsV + 1) {
            row = pd.cellsV - 1;
            cs = mirrored.data();
        }
        const Vec3* p = &net[static_cast<std::size_t>(row + 1) * cols];
        Vec3 along = Vec3::Zero(), across = Vec3::Zero();
        for (int a = 0; a < tu.count; ++a) {
            const Vec3& q = p[cs[a]];
            along += tu.d1[a] * q;
            across += tu.value[a] * q;
        }
        du += tv.value[b] * along;
        dv += tv.d1[b] * across;
    }
    return localFrame(du, dv);
}

// The frames of grevilleFrame() for many refined points at once, separably: every parent row is
// combined along u once per refined column, then each wanted point combines its rows in v (the same
// operations in the same order, so the same bits). want(st) selects storage indices of the refined
// domain; got(st, frame) receives them.
template <typename Want, typename Got>
void grevilleFrames(const TensorSurface& parent, Want want, Got got) {
    const SurfaceDomain& pd = parent.domain();
    const SurfaceDomain fd = pd.refined();
    const int cols = pd.columns(), fcols = fd.columns();
    const int rows = pd.rows() + (pd.closedCrown ? 1 : 0);  // stored rows, plus the mirrored one
    thread_local std::vector<Vec3> alongU, acrossU;
    alongU.assign(static_cast<std::size_t>(rows) * fcols, Vec3::Zero());
    acrossU.assign(static_cast<std::size_t>(rows) * fcols, Vec3::Zero());
    const std::vector<Vec3>& net = parent.controlPoints();
    for (int c = 0; c < fcols; ++c) {
        const int i = fd.periodicU ? c : c - 1;
        const GrevilleTaps tu = grevilleTaps(i, pd.cellsU, pd.periodicU);
        std::array<int, 4> col{}, mirrored{};
        for (int a = 0; a < tu.count; ++a) {
            col[a] = pd.periodicU ? wrapIndex(tu.first + a, cols) : tu.first + a + 1;
            mirrored[a] = pd.periodicU ? wrapIndex(tu.first + a + pd.cellsU / 2, cols) : col[a];
        }
        for (int r = 0; r < rows; ++r) {
            const bool mirror = r == pd.rows();  // the row cellsV + 1 of a closed crown
            const Vec3* p = &net[static_cast<std::size_t>(mirror ? pd.cellsV : r) * cols];
            const int* cs = mirror ? mirrored.data() : col.data();
            Vec3 along = Vec3::Zero(), across = Vec3::Zero();
            for (int a = 0; a < tu.count; ++a) {
                const Vec3& q = p[cs[a]];
                along += tu.d1[a] * q;
                across += tu.value[a] * q;
            }
            alongU[static_cast<std::size_t>(r) * fcols + c] = along;
            acrossU[static_cast<std::size_t>(r) * fcols + c] = across;
        }
    }
    for (int st = 0; st < static_cast<int>(fd.size()); ++st) {
        if (!want(st)) continue;
        const int c = st % fcols, j = st / fcols - 1;
        const GrevilleTaps tv = grevilleTaps(j, pd.cellsV, false);
        Vec3 du = Vec3::Zero(), dv = Vec3::Zero();
        for (int b = 0; b < tv.count; ++b) {
            const int row = tv.first + b;  // logical; the mirrored row cellsV + 1 is stored last
            const int r = pd.closedCrown && row == pd.cellsV + 1 ? pd.rows() : row + 1;
            du += tv.value[b] * alongU[static_cast<std::size_t>(r) * fcols + c];
            dv += tv.d1[b] * acrossU[static_cast<std::size_t>(r) * fcols + c];
        }
        got(st, localFrame(du, dv));
    }
}

// Above this share of a level's points wanting frames, they are computed separably, all at once.
constexpr double kWholeFrameShare = 0.25;

// Buffers of the local rebuilds, per thread: the surface keeps none, so copying it stays cheap.
struct RebuildScratch {
    std::vector<std::uint8_t> mark;        // per storage index or parent cell, zero between uses
    std::vector<int> cells;                // parent cells
    std::vector<int> region;               // refined storage indices
    std::vector<int> changed, next;        // storage indices whose cumulative control point may have moved
    std::vector<std::vector<int>> needed;  // per level, stale points to refresh
    TensorSurface subdivided;              // a whole subdivided net
};

RebuildScratch& rebuildScratch() {
    thread_local RebuildScratch scratch;
    return scratch;
}

// Storage indices of `fd` (the refinement of `pd`) that read any of the parent storage indices
// `changed`, each once. A refined point reads parent indices parentCell-1 .. parentCell+2 at most, so
// parent index c reaches the refined points of parent cells c-2 .. c+1; each refined point has one
// parent cell. `mark` (parent cells) is left zeroed.
void collectRegion(const SurfaceDomain& pd, const SurfaceDomain& fd, const std::vector<int>& changed,
                   std::vector<std::uint8_t>& mark, std::vector<int>& cells, std::vector<int>& region) {
    region.clear();
    cells.clear();
    const std::size_t cellCount = static_cast<std::size_t>(pd.cellsU) * pd.cellsV;
    if (mark.size() < cellCount) mark.resize(cellCount, 0);
    auto visit = [&](int i, int j) {
        for (int cv = std::max(j - 2, 0); cv <= std::min(j + 1, pd.cellsV - 1); ++cv)
            for (int c = i - 2; c <= i + 1; ++c) {
                if (!pd.periodicU && (c < 0 || c >= pd.cellsU)) continue;
                const int cell = cv * pd.cellsU + (pd.periodicU ? wrapIndex(c, pd.cellsU) : c);
                if (!mark[cell]) {
                    mark[cell] = 1;
                    cells.push_back(cell);
                }
            }
    };
    for (int st : changed) {
        const auto [i, j] = pd.logicalIndex(st);
        visit(i, j);
        // Across a closed crown, row cellsV-1 is also read as the mirrored row cellsV+1.
        if (pd.closedCrown && j == pd.cellsV - 1) visit(i + pd.cellsU / 2, pd.cellsV + 1);
    }
    // The refined indices of parent cell c: 2c and 2c+1, and past an open end -1 (first cell) or
    // 2 cells and 2 cells + 1 (last cell), up to the last stored one.
    auto refined = [](int c, int cells, bool open, int last, int* out) {
        int n = 0;
        if (open && c == 0) out[n++] = -1;
        out[n++] = 2 * c;
        out[n++] = 2 * c + 1;
        if (open && c == cells - 1) {
            out[n++] = 2 * cells;
            out[n++] = 2 * cells + 1;
        }
        while (n > 0 && out[n - 1] > last) --n;
        return n;
    };
    const int fcols = fd.columns();
    const int lastRow = fd.rows() - 2;  // a closed crown stores no mirrored row
    for (int cell : cells) {
        mark[cell] = 0;
        int us[4], vs[4];
        const int nu = refined(cell % pd.cellsU, pd.cellsU, !pd.periodicU, 2 * pd.cellsU + 1, us);
        const int nv = refined(cell / pd.cellsU, pd.cellsV, true, lastRow, vs);
        for (int b = 0; b < nv; ++b)
            for (int a = 0; a < nu; ++a) region.push_back((vs[b] + 1) * fcols + (fd.periodicU ? us[a] : us[a] + 1));
    }
}

// Above this share of a level's points, a rebuild recomputes the whole level (separable subdivision),
// and marking stale gives up on regions.
constexpr double kWholeLevelShare = 0.4;

}  // namespace

HierarchicalSurface::HierarchicalSurface(const TensorSurface& level0) : domain0_(level0.domain()) {
    const SurfaceDomain& d = domain0_;
    d.validate();
    const auto& net = level0.controlPoints();
    if (!d.closedCrown) {
        dofs0_ = net;
    } else {
        const int cols = d.columns();
        dofs0_.assign(net.begin(), net.begin() + static_cast<std::ptrdiff_t>(freeRows()) * cols);
        Vec3 pole = Vec3::Zero(), center = Vec3::Zero(), a = Vec3::Zero(), b = Vec3::Zero();
        const Vec3* ring = &net[static_cast<std::size_t>(d.cellsV) * cols];
        const Vec3* top = &net[static_cast<std::size_t>(d.cellsV + 1) * cols];
        for (int i = 0; i < cols; ++i) {
            pole += top[i] / cols;
            center += ring[i] / cols;
        }
        for (int i = 0; i < cols; ++i) {
            const double th = ringAngle(i, d.cellsU);
            a += (2.0 / cols) * std::cos(th) * (ring[i] - center);
            b += (2.0 / cols) * std::sin(th) * (ring[i] - center);
        }
        dofs0_.insert(dofs0_.end(), {pole, center, a, b});
    }
    cumulative_.emplace_back(d, netFromUnknowns());
    overlays_.resize(1);
}

int HierarchicalSurface::freeRows() const {
    return domain0_.closedCrown ? domain0_.cellsV : domain0_.rows();
}

std::vector<Vec3> HierarchicalSurface::netFromUnknowns() const {
    const SurfaceDomain& d = domain0_;
    if (!d.closedCrown) return dofs0_;
    const int cols = d.columns();
    const std::size_t nFree = static_cast<std::size_t>(d.cellsV) * cols;
    std::vector<Vec3> net(dofs0_.begin(), dofs0_.begin() + static_cast<std::ptrdiff_t>(nFree));
    const Vec3& pole = dofs0_[nFree];
    const Vec3& center = dofs0_[nFree + 1];
    const Vec3& a = dofs0_[nFree + 2];
    const Vec3& b = dofs0_[nFree + 3];
    for (int i = 0; i < cols; ++i) {
        const double th = ringAngle(i, d.cellsU);
        net.push_back(center + std::cos(th) * a + std::sin(th) * b);
    }
    for (int i = 0; i < cols; ++i) net.push_back(pole);
    return net;
}

void HierarchicalSurface::rebuildFrom(int level) {
    for (int l = std::max(level, 0); l < levelCount(); ++l) {
        if (l == 0) {
            cumulative_[0].controlPoints() = netFromUnknowns();
            continue;
        }
        recompute(l, nullptr);
        Overlay& ov = overlays_[l];
        std::fill(ov.stale.begin(), ov.stale.end(), 0);
        ov.staleCount = 0;
    }
}

void HierarchicalSurface::rebuild() {
    rebuildFrom(0);
}

void HierarchicalSurface::setPoint(int level, int st, Vec3 value, bool frameReady) {
    // A point is its subdivided parent plus R * offset. Frames are needed for points that carry an
    // offset; the others get theirs when first moved (frameFor), which keeps a coarse edit or fit step
    // from evaluating every point.
    Overlay& ov = overlays_[level];
    if (const int s = ov.slotOf[st]; s >= 0) {
        if (ov.offset[s] == Vec3::Zero()) {
            ov.frameValid[s] = 0;
            ov.world[s].setZero();
        } else {
            if (!frameReady) {
                const auto [i, j] = domain(level).logicalIndex(st);
                ov.frame[s] = grevilleFrame(cumulative_[level - 1], i, j);
            }
            ov.frameValid[s] = 1;
            ov.world[s] = ov.frame[s] * ov.offset[s];
            value += ov.world[s];
        }
    }
    cumulative_[level].controlPoints()[st] = value;
}

void HierarchicalSurface::recompute(int level, const std::vector<int>* region, bool staleOnly) {
    const TensorSurface& parent = cumulative_[level - 1];
    if (!region) {
        TensorSurface& whole = rebuildScratch().subdivided;
        parent.subdivideInto(whole);
        const std::vector<Vec3>& sub = whole.controlPoints();
        Overlay& ov = overlays_[level];
        auto wanted = [&](int st) {
            const int s = ov.slotOf[st];
            return s >= 0 && (!staleOnly || ov.stale[st]) && ov.offset[s] != Vec3::Zero();
        };
        std::size_t frames = 0;
        for (int s = 0; s < static_cast<int>(ov.storage.size()); ++s) frames += wanted(ov.storage[s]);
        const bool ready = static_cast<double>(frames) > kWholeFrameShare * static_cast<double>(sub.size());
        if (ready) grevilleFrames(parent, wanted, [&](int st, const Mat3& r) { ov.frame[ov.slotOf[st]] = r; });
        for (int st = 0; st < static_cast<int>(sub.size()); ++st)
            if (!staleOnly || ov.stale[st]) setPoint(level, st, sub[st], ready);
        return;
    }
    const SurfaceDomain& fd = domain(level);
    for (int st : *region) {
        const auto [i, j] = fd.logicalIndex(st);
        setPoint(level, st, parent.subdividedControlPoint(i, j));
    }
}

void HierarchicalSurface::markStale(int level, std::vector<int>& changed) {
    RebuildScratch& scratch = rebuildScratch();
    for (int l = level + 1; l < levelCount() && !changed.empty(); ++l) {
        Overlay& ov = overlays_[l];
        const double size = static_cast<double>(ov.stale.size());
        if (ov.staleCount == ov.stale.size()) return;  // then every finer point is stale too
        // Each parent point reaches about 4 refined points once regions merge.
        if (4.0 * static_cast<double>(changed.size()) > kWholeLevelShare * size) {
            markAllStale(l);
            return;
        }
        collectRegion(domain(l - 1), domain(l), changed, scratch.mark, scratch.cells, scratch.region);
        // Points stale already have stale dependents: only the newly stale ones go on.
        scratch.next.clear();
        for (int st : scratch.region)
            if (!ov.stale[st]) {
                ov.stale[st] = 1;
                ++ov.staleCount;
                scratch.next.push_back(st);
            }
        std::swap(changed, scratch.next);
    }
}

void HierarchicalSurface::markAllStale(int level) {
    for (int l = level; l < levelCount(); ++l) {
        Overlay& ov = overlays_[l];
        std::fill(ov.stale.begin(), ov.stale.end(), 1);
        ov.staleCount = ov.stale.size();
    }
}

void HierarchicalSurface::refreshPoints(int level, const std::vector<int>& points) {
    // A stale point has stale dependents, so a level without stale points needs nothing coarser.
    if (level == 0 || !overlays_[level].staleCount) return;
    RebuildScratch& scratch = rebuildScratch();
    std::vector<std::vector<int>>& needed = scratch.needed;
    needed.resize(levelCount());
    // Top down: the stale points wanted on `level`, then the stale parents they read, level by level,
    // until a level needs most of its points (then it and everything coarser are refreshed whole).
    auto keepStale = [&](int l, int st) {
        if (overlays_[l].stale[st] && !scratch.mark[st]) {
            scratch.mark[st] = 1;
            needed[l].push_back(st);
        }
    };
    auto share = [&](int l) { return static_cast<double>(needed[l].size()) / static_cast<double>(domain(l).size()); };
    if (scratch.mark.size() < domain(level).size()) scratch.mark.resize(domain(level).size(), 0);
    needed[level].clear();
    for (int st : points) keepStale(level, st);
    for (int st : needed[level]) scratch.mark[st] = 0;
    int whole = share(level) > kWholeLevelShare ? level : 0, lowest = level;
    for (int l = level; !whole && l > 1 && !needed[l].empty() && overlays_[l - 1].staleCount; --l) {
        // The parent cells of the needed points, then the 4 x 4 parents of each cell.
        const SurfaceDomain& pd = domain(l - 1);
        const SurfaceDomain& fd = domain(l);
        std::vector<int>& cells = scratch.cells;
        cells.clear();
        for (int st : needed[l]) {
            const auto [i, j] = fd.logicalIndex(st);
            const int cell = parentCell(j, pd.cellsV, false) * pd.cellsU + parentCell(i, pd.cellsU, pd.periodicU);
            if (!scratch.mark[cell]) {
                scratch.mark[cell] = 1;
                cells.push_back(cell);
            }
        }
        for (int cell : cells) scratch.mark[cell] = 0;
        needed[l - 1].clear();
        for (int cell : cells) {
            StencilCell sc;
            sc.cu = cell % pd.cellsU;
            sc.cv = cell / pd.cellsU;
            forStencilPoints(pd, sc, [&](int, int index, int, int) { keepStale(l - 1, index); });
        }
        for (int st : needed[l - 1]) scratch.mark[st] = 0;
        lowest = l - 1;
        if (share(l - 1) > kWholeLevelShare) whole = l - 1;
    }
    // Bottom up.
    for (int l = 1; l <= whole; ++l) refreshLevel(l);
    for (int l = std::max(lowest, whole + 1); l <= level; ++l) {
        Overlay& ov = overlays_[l];
        const SurfaceDomain& fd = domain(l);
        for (int st : needed[l]) {
            const auto [i, j] = fd.logicalIndex(st);
            setPoint(l, st, cumulative_[l - 1].subdividedControlPoint(i, j));
            ov.stale[st] = 0;
            --ov.staleCount;
        }
    }
}

void HierarchicalSurface::refreshLevel(int level) {
    Overlay& ov = overlays_[level];
    if (!ov.staleCount) return;
    if (static_cast<double>(ov.staleCount) > kWholeLevelShare * static_cast<double>(ov.stale.size())) {
        recompute(level, nullptr, true);
    } else {
        std::vector<int>& region = rebuildScratch().region;
        region.clear();
        for (int st = 0; st < static_cast<int>(ov.stale.size()); ++st)
            if (ov.stale[st]) region.push_back(st);
        recompute(level, &region);
    }
    std::fill(ov.stale.begin(), ov.stale.end(), 0);
    ov.staleCount = 0;
}

void HierarchicalSurface::refresh() {
    for (int l = 1; l < levelCount(); ++l) refreshLevel(l);
}

bool HierarchicalSurface::upToDate() const {
    for (const Overlay& ov : overlays_)
        if (ov.staleCount) return false;
    return true;
}

void HierarchicalSurface::refreshFinest(const std::vector<int>& points) {
    refreshPoints(levelCount() - 1, points);
}

bool HierarchicalSurface::finestUpToDate(const Stencil& stencil) const {
    const Overlay& ov = overlays_.back();
    if (ov.staleCount)
        for (int k = 0; k < stencil.count; ++k)
            if (ov.stale[stencil.index[k]]) return false;
    return true;
}

SurfacePoint HierarchicalSurface::evaluateFinest(const Stencil& stencil, bool withNormal) const {
    assert(finestUpToDate(stencil));
    return cumulative_.back().evaluate(stencil, withNormal);
}

Vec3 HierarchicalSurface::evaluateFinestPosition(const Stencil& stencil) const {
    assert(finestUpToDate(stencil));
    return cumulative_.back().evaluatePosition(stencil);
}

void HierarchicalSurface::updateLevel0() {
    std::vector<int>& changed = rebuildScratch().changed;
    changed.clear();
    std::vector<Vec3>& net = cumulative_[0].controlPoints();
    const std::vector<Vec3> fresh = netFromUnknowns();
    for (std::size_t k = 0; k < net.size(); ++k)
        if (fresh[k] != net[k]) {
            net[k] = fresh[k];
            changed.push_back(static_cast<int>(k));
        }
    markStale(0, changed);
}

void HierarchicalSurface::updateActiveSlots(int level) {
    Overlay& ov = overlays_[level];
    const SurfaceDomain& pd = domain(level - 1);
    const SurfaceDomain fd = pd.refined();
    std::vector<int> newSlotOf(fd.size(), -1);
    Overlay next;
    next.refined = ov.refined;
    auto refinedCell = [&](int cu, int cv) {
        if (cv < 0 || cv >= pd.cellsV) return true;  // outside the domain: no constraint
        if (pd.periodicU)
            cu = ((cu % pd.cellsU) + pd.cellsU) % pd.cellsU;
        else if (cu < 0 || cu >= pd.cellsU)
            return true;
        return ov.refined[static_cast<std::size_t>(cv) * pd.cellsU + cu] != 0;
    };
    auto floorHalf = [](int k) { return k >= 0 ? k / 2 : -((-k + 1) / 2); };
    const int lastRow = fd.closedCrown ? fd.cellsV - 2 : fd.cellsV + 1;  // crown rows locked
    const int iMin = fd.periodicU ? 0 : -1, iMax = fd.periodicU ? fd.cellsU - 1 : fd.cellsU + 1;
    for (int j = -1; j <= lastRow; ++j) {
        for (int i = iMin; i <= iMax; ++i) {
            // Support of B(t - k) is fine cells k-2..k+1, i.e. parent cells floor((k-2)/2)..floor((k+1)/2).
            bool inside = true;
            for (int cv = floorHalf(j - 2); cv <= floorHalf(j + 1) && inside; ++cv)
                for (int cu = floorHalf(i - 2); cu <= floorHalf(i + 1) && inside; ++cu) inside = refinedCell(cu, cv);
            if (!inside) continue;
            const int st = fd.storageIndex(i, j);
            const int old = ov.slotOf.empty() ? -1 : ov.slotOf[st];
            newSlotOf[st] = static_cast<int>(next.storage.size());
            next.storage.push_back(st);
            next.offset.push_back(old >= 0 ? ov.offset[old] : Vec3::Zero());
            next.world.push_back(Vec3::Zero());
            next.frame.push_back(Mat3::Identity());
            next.frameValid.push_back(0);
        }
    }
    next.slotOf = std::move(newSlotOf);
    next.stale.assign(fd.size(), 0);
    next.fullCell.assign(static_cast<std::size_t>(fd.cellsU) * fd.cellsV, 0);
    for (int cv = 0; cv < fd.cellsV; ++cv)
        for (int cu = 0; cu < fd.cellsU; ++cu) {
            bool full = true;
            for (int b = -1; b <= 2 && full; ++b)
                for (int a = -1; a <= 2 && full; ++a) full = next.slotOf[fd.storageIndex(cu + a, cv + b)] >= 0;
            next.fullCell[static_cast<std::size_t>(cv) * fd.cellsU + cu] = full;
        }
    ov = std::move(next);
}

void HierarchicalSurface::refine(int parentLevel, const std::vector<std::array<int, 2>>& cells) {
    if (parentLevel < 0 || parentLevel >= levelCount())
        throw Error("refine: level " + std::to_string(parentLevel) + " does not exist (the surface has " +
                    std::to_string(levelCount()) + " levels)");
    const int level = parentLevel + 1;
    if (level >= kMaxLevels)
        throw Error("refine: level " + std::to_string(level) + " is past the finest a surface may have (" +
                    std::to_string(kMaxLevels - 1) + ")");
    refresh();
    const SurfaceDomain pd = domain(parentLevel);  // a copy: adding a level reallocates
    if (level == levelCount()) {
        cumulative_.push_back(cumulative_.back().subdivided());
        overlays_.emplace_back();
        overlays_[level].refined.assign(static_cast<std::size_t>(pd.cellsU) * pd.cellsV, 0);
    }
    for (const auto& c : cells) {
        if (c[0] < 0 || c[0] >= pd.cellsU || c[1] < 0 || c[1] >= pd.cellsV)
            throw Error("refine: cell (" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ") is outside level " +
                        std::to_string(parentLevel) + "'s " + std::to_string(pd.cellsU) + "x" +
                        std::to_string(pd.cellsV) + " cells");
        overlays_[level].refined[static_cast<std::size_t>(c[1]) * pd.cellsU + c[0]] = 1;
    }
    updateActiveSlots(level);
    rebuildFrom(level);
}

void HierarchicalSurface::refineAll(int parentLevel) {
    if (parentLevel < 0 || parentLevel >= levelCount())
        throw Error("refine: level " + std::to_string(parentLevel) + " does not exist");
    const SurfaceDomain& pd = domain(parentLevel);
    std::vector<std::array<int, 2>> cells;
    for (int cv = 0; cv < pd.cellsV; ++cv)
        for (int cu = 0; cu < pd.cellsU; ++cu) cells.push_back({cu, cv});
    refine(parentLevel, cells);
}

std::vector<std::array<int, 2>> HierarchicalSurface::refinedCells(int level) const {
    std::vector<std::array<int, 2>> cells;
    const SurfaceDomain& pd = domain(level - 1);
    for (int cv = 0; cv < pd.cellsV; ++cv)
        for (int cu = 0; cu < pd.cellsU; ++cu)
            if (overlays_[level].refined[static_cast<std::size_t>(cv) * pd.cellsU + cu]) cells.push_back({cu, cv});
    return cells;
}

int HierarchicalSurface::slot(int level, int i, int j) const {
    const SurfaceDomain& d = domain(level);
    // A periodic index wraps, but only from the row's own range: (1e9, j) is a mistake, not a point.
    if (j < -1 || j > d.cellsV + 1 || i < -1 || i > d.cellsU + 1) return -1;
    if (d.closedCrown && j == d.cellsV + 1) return -1;  // mirrored row is locked
    return overlays_[level].slotOf[d.storageIndex(i, j)];
}

bool HierarchicalSurface::isActive(int level, int i, int j) const {
    if (level == 0) {
        const SurfaceDomain& d = domain(0);
        return j >= -1 && j <= d.cellsV + 1 && (d.periodicU || (i >= -1 && i <= d.cellsU + 1)) &&
               !(d.closedCrown && j == d.cellsV + 1);
    }
    return slot(level, i, j) >= 0;
}

std::vector<std::array<int, 2>> HierarchicalSurface::activeControlPoints(int level) const {
    std::vector<std::array<int, 2>> out;
    for (int st : overlays_[level].storage) out.push_back(domain(level).logicalIndex(st));
    return out;
}

TensorSurface HierarchicalSurface::levelContribution(int level) const {
    assert(upToDate());
    if (level == 0) return cumulative_[0];
    TensorSurface t(domain(level));
    const Overlay& ov = overlays_[level];
    for (std::size_t s = 0; s < ov.storage.size(); ++s) t.controlPoints()[ov.storage[s]] = ov.world[s];
    return t;
}

Vec3 HierarchicalSurface::controlPoint(int level, int i, int j) const {
    assert(upToDate());
    return cumulative_[level].controlPoint(i, j);
}

void HierarchicalSurface::moveControlPoint(int level, int i, int j, const Vec3& delta) {
    moveControlPoints(level, {{i, j}}, {delta});
}

void HierarchicalSurface::moveControlPoints(int level, const std::vector<std::array<int, 2>>& points,
                                            const std::vector<Vec3>& deltas) {
    assert(points.size() == deltas.size());
    std::vector<int> dofs;
    std::vector<Vec3> moves;
    const SurfaceDomain& d = domain(0);
    for (std::size_t k = 0; k < points.size(); ++k) {
        const auto [i, j] = points[k];
        const Vec3& delta = deltas[k];
        if (!isActive(level, i, j))
            throw Error("control point (" + std::to_string(i) + ", " + std::to_string(j) + ") of level " +
                        std::to_string(level) + " is not editable (outside the refined region or locked at the crown)");
        if (level > 0) {
            dofs.push_back(slot(level, i, j));
            moves.push_back(delta);
            continue;
        }
        const int cols = d.columns();
        const int st = d.storageIndex(i, j);
        const int row = st / cols, col = st % cols;
        const int base = d.cellsV * cols;
        if (!d.closedCrown || row < d.cellsV) {
            dofs.push_back(st);
            moves.push_back(delta);
        } else if (row == d.cellsV + 1) {
            dofs.push_back(base);  // the pole
            moves.push_back(delta);
        } else {
            // Ring point: P = M + cos A + sin B; the least-norm change of (M, A, B) moving it by delta.
            const double th = ringAngle(col, d.cellsU);
            dofs.insert(dofs.end(), {base + 1, base + 2, base + 3});
            moves.insert(moves.end(), {delta / 2.0, std::cos(th) * delta / 2.0, std::sin(th) * delta / 2.0});
        }
    }
    if (!dofs.empty()) addDisplacements(level, dofs, moves);
}

Vec3 HierarchicalSurface::offset(int level, int i, int j) const {
    const int s = level > 0 ? slot(level, i, j) : -1;
    if (s < 0)
        throw Error("control point (" + std::to_string(i) + ", " + std::to_string(j) + ") of level " +
                    std::to_string(level) + " has no offset");
    return overlays_[level].offset[s];
}

void HierarchicalSurface::setOffset(int level, int i, int j, const Vec3& localOffset) {
    setOffsets(level, {{i, j}}, {localOffset});
}

void HierarchicalSurface::setOffsets(int level, const std::vector<std::array<int, 2>>& points,
                                     const std::vector<Vec3>& localOffsets) {
    assert(points.size() == localOffsets.size());
    refresh();
    std::vector<int>& changed = rebuildScratch().changed;
    changed.clear();
    for (std::size_t k = 0; k < points.size(); ++k) {
        const int s = level > 0 ? slot(level, points[k][0], points[k][1]) : -1;
        if (s < 0)
            throw Error("control point (" + std::to_string(points[k][0]) + ", " + std::to_string(points[k][1]) +
                        ") of level " + std::to_string(level) + " is not active");
        overlays_[level].offset[s] = localOffsets[k];
        changed.push_back(overlays_[level].storage[s]);
    }
    const bool whole =
        static_cast<double>(changed.size()) > kWholeLevelShare * static_cast<double>(domain(level).size());
    recompute(level, whole ? nullptr : &changed);
    markStale(level, changed);
    refresh();
}

Mat3 HierarchicalSurface::frame(int level, int i, int j) const {
    const int s = level > 0 ? slot(level, i, j) : -1;
    if (s < 0)
        throw Error("control point (" + std::to_string(i) + ", " + std::to_string(j) + ") of level " +
                    std::to_string(level) + " has no frame");
    assert(upToDate());
    return computeFrame(level, s);
}

Mat3 HierarchicalSurface::computeFrame(int level, int s) const {
    const Overlay& ov = overlays_[level];
    if (ov.frameValid[s]) return ov.frame[s];
    const auto [i, j] = domain(level).logicalIndex(ov.storage[s]);
    return grevilleFrame(cumulative_[level - 1], i, j);
}

const Mat3& HierarchicalSurface::frameFor(int level, int s) {
    Overlay& ov = overlays_[level];
    if (!ov.frameValid[s]) {
        ov.frame[s] = computeFrame(level, s);
        ov.frameValid[s] = 1;
    }
    return ov.frame[s];
}

void HierarchicalSurface::transform(const RigidTransform& motion) {
    const SurfaceDomain& d = domain(0);
    const std::size_t nPoints = d.closedCrown ? dofs0_.size() - 2 : dofs0_.size();  // A, B are vectors
    for (std::size_t k = 0; k < dofs0_.size(); ++k)
        dofs0_[k] = k < nPoints ? motion.apply(dofs0_[k]) : motion.applyToVector(dofs0_[k]);
    rebuildFrom(0);
}

void HierarchicalSurface::transform(const Mat3& linear, const Vec3& translation, double detailScale) {
    const SurfaceDomain& d = domain(0);
    const std::size_t nPoints = d.closedCrown ? dofs0_.size() - 2 : dofs0_.size();  // A, B are vectors
    for (std::size_t k = 0; k < dofs0_.size(); ++k)
        dofs0_[k] = k < nPoints ? Vec3(linear * dofs0_[k] + translation) : Vec3(linear * dofs0_[k]);
    for (std::size_t level = 1; level < overlays_.size(); ++level)
        for (Vec3& o : overlays_[level].offset) o *= detailScale;
    rebuildFrom(0);
}

int HierarchicalSurface::dofCount(int level) const {
    return level == 0 ? static_cast<int>(dofs0_.size()) : static_cast<int>(overlays_[level].storage.size());
}

double HierarchicalSurface::coverage(int level, double u, double v) const {
    if (level == 0) return 1.0;
    const SurfaceDomain& d = domain(level);
    const StencilCell cell = stencilCell(d, u, v);
    if (overlays_[level].fullCell[static_cast<std::size_t>(cell.cv) * d.cellsU + cell.cu]) return 1.0;
    const DofStencil s = dofStencil(level, u, v, false);
    double sum = 0.0;
    for (int e = 0; e < s.count; ++e) sum += s.w[e];
    return sum;
}

DofStencil HierarchicalSurface::dofStencil(int level, double u, double v, bool derivatives) const {
    const SurfaceDomain& d = domain(level);
    DofStencil ds;
    if (level > 0 && !derivatives) {  // the common case of large fits, without an intermediate Stencil
        const StencilCell cell = stencilCell(d, u, v);
        const std::array<double, 4> bu = cubicValues(cell.su), bv = cubicValues(cell.sv);
        const std::vector<int>& slotOf = overlays_[level].slotOf;
        forStencilPoints(d, cell, [&](int, int index, int a, int b) {
            if (const int s = slotOf[index]; s >= 0) {
                ds.dof[ds.count] = s;
                ds.w[ds.count++] = bu[a] * bv[b];
            }
        });
        return ds;
    }
    const Stencil st = makeStencil(d, u, v, derivatives);
    auto append = [&](int dof, double scale, int k) {
        const int m = ds.count++;
        ds.dof[m] = dof;
        ds.w[m] = scale * st.w[k];
        ds.wu[m] = scale * st.wu[k];
        ds.wv[m] = scale * st.wv[k];
    };
    if (level > 0) {  // distinct storage points: no merging needed
        const Overlay& ov = overlays_[level];
        for (int k = 0; k < st.count; ++k)
            if (const int s = ov.slotOf[st.index[k]]; s >= 0) append(s, 1.0, k);
        return ds;
    }
    // Level 0: free points are distinct (the mirrored row reads the ring, a crown unknown); the crown
    // unknowns C, M, A, B gather the weights of all the points they place.
    const int cols = d.columns();
    const int base = d.cellsV * cols;
    int firstCrown = -1;
    auto merge = [&](int dof, double scale, int k) {
        if (firstCrown >= 0)
            for (int m = firstCrown; m < ds.count; ++m)
                if (ds.dof[m] == dof) {
                    ds.w[m] += scale * st.w[k];
                    ds.wu[m] += scale * st.wu[k];
                    ds.wv[m] += scale * st.wv[k];
                    return;
                }
        if (firstCrown < 0) firstCrown = ds.count;
        append(dof, scale, k);
    };
    for (int k = 0; k < st.count; ++k) {
        const int row = st.index[k] / cols, col = st.index[k] % cols;
        if (!d.closedCrown || row < d.cellsV) {
            append(st.index[k], 1.0, k);
        } else if (row == d.cellsV + 1) {
            merge(base, 1.0, k);  // the pole
        } else {
            const double th = ringAngle(col, d.cellsU);
            merge(base + 1, 1.0, k);
            merge(base + 2, std::cos(th), k);
            merge(base + 3, std::sin(th), k);
        }
    }
    return ds;
}

void HierarchicalSurface::addDisplacements(int level, const std::vector<int>& dofs, const std::vector<Vec3>& deltas) {
    addDisplacementsDeferred(level, dofs, deltas);
    refresh();
}

void HierarchicalSurface::addDisplacementsDeferred(int level, const std::vector<int>& dofs,
                                                   const std::vector<Vec3>& deltas) {
    assert(dofs.size() == deltas.size());
    if (level == 0) {
        for (std::size_t k = 0; k < dofs.size(); ++k) dofs0_[dofs[k]] += deltas[k];
        updateLevel0();
        return;
    }
    Overlay& ov = overlays_[level];
    auto& net = cumulative_[level].controlPoints();
    std::vector<int>& changed = rebuildScratch().changed;
    changed.clear();
    for (int s : dofs) changed.push_back(ov.storage[s]);
    refreshPoints(level, changed);  // their values, and their parents for the frames
    std::size_t missing = 0;
    for (int s : dofs) missing += !ov.frameValid[s];
    if (static_cast<double>(missing) > kWholeFrameShare * static_cast<double>(domain(level).size())) {
        std::vector<std::uint8_t>& want = rebuildScratch().mark;
        want.assign(domain(level).size(), 0);
        for (int s : dofs)
            if (!ov.frameValid[s]) want[ov.storage[s]] = 1;
        grevilleFrames(
            cumulative_[level - 1], [&](int st) { return want[st] != 0; },
            [&](int st, const Mat3& r) {
                const int s = ov.slotOf[st];
                ov.frame[s] = r;
                ov.frameValid[s] = 1;
            });
        std::fill(want.begin(), want.end(), 0);
    }
    for (std::size_t k = 0; k < dofs.size(); ++k) {
        const int s = dofs[k];
        const int st = ov.storage[s];
        ov.offset[s] += frameFor(level, s).transpose() * deltas[k];
        ov.world[s] += deltas[k];
        net[st] += deltas[k];
    }
    markStale(level, changed);
}

void HierarchicalSurface::setLevel0Unknowns(const std::vector<Vec3>& values) {
    if (values.size() != dofs0_.size())
        throw Error("level 0 has " + std::to_string(dofs0_.size()) + " unknowns, got " + std::to_string(values.size()));
    dofs0_ = values;
    updateLevel0();
    refresh();
}

}  // namespace likeness::spline
