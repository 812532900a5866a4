// Automatic placement of Rhine's 32 dowels (seed 001, Appendix B; the landmark definitions of
// assets/landmarks/rhine.json) by seed 000's scheme (section III.A): "the skull 3D image is projected on the
// front, right and left planes, and landmark positions are calculated into these projection planes ... the
// skull needs to be oriented previously ... an inverse transformation is applied". All rules work in a
// "sagittal frame": the options' rigid pre-transform into the anatomical frame (+X subject's left, +Y up, +Z
// anterior), then re-centred and re-oriented so that x = 0 is the mid-sagittal plane fitted by reflective
// symmetry (skull_symmetry.h), then turned about x to the Frankfurt horizontal (below) and the user's tilt. A
// ray along −Z at (x, y) is the back-projection of the front projection's image point (x, y) (ProjectionRays);
// rays along ∓X those of the left and right projections at (∓z, y), rays along +Y those of the inferior
// one. Distances are mm.
//
// Frankfurt horizontal (frankfurt_horizontal.h): the rules run once in the symmetry frame; orbitale and porion
// are found from that pass (estimateFrankfurtHorizontal); the frame is turned so that the line from the porions' mean
// to the orbitales' mean is level, and the rules run again. Where no porion is found the first pass stands; where a
// rule fails in the turned frame (and the user asked no tilt) the first pass stands too, and the report says why.
//
// The midline profile P(y) is the z of the first hit of a ray along −Z in the plane x = 0 at height y
// (0.5 mm steps, top to bottom): the most anterior bone of the mid-sagittal section.
//   end-of-nasals   the last profile point above the first backward jump (> 8 mm in one step, or no bone)
//                   below the forehead: where the rays slip off the nasal bones into the nasal aperture.
//   glabella        the most anterior profile point 15–60 mm above end-of-nasals, refined to the most
//                   anterior point within 30 mm above nasion.
//   nasion          the most posterior profile point between end-of-nasals and glabella.
//   supraglabella   the profile 12 mm above glabella (1–1.5 cm above the brow ridges).
//   (ANS)           the first forward jump of the profile below the aperture back to within 25 mm of
//                   end-of-nasals: the anterior nasal spine, upper end of the lower face.
//   beneath-chin    menton: the lowest hit of rays along +Y in x = 0 under the front 50 mm of the skull.
//   mid-philtrum, upper-lip-margin, lower-lip-margin: the profile at 0.135, 0.27 and 0.56 of the height
//                   from ANS down to menton (halfway ANS–prosthion, prosthion, infradentale in average
//                   proportions; the crown/root junction is not visible to ray casts).
//   mental-eminence the most anterior profile point within 0.35 of that height above menton.
//   chin-lip-fold   the most posterior profile point between mental eminence and lower-lip-margin.
// Bilateral rules run on each side s = ±1 independently (so that symmetry is a check, not an assumption).
//   orbit           rays along −Z in a vertical line, then a horizontal line: the longest run of heights
//                   (widths) where the rays pass 25 mm behind nasion (into the orbit), bridging up to 5 mm
//                   of thin bone inside, at most 40 mm wide, twice alternating,
//                   from 0.23 × skull width lateral; gives the orbit's top, bottom, medial and lateral ends.
//   supraorbital    the most anterior point of the vertical line through the orbit centre within 12 mm
//                   above the orbit (the brow ridge over the rim).
//   suborbital      the most anterior point of that line within 12 mm below the orbit (the front of the
//                   infraorbital rim).
//   frontal-eminence the front of the frontal bone 32 mm above supraorbital, 0.85 × the orbit-centre offset
//                   lateral of the midline.
//   lateral-orbit   a ray at 45° from anterolateral, 10 mm below the orbit centre, aimed at the lateral
//                   orbit rim: the frontal process of the zygomatic bone behind and below the rim.
//   inferior-malar  down a vertical line of −Z rays halfway between the orbit centre and its lateral end,
//                   from suborbital: the last point on the zygomatic body before the rays jump backwards
//                   (> 8 mm) below its lower border.
//   zygomatic-arch  the most lateral hit of rays along ∓X over heights from 15 mm below to 3 mm above the
//                   orbit's bottom and 10–60 mm behind lateral-orbit (zygion, mid-arch).
//   supraglenoid    the lateral surface 5 mm above and 22 mm behind zygion: the root of the arch.
//   occlusal-line   the bite height is taken at 0.42 of ANS–menton below ANS; along it, rays along ∓X
//                   find the teeth (median lateral offset 25–45 mm behind the incisors) and the ramus (the
//                   first run more than 6 mm lateral of the teeth, at most 35 mm long); the point is the middle of the
//                   ramus.
//   supra-m2        12 mm in front of the ramus' anterior border (second molar), halfway between the upper
//                   gum line (bite + 7 mm) and inferior-malar: the first bone of a lateral ray within 8 mm
//                   of the teeth (not the cheekbone lateral of it).
//   sub-m2          there, halfway between the lower gum line (bite − 7 mm) and the mandible's lower
//                   border (a +Y ray): the first bone of a lateral ray (the body of the mandible).
//   gonion          in the side projection (lateral rays, 1 mm steps, from 5 mm below menton to 5 mm below
//                   the bite and 25–130 mm behind menton), the bone more than 0.2 × width lateral that lies
//                   furthest in the direction (0, −1, −1) (down and back), refined to the skull vertex
//                   furthest that way within 6 mm: the outer edge of the angle.
// With the Frankfurt frame (porion P known on a side, after the turn) the rules of the arch, the jaw joint and the
// ramus are anchored on the ear opening instead (on a CT with the neck and dental filling streaks the ones
// above find the arch's back end, a vertebra and streaks):
//   zygomatic-arch  the most lateral hit of lateral rays midway between lateral-orbit and P (±8 mm), 12 mm
//                   below to 4 mm above P: midway along the arch between the cheekbone and the ear opening.
//   supraglenoid    the lateral surface 1 mm above and 13 mm in front of P: the arch root above the condyle.
//   the bite        rises backwards at 10 degrees to the Frankfurt horizontal (the occlusal plane's average
//                   cant) from the incisal height; the teeth and ramus scans and the molar heights follow it.
//   occlusal-line   the ramus is the longest run (gaps up to 2 mm) more than 6 mm lateral of the teeth between
//                   5 mm behind and 50 mm in front of P; the point is its middle on the bite.
//   gonion          as above between P and 50 mm in front of it, more than 0.25 × width lateral (not the
//                   cervical vertebrae).
// Every point is then snapped to the closest skull point and given the stable skull normal (placeDowels).
#include "forensic/rhine_placement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <tuple>

