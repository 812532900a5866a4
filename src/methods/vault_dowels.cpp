// Scalp dowels over the vault (see vault_dowels.h). The seeds fit only the face's landmarks; seed 002's
// artist added dowels by hand where the generic head strayed from the skull, and this is that step,
// automated for the part of the head no catalogue covers.
#include "methods/vault_dowels.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace likeness::methods {
namespace {

// Points kept at least `spacing` apart, greedily in the given order, with a hash grid of cell `spacing`.
class SpacingFilter {
  public:
    explicit SpacingFilter(double spacing) : spacing_(spacing) {}
    bool accept(const Vec3& p) {
        const std::array<long, 3> c = cell(p);
        for (long dx = -1; dx <= 1; ++dx)
            for (long dy = -1; dy <= 1; ++dy)
                for (long dz = -1; dz <= 1; ++dz) {
                    const auto it = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
                    if (it == cells_.end()) continue;
                    for (const Vec3& q : it->second)
                        if ((q - p).squaredNorm() < spacing_ * spacing_) return false;
                }
        cells_[key(c)].push_back(p);
        return true;
    }

  private:
    std::array<long, 3> cell(const Vec3& p) const {
        return {static_cast<long>(std::floor(p.x() / spacing_)), static_cast<long>(std::floor(p.y() / spacing_)),
                static_cast<long>(std::floor(p.z() / spacing_))};
    }
    static long key(const std::array<long, 3>& c) {
        return (c[0] * 73856093L) ^ (c[1] * 19349663L) ^ (c[2] * 83492791L);
    }

    double spacing_;
    std::unordered_map<long, std::vector<Vec3>> cells_;
};

}  // namespace

double vaultStartV(const std::vector<Vec2>& uvs) {
    // The face's centre around the head: the circular mean of u.
    double c = 0, s = 0;
    for (const Vec2& uv : uvs) {
        c += std::cos(2 * M_PI * uv.x());
        s += std::sin(2 * M_PI * uv.x());
    }
    const double centre = std::atan2(s, c) / (2 * M_PI);
    double lateral = -1, highest = 0;
    for (const Vec2& uv : uvs) {
        double turn = std::fabs(uv.x() - centre);
        turn -= std::floor(turn);
        turn = std::min(turn, 1 - turn);
        if (turn >= 0.15) lateral = std::max(lateral, uv.y());
        highest = std::max(highest, uv.y());
    }
    return lateral >= 0 ? lateral : highest;
}

std::vector<forensic::Dowel> generateVaultDowels(const forensic::SkullModel& skull,
                                                 const spline::HierarchicalSurface& head, double vaultFromV,
                                                 const std::vector<Vec3>& avoid, const VaultDowelOptions& options,
                                                 VaultDowelReport* report) {
    VaultDowelReport counts;
    std::vector<forensic::Dowel> dowels;
    // A parameter grid fine enough that neighbouring samples are a few mm apart on an adult head, thinned
    // to the spacing from the crown down (so the pole region is sampled first and evenly).
    const int nu = 192, nv = 96;
    SpacingFilter spacing(options.spacingMm);
    const double cosTurn = std::cos(options.maxTurnDeg * M_PI / 180.0);
    const double clear2 = options.clearanceMm * options.clearanceMm;
    for (int j = nv; j >= 0; --j) {
        const double v = vaultFromV + (1.0 - vaultFromV) * j / nv;
        for (int i = 0; i < nu; ++i) {
            const double u = (i + 0.5 * (j % 2)) / nu;
            const spline::SurfacePoint p = head.evaluate(u, std::min(v, 1.0));
            if (!p.normal.allFinite() || p.normal.squaredNorm() < 0.5) continue;
            if (!spacing.accept(p.position)) continue;
            const bool crowded = std::any_of(avoid.begin(), avoid.end(),
                                             [&](const Vec3& t) { return (t - p.position).squaredNorm() < clear2; });
            if (crowded) continue;
            ++counts.candidates;
            raycast::Ray ray;
            ray.origin = p.position + options.searchOutMm * p.normal;
            ray.direction = -p.normal;
            ray.tFar = options.searchOutMm + options.searchInMm;
            const raycast::Hit hit = skull.scene().intersect(ray);
            if (!hit.hit) {
                ++counts.droppedNoBone;
                continue;
            }
            const Vec3 normal = skull.stableNormal(hit.point, options.normalRadiusMm);
            if (normal.dot(p.normal) < cosTurn) {
                ++counts.droppedTurned;
                continue;
            }
            forensic::Dowel d;
            d.position = hit.point;
            d.direction = normal;
            d.hasDirection = true;
            // The head's own distance from the bone along the dowel, where it clears the scalp.
            const double headDistance = (p.position - hit.point).dot(normal);
            d.depthMm = std::max(options.scalpMm, headDistance);
            d.uv = Vec2(u, std::min(v, 1.0));
            d.set = "vault";
            dowels.push_back(std::move(d));
        }
    }
    if (report) *report = counts;
    return dowels;
}

}  // namespace likeness::methods
