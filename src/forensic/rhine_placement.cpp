// Automatic placement of Rhine's 32 dowels (seed 001, Appendix B; the landmark definitions of
// assets/landmarks/rhine.json) by seed 000's scheme (section III.A): "the skull 3D image is projected on the
// front, right and left planes, and landmark positions are calculated into these projection planes ... the
// skull needs to be oriented previously ... an inverse transformation is applied". All rules work in a
// "sagittal frame": the options' rigid pre-transform into the anatomical frame (+X subject's left, +Y up, +Z
// anterior), re-based so that x = 0 is the mid-sagittal plane fitted by reflective symmetry (skull_symmetry.h),
// then turned about x to the Frankfurt horizontal (frankfurt_horizontal.h) and the user's tilt. A ray along −Z
// at (x, y) is the back-projection of the front projection's image point (x, y) (ProjectionRays); rays along
// ∓X those of the left and right projections at (∓z, y), rays along +Y those of the inferior one. Distances
// are mm.
//
// Frankfurt horizontal: the rules run once in the symmetry frame; orbitale and porion are found from that pass
// (estimateFrankfurtHorizontal); the frame is turned so that the line from the porions' mean to the orbitales'
// mean is level, and the rules run again. Where no porion is found the first pass stands; where a rule fails
// in the turned frame (and the user asked no tilt) the first pass stands too, and the report says why.
//
// The midline profile P(y) is the z of the first hit of a ray along −Z in the plane x = 0 at height y
// (0.5 mm steps, top to bottom): the most anterior bone of the mid-sagittal section.
//   end-of-nasals   the last profile point above the first backward jump (> 8 mm in one step, or no bone)
//                   40 mm or more below the top: where the rays slip off the nasal bones into the aperture.
//   glabella        the most anterior profile point 15–60 mm above end-of-nasals, refined to the most
//                   anterior point within 30 mm above nasion.
//   nasion          the most posterior profile point between end-of-nasals and glabella.
//   supraglabella   the profile 12 mm above glabella (1–1.5 cm above the brow ridges).
//   (ANS)           the first forward jump of the profile below the aperture back to within 25 mm of
//                   end-of-nasals: the anterior nasal spine, upper end of the lower face.
//   beneath-chin    menton: the lowest hit of rays along +Y in x = 0 under the front 50 mm of the skull, at
//                   least 30 mm below ANS.
//   (incisal edges) the maxilla runs down the profile from ANS, the mandible up from menton, each until the
//                   profile jumps back (> 8 mm); a gap between them is an open mouth and its ends are the upper
//                   and lower incisal edges; a closed mouth bites at 0.42 of ANS–menton below ANS.
//   upper-lip-margin prosthion: min(10 mm, 0.36 × the height ANS–upper edge) above the upper incisal edge.
//   lower-lip-margin infradentale: min(9 mm, 0.3 × the height lower edge–menton) below the lower incisal edge.
//   mid-philtrum    the profile halfway between ANS and upper-lip-margin.
//   mental-eminence the most anterior profile point within 0.6 of the height infradentale–menton above menton.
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
//   occlusal-line   the bite height is the upper incisal edge; along it, rays along ∓X find the teeth (median
//                   lateral offset 25–45 mm behind the incisors) and the ramus (the first run more than 6 mm
//                   lateral of the teeth, at most 35 mm long); the point is the middle of the ramus.
//   supra-m2        12 mm in front of the ramus' anterior border (second molar), halfway between the upper
//                   gum line (bite + 7 mm) and inferior-malar: the first bone of a lateral ray within 8 mm
//                   of the teeth (not the cheekbone lateral of it).
//   sub-m2          there, halfway between the lower gum line (lower incisal edge − 7 mm) and the mandible's
//                   lower border (a +Y ray): the first bone of a lateral ray (the body of the mandible).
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
//
// Where the constants come from, cited by tag below:
//   [definition] the landmark definition in assets/landmarks/rhine.json (Rhine, seed 001 Appendix B).
//   [anatomy]    an average adult dimension as given in the comment; textbook figures, approximate, not from
//                the seeds.
//   [tuned]      tuned by looking at the placements on the development skulls (mean-skull-skin, cthead, the
//                CGAL sample skull) while the rules were written; not fitted, and no skull held out.
//   [manual]     tuned on mean-skull-skin and cthead against the manual placement
//                (tests/data/forensic/manual-landmarks, likeness_bench_landmarks).
//   [sampling]   a resolution or a margin of the scans, not anatomy.
// Many are [tuned]: they make the rules work on those skulls and are the first place to look when a new
// skull fails.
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
#include "forensic/anatomical_frame.h"
#include "forensic/dowel_placement.h"
#include "forensic/frankfurt_horizontal.h"
#include "forensic/projection_rays.h"
#include "forensic/skull_symmetry.h"

