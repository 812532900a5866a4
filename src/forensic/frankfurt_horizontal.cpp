// The Frankfurt horizontal (orbitale–porion plane) estimated in the projections of seed 000's automatic
// placement (section III.A: "the skull needs to be oriented previously"): orbitale from vertical front-
// projection scans through the orbit, porion from the ear opening found as a pit of the side projection, the
// estimate checked for plausibility, and the frame turned about its left-right axis to level it.
//
// Orbitale: the lowest point of the orbit's lower margin, from vertical front-projection scans across the
// middle 70 % of the orbit's breadth (the bottom of the deep run through the orbit centre; the point is the rim
// just below it), ignoring columns more than 8 mm below the columns' median.
//
// Porion: the top of the external acoustic meatus, found in the lateral projection. It is expected 78 mm behind
// the orbitale at its height (FrankfurtOptions). The lateral offsets w(y, z) of a 60 × 60 mm window around that
// place are closed morphologically (a 7 mm disk: dilation then erosion), which fills holes narrower than 14 mm;
// pixels at least 5 mm below the closed surface, or without bone, are pits. The pit component (4-connected,
// 10–300 mm², not touching the window's edge) nearest the expected place, within 25 mm of it, is the meatus;
// porion is the bone just above its highest pixel. Nothing is found on a skull whose meatus is closed or
// shallow (a smoothed mean skull).
//
// Where the constants come from: none is in the seeds. "Tuned" below means chosen by looking at the estimate on
// the development skulls (cthead, whose ear openings are open; mean-skull-skin, whose are not), not fitted.
#include "forensic/frankfurt_horizontal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

namespace likeness::forensic {
namespace {

constexpr double kStep = 0.5;  // scan step, mm (the resolution of the projections the user reads, too)
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- orbitale
// The scan columns cover the orbit's breadth but this fraction at each end (the middle 70 %), where the rays
// would graze the medial and lateral walls. Tuned.
constexpr double kOrbitaleEndFraction = 0.15;
// Each column is scanned down at most this far from the orbit's centre height, mm (an adult orbit is about
// 35 mm high, so the floor lies within about 20 mm of the centre). Tuned.
constexpr double kOrbitaleScanMm = 40.0;
// Columns whose rim lies more than this below the columns' median height ran on past the orbit floor (into the
// maxillary sinus of a CT with thin bone), mm. Tuned on cthead.
constexpr double kOrbitaleBelowMedianMm = 8.0;

// ---- porion
// The search window in the side projection around the expected place, mm: this wide and high, reaching this far
// behind and below it (more below: the expected height is the orbitale's, and the meatus' centre lies below its
// top, the porion). Tuned.
constexpr double kPorionWindowMm = 60.0;
constexpr double kPorionWindowBehindMm = 30.0;
constexpr double kPorionWindowBelowMm = 35.0;
// A ray of the window that finds no bone counts as this much deeper than the deepest bone seen, mm: a hole
// through the skull is a pit. Any value above the pit depth works.
constexpr double kMissingBoneDepthMm = 20.0;
// The radius of the disk the lateral surface is closed with, mm: fills holes narrower than twice it (an adult
// meatus is about 7–10 mm across). Tuned.
constexpr double kClosingRadiusMm = 7.0;
// Pixels at least this far below the closed surface are pits, mm. Tuned.
constexpr double kPitDepthMm = 5.0;
// A pit component of this area is a meatus candidate, mm²: smaller ones are pores and foramina, larger ones the
// gaps of a skull base or a cut. Tuned.
constexpr double kPitMinAreaMm2 = 10.0;
constexpr double kPitMaxAreaMm2 = 300.0;

std::string fmt(const char* f, double a, double b) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, f, a, b);
    return buffer;
}

}  // namespace

