#pragma once
// The Frankfurt horizontal of a skull: the plane through the porions (tops of the ear openings) and the
// orbitales (lowest points of the orbit margins), estimated in the front and side projections of a frame whose
// x = 0 is the mid-sagittal plane (skull_symmetry.h), and the rotation that levels the frame to it. Seed 000
// (section III.A) orients the skull before its landmarks are located; this is that orientation's pitch.

#include <array>
#include <optional>
#include <string>

#include "core/types.h"
#include "forensic/projection_rays.h"
#include "forensic/skull_projection.h"

namespace likeness::forensic {

// Front rays pass into the orbit where they hit no bone, or bone this far behind nasion or more, mm (an adult
// orbit is about 45 mm deep). Tuned by looking at the placements on the development skulls (mean-skull-skin,
// cthead, the CGAL sample skull) while the rules were written, as are the others here unless said otherwise.
inline constexpr double kOrbitDepthBehindNasionMm = 25.0;
// A run of such rays bridges up to this many samples of 0.5 mm (5 mm) of bone inside the orbit: thin walls
// and struts that a scan or a smoothed mesh shows as bone. Tuned likewise.
inline constexpr int kOrbitBoneGapSamples = 10;

// An orbit as found in the front projection of the symmetry frame, mm: its centre line, medial and lateral
// ends as offsets lateral of the midline (x = 0), its top and bottom heights (local y).
struct OrbitOutline {
    double centre = 0, medial = 0, lateral = 0, top = 0, bottom = 0;
};

struct FrankfurtOptions {
    // Where the ear opening is sought: this far behind the orbitale at its height, mm (an adult's Frankfurt line
    // is about 75–85 mm long; cthead's are 81 and 85 mm) ...
    double porionBehindOrbitaleMm = 78.0;
    double porionReachMm = 25.0;  // ... and a meatus this far from there at most, mm
    // An estimate outside these is taken for a wrong one and not used: the pitch of the orbitale − porion line
    // to the frame's horizontal, degrees, and the line's length, mm (generous bounds around the figures above).
    double maxPitchDeg = 30.0;
    double minLineMm = 55.0;
    double maxLineMm = 110.0;
};

// The Frankfurt horizontal as estimated, skull coordinates. [0] the subject's left, [1] the right.
struct FrankfurtEstimate {
    bool found = false;  // an orbitale and a porion on at least one side each, and a plausible line
    std::array<std::optional<Vec3>, 2> porion, orbitale;
    // The angle of the orbitale − porion line (side means) above the horizontal of the symmetry-fitted input
    // frame, degrees: the skull was turned by this minus the tilt.
    double inputPitchDeg = 0.0;
    // Whether the landmarks were located in the Frankfurt frame (set by placeRhineDowels). Not when nothing was
    // found, when the estimate was implausible (FrankfurtOptions: over 30 degrees, or a porion-orbitale line
    // outside 55-110 mm), or when a rule found no bone in that frame; `failure` says which of the last two, and
    // the input frame's placement is returned.
    bool applied = false;
    std::string failure;
};

// Orbitale on side s (+1 the subject's left, −1 the right) of `rays`' frame, local: the lowest point of the
// orbit's lower margin below `orbit`, found by front rays that pass 25 mm behind nasion (local z `nasionZ`)
// inside the orbit. Nothing when no column finds the rim.
std::optional<Vec3> findOrbitale(const ProjectionRays& rays, const OrbitOutline& orbit, int s, double nasionZ);

// Porion on side s of `rays`' frame, local: the bone just above the ear opening (a pit of the side projection)
// nearest `expected` (local) within options.porionReachMm. Nothing on a skull whose meatus is closed or shallow.
std::optional<Vec3> findPorion(const ProjectionRays& rays, const Vec3& expected, int s,
                               const FrankfurtOptions& options = {});

// The Frankfurt horizontal of the skull seen by `rays` (a frame whose x = 0 is the mid-sagittal plane), from
// its two orbits and the depth of nasion (local z, mm). `found` false and `failure` set when implausible.
FrankfurtEstimate estimateFrankfurtHorizontal(const ProjectionRays& rays, const std::array<OrbitOutline, 2>& orbits,
                                              double nasionZ, const FrankfurtOptions& options = {});

// `frame` turned about its x axis (the mid-sagittal plane stays x = 0) by `degrees`, positive the face down: a
// local point at (y, z) goes to (y cos θ − z sin θ, y sin θ + z cos θ). By an estimate's inputPitchDeg it levels
// the frame the estimate was made in.
AnatomicalFrame pitchFrame(const AnatomicalFrame& frame, double degrees);

}  // namespace likeness::forensic