namespace likeness::forensic {
namespace {

// ==== sampling
constexpr double kStep = 0.5;       // scan step of the profile, orbit, bite and molar scans, mm [sampling]
constexpr double kGridStep = 1.0;   // step of the side-projection area searches (arch, gonion), mm [sampling]
constexpr double kTieMm = 0.01;     // profile extremes this close are ties (flat stretches of a scan) [sampling]
constexpr double kNearestMm = 4.0;  // a profile height is answered by a valid sample this close at most [tuned]
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ==== midline profile
// End-of-nasals is sought this far below the top of the profile or more, below the curve of the vault. [tuned]
constexpr double kBelowTopMm = 40.0;
// A backward jump of the profile larger than this in one step leaves the bone: off the nasal bones into the
// aperture, off the incisors into the mouth. [tuned]
constexpr double kProfileJumpMm = 8.0;
// Glabella: the most anterior point this high above end-of-nasals first ... [tuned]
constexpr double kGlabellaMinAboveNasalsMm = 15.0;
constexpr double kGlabellaMaxAboveNasalsMm = 60.0;
// ... then within this above nasion. [tuned]
constexpr double kGlabellaAboveNasionMm = 30.0;
// Supraglabella this far above glabella: "about 1-1.5 cm above the brow ridges". [definition]
constexpr double kSupraglabellaAboveMm = 12.0;
// The anterior nasal spine is sought from this many samples below end-of-nasals ... [tuned]
constexpr int kSpineStartSamples = 2;
// ... where the profile returns to within this depth behind end-of-nasals. [tuned]
constexpr double kSpineDepthMm = 25.0;
// Menton: upward rays under the front of the skull, this far back from its most anterior point ... [tuned]
constexpr double kMentonSearchMm = 50.0;
// ... hitting at least this far below the spine (not the palate or the teeth). [tuned]
constexpr double kMentonBelowSpineMm = 30.0;
// A closed mouth bites this far down ANS–menton, as a fraction of it: an average proportion. [tuned]
constexpr double kClosedBiteFraction = 0.42;
// Prosthion above the upper incisal edge: the crown length of an upper central incisor, about 10 mm [anatomy],
// at most this fraction of the height from the spine to the edge (a short face) [tuned].
constexpr double kProsthionAboveEdgeMm = 10.0;
constexpr double kProsthionFraction = 0.36;
// Infradentale below the lower incisal edge: a lower central incisor's crown, about 9 mm [anatomy], at most this
// fraction of the height from the edge to menton [tuned].
constexpr double kInfradentaleBelowEdgeMm = 9.0;
constexpr double kInfradentaleFraction = 0.3;
// Mental eminence within this fraction of the height menton–infradentale above menton. [tuned]
constexpr double kMentalEminenceFraction = 0.6;

// ==== orbits (what "into the orbit" means: kOrbitDepthBehindNasionMm, kOrbitBoneGapSamples)
constexpr double kOrbitStartFraction = 0.23;  // first vertical scan this fraction of the skull width lateral [tuned]
constexpr int kOrbitAlternations = 2;         // vertical then horizontal scans, this many times [tuned]
// The vertical scans span this above and below nasion's height (an orbit is about 35 mm high [anatomy]). [tuned]
constexpr double kOrbitScanAboveNasionMm = 25.0;
constexpr double kOrbitScanBelowNasionMm = 45.0;
// The horizontal scans run from this far lateral of the midline to this fraction of the skull width. [tuned]
constexpr double kOrbitScanMedialMm = 3.0;
constexpr double kOrbitScanLateralFraction = 0.45;
constexpr double kOrbitMinMm = 15.0;  // a shorter run is not an orbit (both scans) [tuned]
// An upper bound of the adult orbit breadth, mm [anatomy]: behind a thin lateral rim the temporal fossa is deep
// too, and the run would go on.
constexpr double kOrbitBreadthMm = 40.0;
// Supraorbital and suborbital: the most anterior point within this above (below) the orbit. [tuned]
constexpr double kBrowReachMm = 12.0;
constexpr double kRimReachMm = 12.0;
// Frontal eminence: "usually 3-4 cm above the middle of the upper orbital margin" [definition]; this far above
// supraorbital and this fraction of the orbit-centre offset lateral [tuned].
constexpr double kFrontalEminenceAboveMm = 32.0;
constexpr double kFrontalEminenceLateralFraction = 0.85;
// Lateral orbit: "about 10 mm below" the line from the orbit's outer corner [definition], here below the orbit
// centre; a 45-degree ray aimed at the lateral rim from this far out along x and z [sampling].
constexpr double kLateralOrbitBelowMm = 10.0;
constexpr double kLateralOrbitRayStartMm = 80.0;
// Where the lateral rim's front ray misses, the rim is taken this far behind nasion. [tuned]
constexpr double kRimBehindNasionMm = 20.0;

// ==== malar
constexpr double kMalarScanMm = 40.0;  // inferior-malar: scanned down at most this far from suborbital [tuned]
constexpr double kMalarJumpMm = 8.0;   // a backward jump this large leaves the zygomatic body's lower border [tuned]

// ==== arch and jaw joint, without an ear opening
// Zygion sought from this far below to this far above the orbit's bottom ... [tuned]
constexpr double kZygionBelowOrbitMm = 15.0;
constexpr double kZygionAboveOrbitMm = 3.0;
// ... and this far behind lateral-orbit. [tuned]
constexpr double kZygionMinBehindMm = 10.0;
constexpr double kZygionMaxBehindMm = 60.0;
// Supraglenoid this far above and behind zygion: the root of the arch. [tuned]
constexpr double kSupraglenoidAboveZygionMm = 5.0;
constexpr double kSupraglenoidBehindZygionMm = 22.0;
// ==== arch and jaw joint, anchored on the ear opening (porion)
// Zygion sought from this far below to this far above porion, and this far either side of the point midway
// between lateral-orbit and porion ("midway along the zygomatic arch" [definition]). [manual]
constexpr double kArchBelowPorionMm = 12.0;
constexpr double kArchAbovePorionMm = 4.0;
constexpr double kArchHalfLengthMm = 8.0;
// Supraglenoid this far above and in front of porion: "slightly in front of and above the external auditory
// meatus" [definition]. [manual]
constexpr double kSupraglenoidAbovePorionMm = 1.0;
constexpr double kSupraglenoidBeforePorionMm = 13.0;

// ==== bite, teeth and ramus
// The occlusal plane rises backwards at this angle to the Frankfurt horizontal, degrees: its average cant in
// adults (Downs' cephalometric norm for the cant of the occlusal plane is about 9 degrees) [anatomy]; used in the
// Frankfurt frame.
constexpr double kOcclusalCantDeg = 10.0;
// The lateral scan along the bite runs from this far to this far behind the incisors. [sampling]
constexpr double kBiteScanStartMm = 10.0;
constexpr double kBiteScanEndMm = 100.0;
// The teeth: the median lateral offset of the scan this far behind the incisors (premolars, first molar). [tuned]
constexpr double kTeethMinBehindMm = 25.0;
constexpr double kTeethMaxBehindMm = 45.0;
constexpr double kRamusLateralOfTeethMm = 6.0;  // the ramus stands at least this far lateral of the teeth [tuned]
// Without an ear opening: the ramus is the first lateral run from this far behind the incisors ... [tuned]
constexpr double kRamusMinBehindIncisorsMm = 30.0;
// ... at most this long: "a ramus is about 30 mm wide" [anatomy] with a margin.
constexpr double kRamusMaxWidthMm = 35.0;
// With the ear opening: the longest lateral run from this far behind porion to kRamusReachMm in front of it,
// bridging gaps of this many samples (2 mm). [manual]
constexpr double kRamusBehindPorionMm = 5.0;
constexpr double kRamusReachMm = 50.0;  // the ramus' anterior border at most this far in front of porion [manual]
constexpr int kRamusGapSamples = 4;
// The second molar this far in front of the ramus' anterior border (the third molar's crown between). [tuned]
constexpr double kSecondMolarBeforeRamusMm = 12.0;
// The gum lines this far above (maxilla) and below (mandible) the bite: about a molar crown's height. [tuned]
constexpr double kGumLineMm = 7.0;
constexpr double kNearTeethMm = 8.0;  // supra-m2: the first bone within this lateral of the teeth [tuned]

// ==== gonion
// The side-projection search: from this far below menton to this far below the bite ... [tuned]
constexpr double kGonionBelowMentonMm = 5.0;
constexpr double kGonionBelowBiteMm = 5.0;
// ... and, without an ear opening, this far behind menton (with it: porion to kRamusReachMm in front). [tuned]
constexpr double kGonionMinBehindMentonMm = 25.0;
constexpr double kGonionMaxBehindMentonMm = 130.0;
// Bone at least this fraction of the skull width lateral [tuned]; with the ear known, more (not the cervical
// vertebrae of a CT with the neck) [manual].
constexpr double kGonionLateralFraction = 0.2;
constexpr double kGonionLateralFractionEar = 0.25;
// The grid point is refined to the skull vertex furthest down and back within this distance. [tuned]
constexpr double kGonionRefineMm = 6.0;

// A rule that found no bone for `landmark`: caught where the landmark, and those that need it, can be left out.
struct RuleFailure : Error {
    RuleFailure(const std::string& landmark, const std::string& what)
        : Error("Rhine placement: " + landmark + ": " + what), landmark(landmark), reason(what) {}
    std::string landmark, reason;
};

[[noreturn]] void fail(const std::string& landmark, const std::string& what) {
    throw RuleFailure(landmark, what);
}

// The landmarks left out so far, each once, with the reason.
struct Skips {
    std::vector<SkippedLandmark> list;