#include "core/error.h"
#include "forensic/dowel_placement.h"
#include "forensic/frankfurt_horizontal.h"
#include "forensic/projection_rays.h"
#include "forensic/skull_symmetry.h"

namespace likeness::forensic {
namespace {

constexpr double kStep = 0.5;              // scan step, mm
constexpr double kOrbitBreadth = 40.0;     // mm, an upper bound of the adult orbit breadth
constexpr double kOcclusalCantDeg = 10.0;  // occlusal plane to the Frankfurt horizontal, rising backwards
constexpr double kRamusReach = 50.0;       // mm in front of the porion: the ramus' anterior border at most
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void fail(const std::string& landmark, const std::string& what) {
    throw Error("Rhine placement: " + landmark + ": " + what);
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, f, a, b, c);
    return buffer;
}

double zOf(const std::optional<Vec3>& h) {
    return h ? h->z() : kNaN;
}

// The midline profile P(y), top to bottom.
struct Profile {
    std::vector<double> y, z;
    std::vector<Vec3> point;

    // Index of the extreme z (max when `most`, else min) over heights [y0, y1]; -1 if none. Ties (within
    // 0.01 mm, flat stretches of a coarse scan) go to the lowest height when `lowest`, else to the middle.
    int extreme(double y0, double y1, bool most, bool lowest = false) const {
        int best = -1;
        for (std::size_t i = 0; i < y.size(); ++i) {
            if (y[i] < y0 || y[i] > y1 || std::isnan(z[i])) continue;
            if (best < 0 || (most ? z[i] > z[best] : z[i] < z[best])) best = int(i);
        }
        if (best < 0) return best;
        std::vector<int> ties;
        for (std::size_t i = 0; i < y.size(); ++i)
            if (y[i] >= y0 && y[i] <= y1 && !std::isnan(z[i]) && std::abs(z[i] - z[best]) <= 0.01)
                ties.push_back(int(i));
        return lowest ? ties.back() : ties[ties.size() / 2];
    }
    // The valid index nearest to height h (within 4 mm), or -1.
    int near(double h) const {
        int best = -1;
        for (std::size_t i = 0; i < y.size(); ++i)
            if (!std::isnan(z[i]) && std::abs(y[i] - h) <= 4.0 &&
                (best < 0 || std::abs(y[i] - h) < std::abs(y[best] - h)))
                best = int(i);
        return best;
    }
};

// Longest run of consecutive `deep` samples, after closing gaps of up to `maxGap` samples (thin struts
// inside the orbit); returns [first, last] indices or {-1, -1}.
std::pair<int, int> longestRun(std::vector<bool> deep, int maxGap) {
    for (int i = 0; i < int(deep.size());) {
        if (deep[i]) {
            ++i;
            continue;
        }
        int j = i;
        while (j < int(deep.size()) && !deep[j]) ++j;
        if (i > 0 && j < int(deep.size()) && j - i <= maxGap) std::fill(deep.begin() + i, deep.begin() + j, true);
        i = j;
    }
    std::pair<int, int> best{-1, -1};
    for (int i = 0; i < int(deep.size());) {
        if (!deep[i]) {
            ++i;
            continue;
        }
        int j = i;
        while (j + 1 < int(deep.size()) && deep[j + 1]) ++j;
        if (best.first < 0 || j - i > best.second - best.first) best = {i, j};
        i = j + 1;
    }
    return best;
}

struct Placed {
    std::string name;
    Vec3 local;
    std::string method;
};

// The rules in one frame; also what the Frankfurt horizontal is estimated from.
struct Pass {
    std::vector<Placed> out;
    std::array<OrbitOutline, 2> orbit;  // [0] the left (+x), [1] the right
    double nasionZ = 0;
};

// `porion` (local, per side; from the Frankfurt estimate once the frame is level) anchors the rules of the
// arch, the jaw joint and the ramus where it is known (see the header comment).
Pass runRules(const ProjectionRays& F, const std::array<std::optional<Vec3>, 2>& porion = {}) {
    Pass pass;
    auto& out = pass.out;
    const mesh::AxisBox& box = F.box();
    const double width = box.max.x() - box.min.x();

    // ==== midline ====
    Profile P;
    for (double y = box.max.y(); y >= box.min.y(); y -= kStep) {
        const auto h = F.front(0.0, y);
        P.y.push_back(y);
        P.z.push_back(zOf(h));
        P.point.push_back(h ? *h : Vec3::Zero());
    }
    const int n = int(P.y.size());
    int top = 0;
    while (top < n && std::isnan(P.z[top])) ++top;
    if (top == n) fail("end-of-nasals", "no bone on the midline");
    int ien = -1;
    for (int i = top + 1; i < n; ++i) {
        if (P.y[i] > P.y[top] - 40.0 || std::isnan(P.z[i - 1])) continue;
        if (std::isnan(P.z[i]) || P.z[i] < P.z[i - 1] - 8.0) {
            ien = i - 1;
            break;
        }
    }
    if (ien < 0) fail("end-of-nasals", "no nasal aperture found on the midline profile");
    const double yEN = P.y[ien];
    int ig = P.extreme(yEN + 15.0, yEN + 60.0, true, true);
    if (ig < 0) fail("glabella", "no bone 15-60 mm above end-of-nasals");
    const int in = P.extreme(yEN, P.y[ig], false);
    ig = P.extreme(P.y[in] + kStep, P.y[in] + 30.0, true, true);
    const int isg = P.near(P.y[ig] + 12.0);
    if (isg < 0) fail("supraglabella", "no bone 12 mm above glabella");
    int ians = -1;
    for (int i = ien + 2; i < n; ++i) {
        const bool wasDeep = std::isnan(P.z[i - 1]) || P.z[i - 1] < P.z[ien] - 25.0;
        if (!std::isnan(P.z[i]) && wasDeep && P.z[i] >= P.z[ien] - 25.0) {
            ians = i;
            break;
        }
    }
    if (ians < 0) fail("mid-philtrum", "no maxilla below the nasal aperture");
    const double yANS = P.y[ians];

    std::optional<Vec3> menton;
    for (double z = box.max.z(); z >= box.max.z() - 50.0; z -= kStep) {
        const auto h = F.below(0.0, z);
        if (h && h->y() < yANS - 30.0 && (!menton || h->y() < menton->y())) menton = h;
    }
    if (!menton) fail("beneath-chin", "no mandible under the front of the skull");
    const double L = yANS - menton->y();
    // Upper and lower jaw on the profile: the maxilla runs down from ANS, the mandible up from menton, each
    // until the profile jumps back; a gap between them is an open mouth (the incisal edges).
    int iUpper = ians;
    while (iUpper + 1 < n && !std::isnan(P.z[iUpper + 1]) && P.z[iUpper + 1] >= P.z[iUpper] - 8.0) ++iUpper;
    int iLower = std::max(P.near(menton->y()), 0);
    while (iLower - 1 > iUpper && !std::isnan(P.z[iLower - 1]) && P.z[iLower - 1] >= P.z[iLower] - 8.0) --iLower;
    const bool open = iLower > iUpper + 1;
    const double yUpperTip = open ? P.y[iUpper] : yANS - 0.42 * L;  // closed: average bite proportion
    const double yLowerTip = open ? P.y[iLower] : yUpperTip;
    auto profileAt = [&](const std::string& name, double y) {
        const int i = P.near(y);
        if (i < 0) fail(name, "no bone on the midline profile at its height");
        return i;
    };
    const double yProsthion = yUpperTip + std::min(10.0, 0.36 * (yANS - yUpperTip));
    const double yInfradentale = yLowerTip - std::min(9.0, 0.3 * (yLowerTip - menton->y()));
    const int imp = profileAt("mid-philtrum", 0.5 * (yANS + yProsthion));
    const int iulm = profileAt("upper-lip-margin", yProsthion);
    const int illm = profileAt("lower-lip-margin", yInfradentale);
    const int ime = P.extreme(menton->y(), menton->y() + 0.6 * (yInfradentale - menton->y()), true);
    if (ime < 0) fail("mental-eminence", "no chin on the midline profile");
    const int iclf = P.extreme(P.y[ime] + kStep, P.y[illm], false);
    if (iclf < 0) fail("chin-lip-fold", "no bone between mental eminence and lower-lip-margin");

    out.push_back({"supraglabella", P.point[isg], "midline profile 12 mm above glabella"});
    out.push_back({"glabella", P.point[ig], "most anterior midline profile point within 30 mm above nasion"});
    out.push_back({"nasion", P.point[in], "most posterior midline profile point between end-of-nasals and glabella"});
    out.push_back({"end-of-nasals", P.point[ien], "last midline profile point before the nasal aperture"});
    const std::string bite =
        open ? "open mouth, incisal edges from the profile" : "closed mouth, bite at 0.42 of ANS-menton";
    out.push_back({"mid-philtrum", P.point[imp], "midline profile halfway between ANS and upper-lip-margin"});
    out.push_back(
        {"upper-lip-margin", P.point[iulm], "midline profile up to 10 mm above the upper incisal edge (" + bite + ")"});
    out.push_back(
        {"lower-lip-margin", P.point[illm], "midline profile up to 9 mm below the lower incisal edge (" + bite + ")"});
    out.push_back({"chin-lip-fold", P.point[iclf], "most posterior midline profile point above mental eminence"});
    out.push_back({"mental-eminence", P.point[ime], "most anterior midline profile point above menton"});
    out.push_back({"beneath-chin", *menton, "lowest hit of upward midline rays under the front 50 mm"});

    // ==== bilateral ====
    const double zN = P.z[in], yN = P.y[in];
    pass.nasionZ = zN;
    const double yBite = yUpperTip;
    const double zIncisor = P.z[profileAt("occlusal-line", yUpperTip)];
    std::vector<std::vector<Placed>> sides(2);
    for (int side = 0; side < 2; ++side) {
        const int s = side == 0 ? 1 : -1;
        const std::string sfx = s > 0 ? "-l" : "-r";
        auto need = [&](const std::optional<Vec3>& h, const std::string& name, const std::string& what) {
            if (!h) fail(name + sfx, what);
            return *h;
        };
        auto deepAt = [&](double x, double y) {
            const auto h = F.front(x, y);
            return !h || h->z() < zN - kOrbitDepthBehindNasionMm;
        };
        // orbit: alternate vertical and horizontal scans of the deep (orbit) run
        double xc = 0.23 * width, yTop = 0, yBot = 0, uMed = 0, uLat = 0;
        for (int pass = 0; pass < 2; ++pass) {
            std::vector<double> ys;
            std::vector<bool> deep;
            for (double y = yN + 25.0; y >= yN - 45.0; y -= kStep) {
                ys.push_back(y);
                deep.push_back(deepAt(s * xc, y));
            }
            const auto [a, b] = longestRun(deep, kOrbitBoneGapSamples);
            if (a < 0 || ys[a] - ys[b] < 15.0) fail("supraorbital" + sfx, "no orbit found below the brow");
            yTop = ys[a];
            yBot = ys[b];
            const double yc = 0.5 * (yTop + yBot);
            std::vector<double> us;
            deep.clear();
            for (double u = 3.0; u <= 0.45 * width; u += kStep) {
                us.push_back(u);
                deep.push_back(deepAt(s * u, yc));
            }
            const auto [c, d] = longestRun(deep, kOrbitBoneGapSamples);
            if (c < 0 || us[d] - us[c] < 15.0) fail("lateral-orbit" + sfx, "no orbit found across the face");
            uMed = us[c];
            uLat = std::min(us[d], uMed + kOrbitBreadth);  // behind a thin lateral rim the temporal fossa is deep too
            xc = 0.5 * (uMed + uLat);
        }
        const double yc = 0.5 * (yTop + yBot);
        pass.orbit[side] = {xc, uMed, uLat, yTop, yBot};
        std::optional<Vec3> so, sub;
        for (double y = yTop; y <= yTop + 12.0; y += kStep) {
            const auto h = F.front(s * xc, y);
            if (h && (!so || h->z() > so->z())) so = h;
        }
        for (double y = yBot; y >= yBot - 12.0; y -= kStep) {
            const auto h = F.front(s * xc, y);
            if (h && (!sub || h->z() > sub->z())) sub = h;
        }
        need(so, "supraorbital", "no brow ridge above the orbit");
        need(sub, "suborbital", "no rim below the orbit");
        const Vec3 fe = need(F.front(s * 0.85 * xc, so->y() + 32.0), "frontal-eminence", "no frontal bone");
        const auto rim = F.front(s * uLat, yc);
        const double zRim = rim ? rim->z() : zN - 20.0;
        const Vec3 lo = need(F.cast(Vec3(s * (uLat + 80.0), yc - 10.0, zRim + 80.0), Vec3(-s, 0, -1)), "lateral-orbit",
                             "no bone behind the lateral orbit rim");
        // inferior malar: down the zygomatic body until the rays jump behind it
        const double um = 0.5 * (xc + uLat);
        std::optional<Vec3> im, prev;
        for (double y = sub->y(); y >= sub->y() - 40.0; y -= kStep) {
            const auto h = F.front(s * um, y);
            if (prev && (!h || h->z() < prev->z() - 8.0)) {
                im = prev;
                break;
            }
            if (h) prev = h;
        }
        need(im, "inferior-malar", "no lower border of the zygomatic body found");
        const std::optional<Vec3>& ear = porion[side];
        std::optional<Vec3> zy;
        if (ear) {  // midway between the cheekbone (lateral-orbit) and the ear opening, around its height
            const double zMid = 0.5 * (lo.z() + ear->z());
            for (double y = ear->y() - 12.0; y <= ear->y() + 4.0; y += 1.0)
                for (double z = zMid - 8.0; z <= zMid + 8.0; z += 1.0) {
                    const auto h = F.lateral(s, y, z);
                    if (h && (!zy || s * h->x() > s * zy->x())) zy = h;
                }
        } else {
            for (double y = yBot - 15.0; y <= yBot + 3.0; y += 1.0)
                for (double z = lo.z() - 60.0; z <= lo.z() - 10.0; z += 1.0) {
                    const auto h = F.lateral(s, y, z);
                    if (h && (!zy || s * h->x() > s * zy->x())) zy = h;
                }
        }
        need(zy, "zygomatic-arch", "no arch lateral of the temporal fossa");
        const Vec3 sg = ear ? need(F.lateral(s, ear->y() + 1.0, ear->z() + 13.0), "supraglenoid", "no arch root")
                            : need(F.lateral(s, zy->y() + 5.0, zy->z() - 22.0), "supraglenoid", "no arch root");
        // The bite: level without the Frankfurt frame; in it, the occlusal plane rising backwards at the average
        // 10 degrees to the Frankfurt horizontal.
        const double rise = ear ? std::tan(kOcclusalCantDeg * M_PI / 180.0) : 0.0;
        auto biteAt = [&](double z) { return yBite + rise * (zIncisor - z); };
        // teeth and ramus along the bite height
        std::vector<double> zs, ws;
        for (double z = zIncisor - 10.0; z >= zIncisor - 100.0; z -= kStep) {
            const auto h = F.lateral(s, biteAt(z), z);
            zs.push_back(z);
            ws.push_back(h ? s * h->x() : kNaN);
        }
        std::vector<double> teeth;
        for (std::size_t i = 0; i < zs.size(); ++i)
            if (zs[i] <= zIncisor - 25.0 && zs[i] >= zIncisor - 45.0 && !std::isnan(ws[i])) teeth.push_back(ws[i]);
        if (teeth.empty()) fail("occlusal-line" + sfx, "no teeth along the bite height");
        std::nth_element(teeth.begin(), teeth.begin() + teeth.size() / 2, teeth.end());
        const double wTeeth = teeth[teeth.size() / 2];
        int ra = -1, rp = -1;
        if (ear) {
            // Between the ear opening and 50 mm in front of it: the longest run lateral of the teeth (in front
            // of it stand the teeth, and the streaks of dental fillings can stand out as far as the ramus).
            std::vector<bool> lateral(zs.size(), false);
            for (std::size_t i = 0; i < zs.size(); ++i)
                lateral[i] = zs[i] <= ear->z() + kRamusReach && zs[i] >= ear->z() - 5.0 && !std::isnan(ws[i]) &&
                             ws[i] > wTeeth + 6.0;
            std::tie(ra, rp) = longestRun(lateral, 4);
        } else {
            for (int i = 0; i < int(zs.size()); ++i) {
                if (zs[i] > zIncisor - 30.0) continue;
                const bool ramus = !std::isnan(ws[i]) && ws[i] > wTeeth + 6.0;
                if (ra < 0 && ramus) ra = i;
                if (ra >= 0 && (!ramus || zs[i] < zs[ra] - 35.0)) {  // a ramus is about 30 mm wide
                    rp = i - 1;
                    break;
                }
            }
        }
        if (ra < 0 || rp < 0) fail("occlusal-line" + sfx, "no ramus lateral of the teeth along the bite height");
        const double zRamus = 0.5 * (zs[ra] + zs[rp]);
        const Vec3 ol = need(F.lateral(s, biteAt(zRamus), zRamus), "occlusal-line", "no ramus");
        const double zM2 = zs[ra] + 12.0;
        auto nearTeeth = [&](const Vec3& q) { return s * q.x() < wTeeth + 8.0; };
        const double ySupra = 0.5 * (biteAt(zM2) + 7.0 + im->y());
        const Vec3 sm = need(F.lateral(s, ySupra, zM2, nearTeeth), "supra-m2", "no maxilla above the second molar");
        const Vec3 border = need(F.below(s * wTeeth, zM2), "sub-m2", "no mandible under the second molar");
        const double ySub = 0.5 * (yLowerTip + rise * (zIncisor - zM2) - 7.0 + border.y());
        const Vec3 bm = need(F.lateral(s, ySub, zM2), "sub-m2", "no mandible below the second molar");
        // gonion: in the side projection, the bone seen below the bite and behind the chin that lies furthest
        // down and back (the outer edge of the angle)
        std::optional<Vec3> go;
        {
            const double z0 = ear ? ear->z() : std::max(box.min.z(), menton->z() - 130.0);
            const double z1 = ear ? ear->z() + kRamusReach : menton->z() - 25.0;
            const double lateralMin = (ear ? 0.25 : 0.2) * width;  // with the ear known: not the neck either
            for (double y = menton->y() - 5.0; y <= yBite - 5.0; y += 1.0)
                for (double z = z0; z <= z1; z += 1.0) {
                    const auto h = F.lateral(s, y, z);
                    if (!h || s * h->x() < lateralMin) continue;
                    if (!go || -h->y() - h->z() > -go->y() - go->z()) go = h;
                }
            // refined on the mesh near it: the vertex furthest down and back within 6 mm (exact under any
            // rigid pre-transform, where the 1 mm grid is not)
            if (go) {
                const Vec3 seen = *go;
                for (const Vec3& v : F.skull().mesh().positions) {
                    const Vec3 q = F.frame().toLocal(v);
                    if ((q - seen).squaredNorm() > 36.0 || s * q.x() < lateralMin) continue;
                    if (-q.y() - q.z() > -go->y() - go->z()) go = q;
                }
            }
        }
        need(go, "gonion", "no mandibular angle");

        auto& o = sides[side];
        o.push_back(
            {"frontal-eminence" + sfx, fe, fmt("frontal bone 32 mm above supraorbital, %.1f mm lateral", 0.85 * xc)});
        o.push_back({"supraorbital" + sfx, *so,
                     fmt("most anterior point within 12 mm above the orbit (top %.1f mm) at x %.1f", yTop, xc)});
        o.push_back({"suborbital" + sfx, *sub,
                     fmt("most anterior point within 12 mm below the orbit (bottom %.1f mm) at x %.1f", yBot, xc)});
        o.push_back(
            {"inferior-malar" + sfx, *im, fmt("last zygomatic point before the rays jump behind it, x %.1f", um)});
        o.push_back({"lateral-orbit" + sfx, lo,
                     fmt("45-degree ray 10 mm below the orbit centre at the lateral rim (%.1f mm)", uLat)});
        o.push_back({"zygomatic-arch" + sfx, *zy,
                     ear ? "most lateral hit of lateral rays midway between lateral-orbit and the ear opening"
                         : "most lateral hit of lateral rays around the orbit-floor level"});
        o.push_back({"supraglenoid" + sfx, sg,
                     ear ? "lateral surface 1 mm above and 13 mm in front of porion (the arch root)"
                         : "lateral surface 5 mm above and 22 mm behind zygion"});
        o.push_back({"gonion" + sfx, *go,
                     ear ? "side projection: furthest down-and-back on the lateral mandible in front of the ear opening"
                         : "side projection: furthest down-and-back on the lateral mandible below the bite"});
        o.push_back(
            {"supra-m2" + sfx, sm, fmt("maxilla over the second molar (12 mm before the ramus), height %.1f", ySupra)});
        o.push_back({"occlusal-line" + sfx, ol, fmt("middle of the ramus at the bite height %.1f", ol.y())});
        o.push_back({"sub-m2" + sfx, bm, fmt("mandible under the second molar, height %.1f", ySub)});
    }
    for (std::size_t k = 0; k < sides[0].size(); ++k) {
        out.push_back(sides[0][k]);
        out.push_back(sides[1][k]);
    }

    return pass;
}

}  // namespace

