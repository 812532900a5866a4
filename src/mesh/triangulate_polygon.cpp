// Ear clipping (Meisters, "Polygons have ears", Amer. Math. Monthly 82, 1975): a corner whose triangle
// with its two neighbours is convex and holds no other corner is cut off, until three corners remain.
// Only reflex corners need testing against such a triangle (the corner inside it farthest from the
// cut is reflex), and the test looks them up in a uniform grid. The polygon is projected onto the plane of its
// Newell normal (Sutherland, Sproull & Schumacker 1974): the area-weighted normal of a non-planar polygon.
#include "mesh/triangulate_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace likeness::mesh {
namespace {

// Below this |cross| / (longest edge)², a triangle of a polygon counts as having no area.
constexpr double kFlatTriangle = 1e-12;

// Convex polygons of up to this many corners are fanned from their first corner. Larger ones are ear-clipped
// too: a fan of n slivers as long as the polygon is wide costs whoever samples the mesh dearly.
constexpr std::size_t kFanCorners = 16;

// The polygon's corners with cyclic consecutive repeats removed; adds the number removed to `dropped`.
std::vector<int> distinctCorners(std::span<const int> corners, std::size_t& dropped) {
    std::vector<int> ring;
    ring.reserve(corners.size());
    for (int c : corners)
        if (ring.empty() || ring.back() != c) ring.push_back(c);
    while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
    dropped += corners.size() - ring.size();
    return ring;
}

// Twice the area vector of the polygon (Newell); where it vanishes (a figure eight whose lobes cancel),
// the largest corner-triangle normal about the centroid, so that the lobes still get a plane.
Vec3 polygonNormal(const std::vector<Vec3>& positions, const std::vector<int>& ring) {
    Vec3 centroid = Vec3::Zero();
    for (int c : ring) centroid += positions[c];
    centroid /= static_cast<double>(ring.size());
    Vec3 n = Vec3::Zero(), fallback = Vec3::Zero();  // about the centroid: no cancellation far from the origin
    double scale = 0.0, best = 0.0;
    for (std::size_t k = 0; k < ring.size(); ++k) {
        const Vec3 a = positions[ring[k]] - centroid, b = positions[ring[(k + 1) % ring.size()]] - centroid;
        scale = std::max(scale, a.squaredNorm());
        const Vec3 c = a.cross(b);
        n += c;
        if (c.norm() > best) {
            best = c.norm();
            fallback = c;
        }
    }
    return n.norm() > 1e-9 * scale ? n : fallback;
}

double cross(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// True when the counter-clockwise polygon `p` turns left (or goes straight) at every corner and turns
// once in all: convex and simple, so a fan covers it.
bool isConvex(const std::vector<Vec2>& p) {
    double turning = 0.0;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const Vec2& a = p[(k + p.size() - 1) % p.size()];
        const Vec2 e0 = p[k] - a, e1 = p[(k + 1) % p.size()] - p[k];
        const double c = e0.x() * e1.y() - e0.y() * e1.x();
        if (c < 0.0) return false;
        turning += std::atan2(c, e0.dot(e1));
    }
    return std::abs(turning - 2.0 * std::numbers::pi) < 1e-6;
}

// Corners of a polygon bucketed in a uniform grid over its box, about one cell per corner (at most 4096²).
class CornerGrid {
  public:
    // What a visit to a corner decides: look on, forget the corner (it can no longer block), or stop.
    enum class Visit { Keep, Forget, Stop };

    explicit CornerGrid(const std::vector<Vec2>& p) : p_(p) {
        for (const Vec2& q : p) lo_ = lo_.cwiseMin(q), hi_ = hi_.cwiseMax(q);
        const Vec2 size = (hi_ - lo_).cwiseMax(1e-300);
        const double count = std::max<double>(1.0, static_cast<double>(p.size()));
        cell_ = std::max({std::sqrt(size.x() * size.y() / count), size.maxCoeff() / std::min(count, 4096.0), 1e-300});
        nx_ = std::clamp(static_cast<int>(size.x() / cell_) + 1, 1, 4096);
        ny_ = std::clamp(static_cast<int>(size.y() / cell_) + 1, 1, 4096);
        cells_.resize(static_cast<std::size_t>(nx_) * ny_);
        rowCount_.assign(ny_, 0);
        blockCount_.assign(static_cast<std::size_t>(ny_) * blocksPerRow(), 0);
    }