    bool has(const std::string& name) const {
        return std::any_of(list.begin(), list.end(), [&](const SkippedLandmark& k) { return k.name == name; });
    }
    void add(const std::string& name, const std::string& reason) {
        if (!has(name)) list.push_back({name, reason});
    }
    // `names` left out because `on` was.
    void dependents(std::initializer_list<std::string> names, const std::string& on) {
        for (const std::string& name : names) add(name, "depends on " + on);
    }
};

// The rule's result, or nothing with the failure recorded in `skips` (the landmark the failure names).
template <class Rule>
auto attempt(Skips& skips, Rule&& rule) -> std::optional<decltype(rule())> {
    try {
        return rule();
    } catch (const RuleFailure& f) {
        skips.add(f.landmark, f.reason);
        return std::nullopt;
    }
}

// `hit`, or nothing with `name` left out for `what`.
std::optional<Vec3> found(const std::optional<Vec3>& hit, const std::string& name, const std::string& what,
                          Skips& skips) {
    if (!hit) skips.add(name, what);
    return hit;
}

// printf-style text of the method descriptions and errors; `f` takes doubles only.
template <class... Numbers>
std::string fmt(const char* f, Numbers... numbers) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, f, double(numbers)...);
    return buffer;
}

// Halfway between a and b.
double midway(double a, double b) {
    return 0.5 * (a + b);
}

double zOf(const std::optional<Vec3>& h) {
    return h ? h->z() : kNaN;
}

const char* sideSuffix(int s) {
    return s > 0 ? "-l" : "-r";
}

// The midline profile P(y), top to bottom.
struct Profile {
    std::vector<double> y, z;
    std::vector<Vec3> point;