std::optional<Vec3> findOrbitale(const ProjectionRays& rays, const OrbitOutline& orbit, int s, double nasionZ) {
    const double yc = 0.5 * (orbit.top + orbit.bottom);
    std::vector<Vec3> rims;
    const double u0 = orbit.medial + kOrbitaleEndFraction * (orbit.lateral - orbit.medial),
                 u1 = orbit.lateral - kOrbitaleEndFraction * (orbit.lateral - orbit.medial);
    for (double u = u0; u <= u1; u += kStep) {
        double y = yc, lastDeep = yc;
        int gap = 0;
        for (; y >= yc - kOrbitaleScanMm; y -= kStep) {
            const auto h = rays.front(s * u, y);
            if (!h || h->z() < nasionZ - kOrbitDepthBehindNasionMm) {
                lastDeep = y;
                gap = 0;
            } else if (++gap > kOrbitBoneGapSamples) {
                break;
            }
        }
        if (const auto rim = rays.front(s * u, lastDeep - kStep)) rims.push_back(*rim);
    }
    if (rims.empty()) return std::nullopt;
    // The lowest of the columns within kOrbitaleBelowMedianMm of their median height.
    std::vector<double> heights;
    for (const Vec3& r : rims) heights.push_back(r.y());
    std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
    const double median = heights[heights.size() / 2];
    std::optional<Vec3> best;
    for (const Vec3& r : rims)
        if (r.y() >= median - kOrbitaleBelowMedianMm && (!best || r.y() < best->y())) best = r;
    return best;
}

std::optional<Vec3> findPorion(const ProjectionRays& rays, const Vec3& expected, int s,
                               const FrankfurtOptions& options) {
    const double z0 = expected.z() - kPorionWindowBehindMm, y0 = expected.y() - kPorionWindowBelowMm;
    const int nz = int(kPorionWindowMm / kStep) + 1, ny = int(kPorionWindowMm / kStep) + 1;
    std::vector<double> w(std::size_t(nz) * ny);  // lateral offsets s·x of the window's hits, NaN for no bone
    double lowest = std::numeric_limits<double>::infinity();
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nz; ++i) {
            const auto h = rays.lateral(s, y0 + j * kStep, z0 + i * kStep);
            w[std::size_t(j) * nz + i] = h ? s * h->x() : kNaN;
            if (h) lowest = std::min(lowest, s * h->x());
        }
    if (!std::isfinite(lowest)) return std::nullopt;
    std::vector<double> filled = w;
    for (double& v : filled)
        if (std::isnan(v)) v = lowest - kMissingBoneDepthMm;
    const int rad = int(kClosingRadiusMm / kStep);
    auto morph = [&](const std::vector<double>& in, bool dilate) {
        std::vector<double> o(in.size());
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nz; ++i) {
                double m = dilate ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
                for (int dj = -rad; dj <= rad; ++dj)
                    for (int di = -rad; di <= rad; ++di) {
                        if (di * di + dj * dj > rad * rad) continue;
                        const int jj = j + dj, ii = i + di;
                        if (jj < 0 || ii < 0 || jj >= ny || ii >= nz) continue;
                        const double v = in[std::size_t(jj) * nz + ii];
                        m = dilate ? std::max(m, v) : std::min(m, v);
                    }
                o[std::size_t(j) * nz + i] = m;
            }
        return o;
    };
    const std::vector<double> closed = morph(morph(filled, true), false);
    std::vector<int> label(w.size(), -1);
    auto pit = [&](std::size_t k) { return std::isnan(w[k]) || closed[k] - w[k] >= kPitDepthMm; };
    std::optional<Vec3> best;
    double bestDistance = std::numeric_limits<double>::infinity();
    const double ez = expected.z(), ey = expected.y();
    int next = 0;
    for (std::size_t start = 0; start < w.size(); ++start) {
        if (label[start] >= 0 || !pit(start)) continue;
        std::vector<std::size_t> stack{start}, members;
        label[start] = next;
        bool edge = false;
        while (!stack.empty()) {
            const std::size_t k = stack.back();
            stack.pop_back();
            members.push_back(k);
            const int i = int(k % nz), j = int(k / nz);
            if (i == 0 || j == 0 || i == nz - 1 || j == ny - 1) edge = true;
            const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
            for (int q = 0; q < 4; ++q) {
                const int ii = i + di[q], jj = j + dj[q];
                if (ii < 0 || jj < 0 || ii >= nz || jj >= ny) continue;
                const std::size_t kk = std::size_t(jj) * nz + ii;
                if (label[kk] < 0 && pit(kk)) label[kk] = next, stack.push_back(kk);
            }
        }
        ++next;
        const double area = members.size() * kStep * kStep;
        if (edge || area < kPitMinAreaMm2 || area > kPitMaxAreaMm2) continue;
        double cz = 0, cy = 0;
        int top = 0;
        for (std::size_t k : members) {
            cz += z0 + int(k % nz) * kStep, cy += y0 + int(k / nz) * kStep;
            top = std::max(top, int(k / nz));
        }
        cz /= members.size(), cy /= members.size();
        const double distance = std::hypot(cz - ez, cy - ey);
        if (distance > options.porionReachMm || distance >= bestDistance) continue;
        std::vector<double> topZ;
        for (std::size_t k : members)
            if (int(k / nz) == top) topZ.push_back(z0 + int(k % nz) * kStep);
        const auto rim = rays.lateral(s, y0 + (top + 1) * kStep, topZ[topZ.size() / 2]);
        if (!rim) continue;
        best = rim;
        bestDistance = distance;
    }
    return best;
}