    void insert(int k) {
        const int y = cellOf(p_[k].y(), lo_.y(), ny_);
        const int x = cellOf(p_[k].x(), lo_.x(), nx_);
        cells_[x + nx_ * y].push_back(k);
        ++rowCount_[y];
        ++blockCount_[y * blocksPerRow() + x / kBlock];
    }

    // Calls `visit(corner)` for the corners in the cells that meet triangle ABC, row by row so that a long
    // thin triangle costs its length in cells, not its box; true when a visit said Stop.
    template <typename VisitCorner>
    bool any(const Vec2& A, const Vec2& B, const Vec2& C, VisitCorner visit) {
        const Vec2 lo = A.cwiseMin(B).cwiseMin(C), hi = A.cwiseMax(B).cwiseMax(C);
        const int y0 = cellOf(lo.y(), lo_.y(), ny_), y1 = cellOf(hi.y(), lo_.y(), ny_);
        for (int y = y0; y <= y1; ++y) {
            if (rowCount_[y] == 0) continue;
            // The triangle's x-extent within the row's band (the whole band for the grid's edge rows).
            const double bandLo = y == 0 ? -std::numeric_limits<double>::infinity() : lo_.y() + y * cell_;
            const double bandHi = y == ny_ - 1 ? std::numeric_limits<double>::infinity() : lo_.y() + (y + 1) * cell_;
            double xLo = std::numeric_limits<double>::infinity(), xHi = -xLo;
            const Vec2* corners[3] = {&A, &B, &C};
            for (int e = 0; e < 3; ++e) {
                const Vec2 &P = *corners[e], &Q = *corners[(e + 1) % 3];
                const double tLo = std::max(bandLo, std::min(P.y(), Q.y())),
                             tHi = std::min(bandHi, std::max(P.y(), Q.y()));
                if (tLo > tHi) continue;  // the edge misses the band
                for (const double yy : {tLo, tHi}) {
                    const double x = Q.y() == P.y() ? P.x() : P.x() + (Q.x() - P.x()) * (yy - P.y()) / (Q.y() - P.y());
                    xLo = std::min({xLo, x, Q.y() == P.y() ? Q.x() : x});
                    xHi = std::max({xHi, x, Q.y() == P.y() ? Q.x() : x});
                }
            }
            if (xLo > xHi) continue;
            const int x0 = cellOf(xLo, lo_.x(), nx_), x1 = cellOf(xHi, lo_.x(), nx_);
            for (int x = x0; x <= x1; ++x) {
                int& block = blockCount_[y * blocksPerRow() + x / kBlock];
                if (block == 0) {
                    x = (x / kBlock + 1) * kBlock - 1;
                    continue;
                }
                std::vector<int>& cell = cells_[x + nx_ * y];
                for (std::size_t i = 0; i < cell.size();) {
                    const Visit v = visit(cell[i]);
                    if (v == Visit::Stop) return true;
                    if (v == Visit::Keep) {
                        ++i;
                    } else {
                        cell[i] = cell.back();
                        cell.pop_back();
                        --rowCount_[y];
                        --block;
                    }
                }
            }
        }
        return false;
    }

  private:
    static constexpr int kBlock = 64;  // cells per block of a row, counted to skip empty stretches at once

    int blocksPerRow() const { return (nx_ + kBlock - 1) / kBlock; }

    int cellOf(double v, double lo, int n) const {
        return static_cast<int>(std::clamp((v - lo) / cell_, 0.0, n - 1.0));
    }