    // Index of the extreme z (max when `most`, else min) over heights [y0, y1]; -1 if none. Ties (within
    // kTieMm) go to the lowest height when `lowest`, else to the middle.
    int extreme(double y0, double y1, bool most, bool lowest = false) const {
        int best = -1;
        for (std::size_t i = 0; i < y.size(); ++i) {
            if (y[i] < y0 || y[i] > y1 || std::isnan(z[i])) continue;
            if (best < 0 || (most ? z[i] > z[best] : z[i] < z[best])) best = int(i);
        }
        if (best < 0) return best;
        std::vector<int> ties;
        for (std::size_t i = 0; i < y.size(); ++i)
            if (y[i] >= y0 && y[i] <= y1 && !std::isnan(z[i]) && std::abs(z[i] - z[best]) <= kTieMm)
                ties.push_back(int(i));
        return lowest ? ties.back() : ties[ties.size() / 2];
    }
    // The valid index nearest to height h (within kNearestMm), or -1.
    int near(double h) const {
        int best = -1;
        for (std::size_t i = 0; i < y.size(); ++i)
            if (!std::isnan(z[i]) && std::abs(y[i] - h) <= kNearestMm &&
                (best < 0 || std::abs(y[i] - h) < std::abs(y[best] - h)))
                best = int(i);
        return best;
    }
    // near(h), or the failure of landmark `name`.
    int at(const std::string& name, double h) const {
        const int i = near(h);
        if (i < 0) fail(name, "no bone on the midline profile at its height");
        return i;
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

// ==== midline rules

Profile scanProfile(const ProjectionRays& F) {
    const mesh::AxisBox& box = F.box();
    Profile P;
    for (double y = box.max.y(); y >= box.min.y(); y -= kStep) {
        const auto h = F.front(0.0, y);
        P.y.push_back(y);
        P.z.push_back(zOf(h));
        P.point.push_back(h ? *h : Vec3::Zero());
    }
    return P;
}

// Profile indices of the upper face.
struct UpperFace {
    int endOfNasals = -1, glabella = -1, nasion = -1, supraglabella = -1;
};

UpperFace findUpperFace(const Profile& P) {
    const int n = int(P.y.size());
    int top = 0;
    while (top < n && std::isnan(P.z[top])) ++top;
    if (top == n) fail("end-of-nasals", "no bone on the midline");
    int ien = -1;
    for (int i = top + 1; i < n; ++i) {
        if (P.y[i] > P.y[top] - kBelowTopMm || std::isnan(P.z[i - 1])) continue;
        if (std::isnan(P.z[i]) || P.z[i] < P.z[i - 1] - kProfileJumpMm) {
            ien = i - 1;
            break;
        }
    }
    if (ien < 0) fail("end-of-nasals", "no nasal aperture found on the midline profile");
    const double yEN = P.y[ien];
    int ig = P.extreme(yEN + kGlabellaMinAboveNasalsMm, yEN + kGlabellaMaxAboveNasalsMm, true, true);
    if (ig < 0)
        fail("glabella",
             fmt("no bone %g-%g mm above end-of-nasals", kGlabellaMinAboveNasalsMm, kGlabellaMaxAboveNasalsMm));
    const int in = P.extreme(yEN, P.y[ig], false);
    ig = P.extreme(P.y[in] + kStep, P.y[in] + kGlabellaAboveNasionMm, true, true);
    const int isg = P.near(P.y[ig] + kSupraglabellaAboveMm);
    if (isg < 0) fail("supraglabella", fmt("no bone %g mm above glabella", kSupraglabellaAboveMm));
    return {ien, ig, in, isg};
}

// The anterior nasal spine: the first sample below the aperture where the profile comes forward again.
int findNasalSpine(const Profile& P, int ien) {
    const int n = int(P.y.size());
    for (int i = ien + kSpineStartSamples; i < n; ++i) {
        const bool wasDeep = std::isnan(P.z[i - 1]) || P.z[i - 1] < P.z[ien] - kSpineDepthMm;
        if (!std::isnan(P.z[i]) && wasDeep && P.z[i] >= P.z[ien] - kSpineDepthMm) return i;
    }
    fail("mid-philtrum", "no maxilla below the nasal aperture");
}

Vec3 findMenton(const ProjectionRays& F, double yANS) {
    const mesh::AxisBox& box = F.box();
    std::optional<Vec3> menton;
    for (double z = box.max.z(); z >= box.max.z() - kMentonSearchMm; z -= kStep) {
        const auto h = F.below(0.0, z);
        if (h && h->y() < yANS - kMentonBelowSpineMm && (!menton || h->y() < menton->y())) menton = h;
    }
    if (!menton) fail("beneath-chin", "no mandible under the front of the skull");
    return *menton;
}

// The incisal edges' heights: the maxilla runs down the profile from ANS, the mandible up from menton, each until
// the profile jumps back; a gap between them is an open mouth (the incisal edges). Without a mandible (no
// menton) the upper edge is where the maxilla's run ends and there is no lower edge.
struct IncisalEdges {
    bool open = false, mandible = true;
    double upperY = 0, lowerY = 0;
};

IncisalEdges findIncisalEdges(const Profile& P, int ians, const std::optional<Vec3>& mentonFound) {
    const int n = int(P.y.size());
    const double yANS = P.y[ians];
    int iUpper = ians;
    while (iUpper + 1 < n && !std::isnan(P.z[iUpper + 1]) && P.z[iUpper + 1] >= P.z[iUpper] - kProfileJumpMm) ++iUpper;
    if (!mentonFound) return {false, false, P.y[iUpper], kNaN};
    const Vec3& menton = *mentonFound;
    const double L = yANS - menton.y();
    int iLower = std::max(P.near(menton.y()), 0);
    while (iLower - 1 > iUpper && !std::isnan(P.z[iLower - 1]) && P.z[iLower - 1] >= P.z[iLower] - kProfileJumpMm)
        --iLower;
    IncisalEdges e;
    e.open = iLower > iUpper + 1;
    e.upperY = e.open ? P.y[iUpper] : yANS - kClosedBiteFraction * L;
    e.lowerY = e.open ? P.y[iLower] : e.upperY;
    return e;
}

// Profile indices of the lower face.
struct LowerFace {
    int midPhiltrum = -1, upperLip = -1, lowerLip = -1, mentalEminence = -1, chinLipFold = -1;
};

// Missing indices (-1) are left out in `skips`: the chin's landmarks without a menton.
LowerFace findLowerFace(const Profile& P, double yANS, const std::optional<Vec3>& menton, const IncisalEdges& edges,
                        Skips& skips) {
    auto at = [&](const std::string& name, double h) {
        return attempt(skips, [&] { return P.at(name, h); }).value_or(-1);
    };
    const double yProsthion =
        edges.upperY + std::min(kProsthionAboveEdgeMm, kProsthionFraction * (yANS - edges.upperY));
    LowerFace f;
    f.midPhiltrum = at("mid-philtrum", midway(yANS, yProsthion));
    f.upperLip = at("upper-lip-margin", yProsthion);
    if (!menton) {
        skips.dependents({"lower-lip-margin", "chin-lip-fold", "mental-eminence"}, "beneath-chin");
        return f;
    }
    const double yMenton = menton->y();
    const double yInfradentale =
        edges.lowerY - std::min(kInfradentaleBelowEdgeMm, kInfradentaleFraction * (edges.lowerY - yMenton));
    f.lowerLip = at("lower-lip-margin", yInfradentale);
    f.mentalEminence = P.extreme(yMenton, yMenton + kMentalEminenceFraction * (yInfradentale - yMenton), true);
    if (f.mentalEminence < 0) skips.add("mental-eminence", "no chin on the midline profile");
    if (f.lowerLip < 0 || f.mentalEminence < 0) {
        skips.dependents({"chin-lip-fold"}, f.lowerLip < 0 ? "lower-lip-margin" : "mental-eminence");
        return f;
    }
    f.chinLipFold = P.extreme(P.y[f.mentalEminence] + kStep, P.y[f.lowerLip], false);
    if (f.chinLipFold < 0) skips.add("chin-lip-fold", "no bone between mental eminence and lower-lip-margin");
    return f;
}

// The midline dowels found (indices >= 0, a menton), in the DowelSet's order.
void appendMidline(std::vector<Placed>& out, const Profile& P, const UpperFace& u, const LowerFace& l,
                   const std::optional<Vec3>& menton, const IncisalEdges& edges) {
    auto push = [&](const char* name, int i, const std::string& method) {
        if (i >= 0) out.push_back({name, P.point[i], method});
    };
    out.push_back({"supraglabella", P.point[u.supraglabella],
                   fmt("midline profile %g mm above glabella", kSupraglabellaAboveMm)});
    out.push_back({"glabella", P.point[u.glabella],
                   fmt("most anterior midline profile point within %g mm above nasion", kGlabellaAboveNasionMm)});
    out.push_back(
        {"nasion", P.point[u.nasion], "most posterior midline profile point between end-of-nasals and glabella"});
    out.push_back({"end-of-nasals", P.point[u.endOfNasals], "last midline profile point before the nasal aperture"});
    const std::string bite = !edges.mandible ? "no mandible, the upper incisal edge where the maxilla's profile ends"
                             : edges.open    ? "open mouth, incisal edges from the profile"
                                             : fmt("closed mouth, bite at %g of ANS-menton", kClosedBiteFraction);
    push("mid-philtrum", l.midPhiltrum, "midline profile halfway between ANS and upper-lip-margin");
    push("upper-lip-margin", l.upperLip,
         fmt("midline profile up to %g mm above the upper incisal edge (", kProsthionAboveEdgeMm) + bite + ")");
    push("lower-lip-margin", l.lowerLip,
         fmt("midline profile up to %g mm below the lower incisal edge (", kInfradentaleBelowEdgeMm) + bite + ")");
    push("chin-lip-fold", l.chinLipFold, "most posterior midline profile point above mental eminence");
    push("mental-eminence", l.mentalEminence, "most anterior midline profile point above menton");
    if (menton)
        out.push_back(
            {"beneath-chin", *menton, fmt("lowest hit of upward midline rays under the front %g mm", kMentonSearchMm)});
}

// What the bilateral rules take from the midline, local; what is missing is nothing.
struct Midline {
    double nasionY = 0, nasionZ = 0;
    std::optional<double> biteY;       // the upper incisal edge's height
    std::string noBite;                // why there is no bite height, as a skip reason
    double incisorZ = 0;               // the profile's depth at the bite height
    std::optional<double> lowerEdgeY;  // the lower incisal edge's height (with a mandible)
    std::optional<Vec3> menton;
};

// The ten midline dowels, or those the bone allows, appended to `out`; the others left out in `skips`. Throws
// when the upper face (nasion) is not found: nothing else can be.
Midline placeMidline(const ProjectionRays& F, std::vector<Placed>& out, Skips& skips) {
    const Profile P = scanProfile(F);
    const UpperFace u = findUpperFace(P);
    Midline m;
    m.nasionZ = P.z[u.nasion];
    m.nasionY = P.y[u.nasion];
    const std::optional<int> ians = attempt(skips, [&] { return findNasalSpine(P, u.endOfNasals); });
    if (!ians) {
        skips.dependents({"upper-lip-margin", "lower-lip-margin", "chin-lip-fold", "mental-eminence", "beneath-chin"},
                         "mid-philtrum");
        appendMidline(out, P, u, {}, std::nullopt, {});
        m.noBite = "depends on mid-philtrum";
        return m;
    }
    const double yANS = P.y[*ians];
    m.menton = attempt(skips, [&] { return findMenton(F, yANS); });
    const IncisalEdges edges = findIncisalEdges(P, *ians, m.menton);
    const LowerFace l = findLowerFace(P, yANS, m.menton, edges, skips);
    appendMidline(out, P, u, l, m.menton, edges);
    if (m.menton) m.lowerEdgeY = edges.lowerY;
    const int incisor = P.near(edges.upperY);
    if (incisor < 0) {
        m.noBite = "no incisors on the midline profile at the bite height";
        return m;
    }
    m.biteY = edges.upperY;
    m.incisorZ = P.z[incisor];
    return m;
}

// ==== orbit, brow and cheekbone rules

// The orbit on side s: alternate vertical and horizontal scans of the deep (orbit) run.
OrbitOutline findOrbit(const ProjectionRays& F, int s, double width, const Midline& m) {
    const std::string sfx = sideSuffix(s);
    auto deepAt = [&](double x, double y) {
        const auto h = F.front(x, y);
        return !h || h->z() < m.nasionZ - kOrbitDepthBehindNasionMm;
    };
    double xc = kOrbitStartFraction * width, yTop = 0, yBot = 0, uMed = 0, uLat = 0;
    for (int pass = 0; pass < kOrbitAlternations; ++pass) {
        std::vector<double> ys;
        std::vector<bool> deep;
        for (double y = m.nasionY + kOrbitScanAboveNasionMm; y >= m.nasionY - kOrbitScanBelowNasionMm; y -= kStep) {
            ys.push_back(y);
            deep.push_back(deepAt(s * xc, y));
        }
        const auto [a, b] = longestRun(deep, kOrbitBoneGapSamples);
        if (a < 0 || ys[a] - ys[b] < kOrbitMinMm) fail("supraorbital" + sfx, "no orbit found below the brow");
        yTop = ys[a];
        yBot = ys[b];
        const double yc = midway(yTop, yBot);
        std::vector<double> us;
        deep.clear();
        for (double u = kOrbitScanMedialMm; u <= kOrbitScanLateralFraction * width; u += kStep) {
            us.push_back(u);
            deep.push_back(deepAt(s * u, yc));
        }
        const auto [c, d] = longestRun(deep, kOrbitBoneGapSamples);
        if (c < 0 || us[d] - us[c] < kOrbitMinMm) fail("lateral-orbit" + sfx, "no orbit found across the face");
        uMed = us[c];
        uLat = std::min(us[d], uMed + kOrbitBreadthMm);
        xc = midway(uMed, uLat);
    }
    return {xc, uMed, uLat, yTop, yBot};
}

// Around the orbit: the brow ridge and the rim below it, the frontal eminence, the lateral orbit rim; those not
// found are left out in `skips`.
struct Orbital {
    std::optional<Vec3> supraorbital, suborbital, frontalEminence, lateralOrbit;
};

Orbital findOrbital(const ProjectionRays& F, int s, const OrbitOutline& o, double nasionZ, Skips& skips) {
    const std::string sfx = sideSuffix(s);
    auto need = [&](const std::optional<Vec3>& h, const std::string& name, const std::string& what) {
        return found(h, name + sfx, what, skips);
    };
    const double yc = midway(o.top, o.bottom);
    std::optional<Vec3> so, sub;
    for (double y = o.top; y <= o.top + kBrowReachMm; y += kStep) {
        const auto h = F.front(s * o.centre, y);
        if (h && (!so || h->z() > so->z())) so = h;
    }
    for (double y = o.bottom; y >= o.bottom - kRimReachMm; y -= kStep) {
        const auto h = F.front(s * o.centre, y);
        if (h && (!sub || h->z() > sub->z())) sub = h;
    }
    Orbital r;
    r.supraorbital = need(so, "supraorbital", "no brow ridge above the orbit");
    r.suborbital = need(sub, "suborbital", "no rim below the orbit");
    if (so)
        r.frontalEminence =
            need(F.front(s * kFrontalEminenceLateralFraction * o.centre, so->y() + kFrontalEminenceAboveMm),
                 "frontal-eminence", "no frontal bone");
    else
        skips.dependents({"frontal-eminence" + sfx}, "supraorbital" + sfx);
    const auto rim = F.front(s * o.lateral, yc);
    const double zRim = rim ? rim->z() : nasionZ - kRimBehindNasionMm;
    r.lateralOrbit = need(F.cast(Vec3(s * (o.lateral + kLateralOrbitRayStartMm), yc - kLateralOrbitBelowMm,
                                      zRim + kLateralOrbitRayStartMm),
                                 Vec3(-s, 0, -1)),
                          "lateral-orbit", "no bone behind the lateral orbit rim");
    return r;
}

// Inferior malar: down the zygomatic body from suborbital until the rays jump behind it.
Vec3 findInferiorMalar(const ProjectionRays& F, int s, const OrbitOutline& o, const Vec3& suborbital) {
    const double um = midway(o.centre, o.lateral);
    std::optional<Vec3> im, prev;
    for (double y = suborbital.y(); y >= suborbital.y() - kMalarScanMm; y -= kStep) {
        const auto h = F.front(s * um, y);
        if (prev && (!h || h->z() < prev->z() - kMalarJumpMm)) {
            im = prev;
            break;
        }
        if (h) prev = h;
    }
    if (!im) fail(std::string("inferior-malar") + sideSuffix(s), "no lower border of the zygomatic body found");
    return *im;
}

// ==== arch and jaw joint rules

// The most lateral hit of side rays over heights [y0, y1] and depths [z0, z1] (kGridStep grid).
std::optional<Vec3> mostLateral(const ProjectionRays& F, int s, double y0, double y1, double z0, double z1) {
    std::optional<Vec3> best;
    for (double y = y0; y <= y1; y += kGridStep)
        for (double z = z0; z <= z1; z += kGridStep) {
            const auto h = F.lateral(s, y, z);
            if (h && (!best || s * h->x() > s * best->x())) best = h;
        }
    return best;
}

// Zygion: with the ear opening midway between the cheekbone (lateral-orbit) and it, around its height; without,
// behind lateral-orbit around the orbit floor's height.
Vec3 findZygion(const ProjectionRays& F, int s, const OrbitOutline& o, const Vec3& lateralOrbit,
                const std::optional<Vec3>& ear) {
    std::optional<Vec3> zy;
    if (ear) {
        const double zMid = midway(lateralOrbit.z(), ear->z());
        zy = mostLateral(F, s, ear->y() - kArchBelowPorionMm, ear->y() + kArchAbovePorionMm, zMid - kArchHalfLengthMm,
                         zMid + kArchHalfLengthMm);
    } else {
        zy = mostLateral(F, s, o.bottom - kZygionBelowOrbitMm, o.bottom + kZygionAboveOrbitMm,
                         lateralOrbit.z() - kZygionMaxBehindMm, lateralOrbit.z() - kZygionMinBehindMm);
    }
    if (!zy) fail(std::string("zygomatic-arch") + sideSuffix(s), "no arch lateral of the temporal fossa");
    return *zy;
}

Vec3 findSupraglenoid(const ProjectionRays& F, int s, const Vec3& zygion, const std::optional<Vec3>& ear) {
    const auto h =
        ear ? F.lateral(s, ear->y() + kSupraglenoidAbovePorionMm, ear->z() + kSupraglenoidBeforePorionMm)
            : F.lateral(s, zygion.y() + kSupraglenoidAboveZygionMm, zygion.z() - kSupraglenoidBehindZygionMm);
    if (!h) fail(std::string("supraglenoid") + sideSuffix(s), "no arch root");
    return *h;
}

// ==== bite, ramus and molar rules

// The bite: level without the Frankfurt frame; in it, the occlusal plane rising backwards at kOcclusalCantDeg.
struct Bite {
    double y = 0, incisorZ = 0, rise = 0;
    double at(double z) const { return y + rise * (incisorZ - z); }
};

// Side rays along the bite, from behind the incisors backwards: depths and lateral offsets (NaN: no bone), and
// the teeth's median lateral offset.
struct BiteScan {
    std::vector<double> z, w;
    double teethW = 0;
};

BiteScan scanBite(const ProjectionRays& F, int s, const Bite& bite) {
    BiteScan scan;
    for (double z = bite.incisorZ - kBiteScanStartMm; z >= bite.incisorZ - kBiteScanEndMm; z -= kStep) {
        const auto h = F.lateral(s, bite.at(z), z);
        scan.z.push_back(z);
        scan.w.push_back(h ? s * h->x() : kNaN);
    }
    std::vector<double> teeth;
    for (std::size_t i = 0; i < scan.z.size(); ++i)
        if (scan.z[i] <= bite.incisorZ - kTeethMinBehindMm && scan.z[i] >= bite.incisorZ - kTeethMaxBehindMm &&
            !std::isnan(scan.w[i]))
            teeth.push_back(scan.w[i]);
    if (teeth.empty()) fail(std::string("occlusal-line") + sideSuffix(s), "no teeth along the bite height");
    std::nth_element(teeth.begin(), teeth.begin() + teeth.size() / 2, teeth.end());
    scan.teethW = teeth[teeth.size() / 2];
    return scan;
}

// The ramus as [anterior, posterior] indices of the scan.
std::pair<int, int> findRamus(const BiteScan& scan, int s, const Bite& bite, const std::optional<Vec3>& ear) {
    const std::vector<double>& zs = scan.z;
    const std::vector<double>& ws = scan.w;
    int ra = -1, rp = -1;
    if (ear) {
        // Between the ear opening and kRamusReachMm in front of it: the longest run lateral of the teeth (in front
        // of it stand the teeth, and the streaks of dental fillings can stand out as far as the ramus).
        std::vector<bool> lateral(zs.size(), false);
        for (std::size_t i = 0; i < zs.size(); ++i)
            lateral[i] = zs[i] <= ear->z() + kRamusReachMm && zs[i] >= ear->z() - kRamusBehindPorionMm &&
                         !std::isnan(ws[i]) && ws[i] > scan.teethW + kRamusLateralOfTeethMm;
        std::tie(ra, rp) = longestRun(lateral, kRamusGapSamples);
    } else {
        for (int i = 0; i < int(zs.size()); ++i) {
            if (zs[i] > bite.incisorZ - kRamusMinBehindIncisorsMm) continue;
            const bool ramus = !std::isnan(ws[i]) && ws[i] > scan.teethW + kRamusLateralOfTeethMm;
            if (ra < 0 && ramus) ra = i;
            if (ra >= 0 && (!ramus || zs[i] < zs[ra] - kRamusMaxWidthMm)) {
                rp = i - 1;
                break;
            }
        }
    }
    if (ra < 0 || rp < 0)
        fail(std::string("occlusal-line") + sideSuffix(s), "no ramus lateral of the teeth along the bite height");
    return {ra, rp};
}

// Over the second molar (depth zM2, in front of the ramus): the maxilla above the bite, halfway between the upper
// gum line and the cheekbone's lower border (the definition's "about halfway"); its height in `y`.
Vec3 findSupraM2(const ProjectionRays& F, int s, const BiteScan& scan, double zM2, const Bite& bite,
                 const Vec3& inferiorMalar, double& y) {
    auto nearTeeth = [&](const Vec3& q) { return s * q.x() < scan.teethW + kNearTeethMm; };
    y = midway(bite.at(zM2) + kGumLineMm, inferiorMalar.y());
    const auto h = F.lateral(s, y, zM2, nearTeeth);
    if (!h) fail(std::string("supra-m2") + sideSuffix(s), "no maxilla above the second molar");
    return *h;
}

// There, the mandible below the bite, halfway between the lower gum line and the mandible's lower border.
Vec3 findSubM2(const ProjectionRays& F, int s, const BiteScan& scan, double zM2, const Bite& bite, double lowerEdgeY,
               double& y) {
    const std::string name = std::string("sub-m2") + sideSuffix(s);
    const auto border = F.below(s * scan.teethW, zM2);
    if (!border) fail(name, "no mandible under the second molar");
    y = midway(lowerEdgeY + bite.rise * (bite.incisorZ - zM2) - kGumLineMm, border->y());
    const auto h = F.lateral(s, y, zM2);
    if (!h) fail(name, "no mandible below the second molar");
    return *h;
}

// ==== gonion rule

// In the side projection, the bone seen below the bite and behind the chin that lies furthest down and back (the
// outer edge of the angle), refined on the mesh near it: the vertex furthest down and back within kGonionRefineMm
// (exact under any rigid pre-transform, where the grid is not).
Vec3 findGonion(const ProjectionRays& F, int s, double width, const Vec3& menton, double biteY,
                const std::optional<Vec3>& ear) {
    const mesh::AxisBox& box = F.box();
    std::optional<Vec3> go;
    const double z0 = ear ? ear->z() : std::max(box.min.z(), menton.z() - kGonionMaxBehindMentonMm);
    const double z1 = ear ? ear->z() + kRamusReachMm : menton.z() - kGonionMinBehindMentonMm;
    const double lateralMin = (ear ? kGonionLateralFractionEar : kGonionLateralFraction) * width;
    for (double y = menton.y() - kGonionBelowMentonMm; y <= biteY - kGonionBelowBiteMm; y += kGridStep)
        for (double z = z0; z <= z1; z += kGridStep) {
            const auto h = F.lateral(s, y, z);
            if (!h || s * h->x() < lateralMin) continue;
            if (!go || -h->y() - h->z() > -go->y() - go->z()) go = h;
        }
    if (go) {
        constexpr double kRefine2 = kGonionRefineMm * kGonionRefineMm;
        const Vec3 seen = *go;
        for (const Vec3& v : F.skull().mesh().positions) {
            const Vec3 q = F.frame().toLocal(v);
            if ((q - seen).squaredNorm() > kRefine2 || s * q.x() < lateralMin) continue;
            if (-q.y() - q.z() > -go->y() - go->z()) go = q;
        }
    }
    if (!go) fail(std::string("gonion") + sideSuffix(s), "no mandibular angle");
    return *go;
}

// ==== one side

// The bilateral landmarks in the order of the DowelSet (each side's pair together).
enum SideLandmark {
    kFrontalEminence,
    kSupraorbital,
    kSuborbital,
    kInferiorMalar,
    kLateralOrbit,
    kZygomaticArch,
    kSupraglenoid,
    kGonion,
    kSupraM2,
    kOcclusalLine,
    kSubM2,
    kSideLandmarkCount
};
constexpr std::array<const char*, kSideLandmarkCount> kSideNames{
    "frontal-eminence", "supraorbital", "suborbital", "inferior-malar", "lateral-orbit", "zygomatic-arch",
    "supraglenoid",     "gonion",       "supra-m2",   "occlusal-line",  "sub-m2"};

using SidePlacement = std::array<std::optional<Placed>, kSideLandmarkCount>;

// The bite, ramus and molar dowels of side s (occlusal-line, supra-m2, sub-m2) into `p`; left out in `skips` where
// the bite, the ramus, the cheekbone or the mandible is missing.
void placeBiteSide(const ProjectionRays& F, int s, const Midline& m, const std::optional<Vec3>& ear,
                   const std::optional<Vec3>& inferiorMalar, SidePlacement& p, Skips& skips) {
    const std::string sfx = sideSuffix(s);
    if (!m.biteY) {
        skips.add("occlusal-line" + sfx, m.noBite);
        skips.dependents({"supra-m2" + sfx, "sub-m2" + sfx}, "occlusal-line" + sfx);
        return;
    }
    const Bite bite{*m.biteY, m.incisorZ, ear ? std::tan(kOcclusalCantDeg * M_PI / 180.0) : 0.0};
    const auto scan = attempt(skips, [&] { return scanBite(F, s, bite); });
    const auto ramus = scan ? attempt(skips, [&] { return findRamus(*scan, s, bite, ear); }) : std::nullopt;
    if (!ramus) {
        skips.dependents({"supra-m2" + sfx, "sub-m2" + sfx}, "occlusal-line" + sfx);
        return;
    }
    const auto [ra, rp] = *ramus;
    const double zRamus = midway(scan->z[ra], scan->z[rp]);
    if (const auto ol = found(F.lateral(s, bite.at(zRamus), zRamus), "occlusal-line" + sfx, "no ramus", skips))
        p[kOcclusalLine] = {"occlusal-line" + sfx, *ol, fmt("middle of the ramus at the bite height %.1f", ol->y())};
    const double zM2 = scan->z[ra] + kSecondMolarBeforeRamusMm;
    double y = 0;
    if (!inferiorMalar)
        skips.dependents({"supra-m2" + sfx}, "inferior-malar" + sfx);
    else if (const auto h = attempt(skips, [&] { return findSupraM2(F, s, *scan, zM2, bite, *inferiorMalar, y); }))
        p[kSupraM2] = {
            "supra-m2" + sfx, *h,
            fmt("maxilla over the second molar (%g mm before the ramus), height %.1f", kSecondMolarBeforeRamusMm, y)};
    if (!m.lowerEdgeY)
        skips.dependents({"sub-m2" + sfx}, "beneath-chin");
    else if (const auto h = attempt(skips, [&] { return findSubM2(F, s, *scan, zM2, bite, *m.lowerEdgeY, y); }))
        p[kSubM2] = {"sub-m2" + sfx, *h, fmt("mandible under the second molar, height %.1f", y)};
}

// The eleven dowels of side s in the order of the DowelSet, those the bone allows; the others left out in
// `skips`. `orbit` receives the orbit found, if any (without it nothing on the side is placed).
SidePlacement placeSide(const ProjectionRays& F, int s, double width, const Midline& m, const std::optional<Vec3>& ear,
                        std::optional<OrbitOutline>& orbit, Skips& skips) {
    const std::string sfx = sideSuffix(s);
    SidePlacement p;
    orbit = attempt(skips, [&] { return findOrbit(F, s, width, m); });
    if (!orbit) {
        const std::string failed = skips.list.back().name;
        for (const char* name : kSideNames) skips.add(name + sfx, "depends on " + failed);
        return p;
    }
    const OrbitOutline& o = *orbit;
    const Orbital orb = findOrbital(F, s, o, m.nasionZ, skips);
    std::optional<Vec3> im, zy, sg;
    if (orb.suborbital)
        im = attempt(skips, [&] { return findInferiorMalar(F, s, o, *orb.suborbital); });
    else
        skips.dependents({"inferior-malar" + sfx}, "suborbital" + sfx);
    if (orb.lateralOrbit)
        zy = attempt(skips, [&] { return findZygion(F, s, o, *orb.lateralOrbit, ear); });
    else
        skips.dependents({"zygomatic-arch" + sfx}, "lateral-orbit" + sfx);
    if (zy)
        sg = attempt(skips, [&] { return findSupraglenoid(F, s, *zy, ear); });
    else
        skips.dependents({"supraglenoid" + sfx}, "zygomatic-arch" + sfx);
    placeBiteSide(F, s, m, ear, im, p, skips);
    std::optional<Vec3> go;
    if (m.menton && m.biteY)
        go = attempt(skips, [&] { return findGonion(F, s, width, *m.menton, *m.biteY, ear); });
    else
        skips.dependents({"gonion" + sfx}, m.menton ? "occlusal-line" + sfx : std::string("beneath-chin"));

    auto put = [&](SideLandmark k, const std::optional<Vec3>& at, const std::string& method) {
        if (at) p[k] = Placed{kSideNames[k] + sfx, *at, method};
    };
    put(kFrontalEminence, orb.frontalEminence,
        fmt("frontal bone %g mm above supraorbital, %.1f mm lateral", kFrontalEminenceAboveMm,
            kFrontalEminenceLateralFraction * o.centre));
    put(kSupraorbital, orb.supraorbital,
        fmt("most anterior point within %g mm above the orbit (top %.1f mm) at x %.1f", kBrowReachMm, o.top, o.centre));
    put(kSuborbital, orb.suborbital,
        fmt("most anterior point within %g mm below the orbit (bottom %.1f mm) at x %.1f", kRimReachMm, o.bottom,
            o.centre));
    put(kInferiorMalar, im,
        fmt("last zygomatic point before the rays jump behind it, x %.1f", midway(o.centre, o.lateral)));
    put(kLateralOrbit, orb.lateralOrbit,
        fmt("45-degree ray %g mm below the orbit centre at the lateral rim (%.1f mm)", kLateralOrbitBelowMm,
            o.lateral));
    put(kZygomaticArch, zy,
        ear ? "most lateral hit of lateral rays midway between lateral-orbit and the ear opening"
            : "most lateral hit of lateral rays around the orbit-floor level");
    put(kSupraglenoid, sg,
        ear ? fmt("lateral surface %g mm above and %g mm in front of porion (the arch root)",
                  kSupraglenoidAbovePorionMm, kSupraglenoidBeforePorionMm)
            : fmt("lateral surface %g mm above and %g mm behind zygion", kSupraglenoidAboveZygionMm,
                  kSupraglenoidBehindZygionMm));
    put(kGonion, go,
        ear ? "side projection: furthest down-and-back on the lateral mandible in front of the ear opening"
            : "side projection: furthest down-and-back on the lateral mandible below the bite");
    return p;
}

// The rules in one frame; also what the Frankfurt horizontal is estimated from.
struct Pass {
    std::vector<Placed> out;
    Skips skips;
    std::array<OrbitOutline, 2> orbit;  // [0] the left (+x), [1] the right; a side without, the other's
    double nasionZ = 0;
};

// `porion` (local, per side; from the Frankfurt estimate once the frame is level) anchors the rules of the
// arch, the jaw joint and the ramus where it is known (see the header comment). Throws without nasion or an orbit.
Pass runRules(const ProjectionRays& F, const std::array<std::optional<Vec3>, 2>& porion = {}) {
    Pass pass;
    const mesh::AxisBox& box = F.box();
    const double width = box.max.x() - box.min.x();
    const Midline m = placeMidline(F, pass.out, pass.skips);
    pass.nasionZ = m.nasionZ;
    std::array<SidePlacement, 2> sides;
    std::array<std::optional<OrbitOutline>, 2> orbits;
    for (int side = 0; side < 2; ++side)
        sides[side] = placeSide(F, side == 0 ? 1 : -1, width, m, porion[side], orbits[side], pass.skips);
    if (!orbits[0] && !orbits[1])
        throw Error("Rhine placement: too little of the skull to orient it: no orbit on either side (" +
                    pass.skips.list.back().reason + ")");
    for (int side = 0; side < 2; ++side) pass.orbit[side] = orbits[side] ? *orbits[side] : *orbits[1 - side];
    for (std::size_t k = 0; k < kSideLandmarkCount; ++k)
        for (const SidePlacement& placed : sides)
            if (placed[k]) pass.out.push_back(*placed[k]);
    return pass;
}

// The catalogue's order of `names`' position: the midline, then the pairs.
int catalogueIndex(const std::string& name) {
    static const std::array<const char*, 10> kMidline{
        "supraglabella",    "glabella",         "nasion",        "end-of-nasals",   "mid-philtrum",
        "upper-lip-margin", "lower-lip-margin", "chin-lip-fold", "mental-eminence", "beneath-chin"};
    for (std::size_t i = 0; i < kMidline.size(); ++i)
        if (name == kMidline[i]) return int(i);
    for (std::size_t k = 0; k < kSideLandmarkCount; ++k)
        for (int side = 0; side < 2; ++side)
            if (name == kSideNames[k] + std::string(sideSuffix(side == 0 ? 1 : -1)))
                return int(kMidline.size() + 2 * k + side);
    return int(kMidline.size() + 2 * kSideLandmarkCount);
}

// The first landmark `later` leaves out that `earlier` placed, as a failure text; empty when none.
std::string lostLandmark(const Pass& earlier, const Pass& later) {
    for (const SkippedLandmark& k : later.skips.list)
        if (!earlier.skips.has(k.name)) return "Rhine placement: " + k.name + ": " + k.reason;
    return {};
}

}  // namespace

std::string describeSkipped(const std::vector<SkippedLandmark>& skipped) {
    std::string text;
    for (const SkippedLandmark& k : skipped) text += (text.empty() ? "" : ", ") + k.name + " (" + k.reason + ")";
    return text;
}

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
    AnatomicalFrame frame = plane.frame;
    Pass pass = runRules(ProjectionRays(skull, frame));
    FrankfurtEstimate fh;
    if (options.frankfurt) fh = estimateFrankfurtHorizontal(ProjectionRays(skull, frame), pass.orbit, pass.nasionZ);
    const double pitch = (fh.found ? fh.inputPitchDeg : 0.0) - options.frankfurtTiltDeg;
    if (pitch != 0.0 || fh.found) {
        const AnatomicalFrame input = frame;
        if (pitch != 0.0) frame = pitchFrame(frame, pitch);
        // The ear anchors of the second pass; one found porion stands, mirrored, for the other side too, so
        // that both sides follow the same rules.
        std::array<std::optional<Vec3>, 2> ear;
        for (int side = 0; side < 2; ++side)
            if (fh.found && fh.porion[side]) ear[side] = frame.toLocal(*fh.porion[side]);
        for (int side = 0; side < 2; ++side)
            if (!ear[side] && ear[1 - side])
                ear[side] = Vec3(-ear[1 - side]->x(), ear[1 - side]->y(), ear[1 - side]->z());
        // The estimate alone (no tilt asked for) must not lose a landmark the input frame places.
        std::string lost;
        try {
            Pass turned = runRules(ProjectionRays(skull, frame), ear);
            lost = lostLandmark(pass, turned);
            if (lost.empty() || options.frankfurtTiltDeg != 0.0) {
                pass = std::move(turned);
                fh.applied = fh.found;
            }
        } catch (const Error& e) {
            if (options.frankfurtTiltDeg != 0.0) throw;
            lost = e.what();
        }
        if (!fh.applied && options.frankfurtTiltDeg == 0.0) {
            frame = input;
            fh.failure = lost;
        }
    }
    const std::vector<Placed>& out = pass.out;
    std::vector<SkippedLandmark> skipped = pass.skips.list;
    std::stable_sort(skipped.begin(), skipped.end(), [](const SkippedLandmark& a, const SkippedLandmark& b) {
        return catalogueIndex(a.name) < catalogueIndex(b.name);
    });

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
    if (!anatomicalFrameFromDowels(set))
        throw Error("Rhine placement: too little of the skull to orient it from the dowels placed; not placed: " +
                    describeSkipped(skipped));
    if (report) {
        report->planeNormal = frame.rotation.row(0).transpose();  // local x axis in skull coordinates
        report->planeOffset = -frame.translation.x();
        report->symmetryRmsMm = plane.rmsMm;
        report->frankfurt = fh;
        report->frame = frame;
        report->methods.clear();
        for (const Placed& p : out) report->methods.push_back(p.method);
        report->snapDistanceMm = pr.snapDistanceMm;
        report->skipped = std::move(skipped);
    }
    return set;
}

}  // namespace likeness::forensic