DowelSet placeRhineDowels(const SkullModel& skull, const RhinePlacementOptions& options, RhinePlacementReport* report) {
    SymmetryPlaneOptions so;
    so.iterations = options.symmetryIterations;
    so.samples = options.symmetrySamples;
    SymmetryPlane plane;
    try {
        plane = fitSymmetryPlane(skull, {options.rotation, options.translation}, so);
    } catch (const Error& e) {
        throw Error(std::string("Rhine placement: ") + e.what());
    }
    SkullFrame frame = plane.frame;
    Pass pass = runRules(ProjectionRays(skull, frame));
    FrankfurtEstimate fh;
    if (options.frankfurt) fh = estimateFrankfurtHorizontal(ProjectionRays(skull, frame), pass.orbit, pass.nasionZ);
    const double pitch = (fh.found ? fh.inputPitchDeg : 0.0) - options.frankfurtTiltDeg;
    if (pitch != 0.0 || fh.found) {
        const SkullFrame input = frame;
        if (pitch != 0.0) frame = pitchFrame(frame, pitch);
        // The ear anchors of the second pass; one found porion stands, mirrored, for the other side too, so
        // that both sides follow the same rules.
        std::array<std::optional<Vec3>, 2> ear;
        for (int side = 0; side < 2; ++side)
            if (fh.found && fh.porion[side]) ear[side] = frame.toLocal(*fh.porion[side]);
        for (int side = 0; side < 2; ++side)
            if (!ear[side] && ear[1 - side])
                ear[side] = Vec3(-ear[1 - side]->x(), ear[1 - side]->y(), ear[1 - side]->z());
        try {
            pass = runRules(ProjectionRays(skull, frame), ear);
            fh.applied = fh.found;
        } catch (const Error& e) {
            // The estimate alone (no tilt asked for) must not lose a placement the input frame gives.
            if (options.frankfurtTiltDeg != 0.0) throw;
            frame = input;
            fh.failure = e.what();
        }
    }
    const std::vector<Placed>& out = pass.out;

    DowelSet set;
    set.landmarkSet = "rhine";
    for (const Placed& p : out) {
        Dowel d;
        d.name = p.name;
        d.position = frame.toSkull(p.local);
        set.dowels.push_back(d);
    }
    PlacementOptions po;
    po.normalRadiusMm = options.normalRadiusMm;
    po.context = "Rhine placement";
    const PlacementReport pr = placeDowels(skull, set, po);
    if (report) {
        report->planeNormal = frame.rotation.row(0).transpose();  // local x axis in skull coordinates
        report->planeOffset = -frame.translation.x();
        report->symmetryRmsMm = plane.rmsMm;
        report->frankfurt = fh;
        report->frame = frame;
        report->methods.clear();
        for (const Placed& p : out) report->methods.push_back(p.method);
        report->snapDistanceMm = pr.snapDistanceMm;
    }
    return set;
}

}  // namespace likeness::forensic