    const std::vector<Vec2>& p_;
    Vec2 lo_ = Vec2::Constant(std::numeric_limits<double>::infinity());
    Vec2 hi_ = Vec2::Constant(-std::numeric_limits<double>::infinity());
    double cell_ = 1.0;
    int nx_ = 1, ny_ = 1;
    std::vector<std::vector<int>> cells_;
    std::vector<int> rowCount_;    // corners held per row, to skip empty rows at once
    std::vector<int> blockCount_;  // corners held per block of kBlock cells of a row
};

// Ear clipping of the counter-clockwise polygon `p` (corners 0..n-1), reporting triangles as corner triples.
// The grid holds the corners that can block an ear: reflex ones and spike tips. A corner on a straight run
// cannot be the only corner inside a candidate ear (a reflex one would be too), so long straight runs cost
// nothing. A corner's turn changes only when a neighbour is cut, so those two are re-examined then.
class EarClipper {
  public:
    explicit EarClipper(const std::vector<Vec2>& p)
        : p_(p), prev_(p.size()), next_(p.size()), inGrid_(p.size(), 0), grid_(p) {
        const int n = static_cast<int>(p.size());
        for (int k = 0; k < n; ++k) {
            prev_[k] = (k + n - 1) % n;
            next_[k] = (k + 1) % n;
        }
        for (int k = 0; k < n; ++k) track(k);
    }

    // Emits n - 2 triangles through `emit(a, b, c)`. Candidates are taken in rounds: every convex corner
    // at the start, then the two neighbours of each cut, the only corners whose ear test can change (so
    // about 3n tests in all). A corner whose neighbour was cut waits for the next round, so each round cuts
    // every other corner of a convex run and the triangles stay short (a fan of long slivers is what
    // walking on would give). When no candidate is left early (a self-intersecting polygon), a convex corner
    // is cut regardless, else any corner.
    template <typename Emit>
    void run(Emit emit) {
        int remaining = static_cast<int>(p_.size());
        std::vector<int> current, next, touched(p_.size(), -1), queued(p_.size(), -1);
        const auto defer = [&](int k, int round) {  // into the next round, once
            if (queued[k] == round) return;
            queued[k] = round;
            next.push_back(k);
        };
        for (int k = 0; k < remaining; ++k)
            if (turn(k) > 0.0) current.push_back(k);
        std::size_t head = 0;
        int round = 0, last = 0;  // `last`: a corner still in the polygon
        while (remaining > 3) {
            int b = -1;
            while (b < 0) {
                if (head == current.size()) {
                    if (next.empty()) break;
                    current.swap(next);
                    next.clear();
                    head = 0;
                    ++round;
                }
                const int k = current[head++];
                if (isRemoved(k)) continue;
                if (touched[k] == round)
                    defer(k, round);
                else if (turn(k) > 0.0 && isEar(prev_[k], k, next_[k]))
                    b = k;
            }
            if (b < 0) b = anyConvexCorner(last);
            const int a = prev_[b], c = next_[b];
            emit(a, b, c);
            next_[a] = c;
            prev_[c] = a;
            track(a);
            track(c);
            touched[a] = touched[c] = round;
            for (const int k : {a, c, prev_[a], next_[c]}) defer(k, round);  // the last two: see foldsBack
            last = c;
            --remaining;
        }
        emit(prev_[last], last, next_[last]);
    }

  private:
    double turn(int k) const { return cross(p_[prev_[k]], p_[k], p_[next_[k]]); }

    // The first convex corner walking on from `start`, else `start`: the fallback when no ear is known.
    int anyConvexCorner(int start) const {
        int k = start;
        do {
            if (turn(k) > 0.0) return k;
            k = next_[k];
        } while (k != start);
        return start;
    }
    bool isRemoved(int k) const { return prev_[next_[k]] != k; }  // a cut corner keeps its old next_