FrankfurtEstimate estimateFrankfurtHorizontal(const ProjectionRays& rays, const std::array<OrbitOutline, 2>& orbits,
                                              double nasionZ, const FrankfurtOptions& options) {
    std::array<std::optional<Vec3>, 2> orbitale, porion;
    for (int side = 0; side < 2; ++side) orbitale[side] = findOrbitale(rays, orbits[side], side == 0 ? 1 : -1, nasionZ);
    for (int side = 0; side < 2; ++side) {
        // one side's orbitale stands for the other's when that orbit floor was not found
        const auto& o = orbitale[side] ? orbitale[side] : orbitale[1 - side];
        if (!o) continue;
        porion[side] = findPorion(rays, *o - Vec3(0, 0, options.porionBehindOrbitaleMm), side == 0 ? 1 : -1, options);
    }
    auto mean = [](const std::array<std::optional<Vec3>, 2>& a) -> std::optional<Vec3> {
        if (a[0] && a[1]) return 0.5 * (*a[0] + *a[1]);
        return a[0] ? a[0] : a[1];
    };
    const auto o = mean(orbitale), p = mean(porion);
    FrankfurtEstimate fh;
    for (int side = 0; side < 2; ++side) {
        if (orbitale[side]) fh.orbitale[side] = rays.frame().toSkull(*orbitale[side]);
        if (porion[side]) fh.porion[side] = rays.frame().toSkull(*porion[side]);
    }
    if (o && p) {
        const double pitchDeg = std::atan2(o->y() - p->y(), o->z() - p->z()) * 180.0 / M_PI;
        const double length = std::hypot(o->y() - p->y(), o->z() - p->z());
        if (std::abs(pitchDeg) > options.maxPitchDeg || length < options.minLineMm || length > options.maxLineMm) {
            fh.failure = fmt("the estimate is implausible (pitch %.1f deg, porion-orbitale %.1f mm)", pitchDeg, length);
        } else {
            fh.found = true;
            fh.inputPitchDeg = pitchDeg;
        }
    }
    return fh;
}

AnatomicalFrame pitchFrame(const AnatomicalFrame& frame, double degrees) {
    const Mat3 Rx = Eigen::AngleAxisd(degrees * M_PI / 180.0, Vec3::UnitX()).toRotationMatrix();
    AnatomicalFrame turned;
    turned.rotation = Rx * frame.rotation;
    turned.translation = Rx * frame.translation;
    return turned;
}

}  // namespace likeness::forensic