    // True for a corner that may block an ear: reflex, or the tip of a spike (the edges fold back).
    bool canBlock(int k) const {
        const double t = turn(k);
        return t < 0.0 || (t == 0.0 && (p_[prev_[k]] - p_[k]).dot(p_[next_[k]] - p_[k]) > 0.0);
    }

    void track(int k) {
        if (!inGrid_[k] && canBlock(k)) {
            inGrid_[k] = 1;
            grid_.insert(k);
        }
    }

    // True when the edge from `from` to `to`'s neighbour `beyond` doubles back along the cut `from`-`to`: the
    // cut would run along a straight stretch of the boundary, whose corners are not in the grid, and leave it
    // as a flat sliver. (It depends on `beyond`, so the corners two steps from a cut are re-queued too.)
    bool foldsBack(int from, int to, int beyond) const {
        const Vec2 &F = p_[from], &T = p_[to], &N = p_[beyond];
        return cross(F, T, N) == 0.0 && (F - T).dot(N - T) > 0.0;
    }

    bool isEar(int a, int b, int c) {
        if (foldsBack(a, c, next_[c]) || foldsBack(c, a, prev_[a])) return false;
        const Vec2 &A = p_[a], &B = p_[b], &C = p_[c];
        return !grid_.any(A, B, C, [&](int r) {
            if (r == a || r == b || r == c) return CornerGrid::Visit::Keep;
            if (isRemoved(r) || !canBlock(r)) {
                inGrid_[r] = 0;
                return CornerGrid::Visit::Forget;
            }
            const Vec2& P = p_[r];
            if (P == A || P == B || P == C) return CornerGrid::Visit::Keep;  // the polygon touches itself here
            const bool inside = cross(A, B, P) >= 0.0 && cross(B, C, P) >= 0.0 && cross(C, A, P) >= 0.0;
            return inside ? CornerGrid::Visit::Stop : CornerGrid::Visit::Keep;
        });
    }

    const std::vector<Vec2>& p_;
    std::vector<int> prev_, next_;
    std::vector<char> inGrid_;
    CornerGrid grid_;
};

// The corners projected onto the plane through the origin normal to `n`, counter-clockwise seen from n.
std::vector<Vec2> project(const std::vector<Vec3>& positions, const std::vector<int>& ring, const Vec3& n) {
    const Vec3 w = n.normalized();
    const Vec3 u = w.unitOrthogonal(), v = w.cross(u);
    std::vector<Vec2> p;
    p.reserve(ring.size());
    for (int c : ring) p.emplace_back(positions[c].dot(u), positions[c].dot(v));
    return p;
}

}  // namespace

PolygonDrops triangulatePolygon(const std::vector<Vec3>& positions, std::span<const int> corners,
                                std::vector<Eigen::Vector3i>& faces) {
    PolygonDrops drops;
    const std::vector<int> ring = distinctCorners(corners, drops.corners);
    if (ring.size() < 3) {
        drops.triangles += 1;
        return drops;
    }
    if (ring.size() == 3) {
        faces.emplace_back(ring[0], ring[1], ring[2]);
        return drops;
    }
    const auto emit = [&](int a, int b, int c) {
        const Vec3 &A = positions[ring[a]], &B = positions[ring[b]], &C = positions[ring[c]];
        const double longest = std::max({(B - A).squaredNorm(), (C - B).squaredNorm(), (A - C).squaredNorm()});
        if ((B - A).cross(C - A).norm() <= kFlatTriangle * longest)
            ++drops.triangles;
        else
            faces.emplace_back(ring[a], ring[b], ring[c]);
    };
    const Vec3 n = polygonNormal(positions, ring);
    const std::vector<Vec2> p = n.norm() > 0.0 ? project(positions, ring, n) : std::vector<Vec2>();
    if (p.empty() || (ring.size() <= kFanCorners && isConvex(p))) {
        for (int k = 1; k + 1 < static_cast<int>(ring.size()); ++k) emit(0, k, k + 1);
        return drops;
    }
    EarClipper(p).run(emit);
    return drops;
}

}  // namespace likeness::mesh
