// Automatic placement of Rhine's 32 dowels on real skulls: the Bielefeld mean skull (shared data) and the
// CGAL sample skull segmented from skull_2.9.inr (LIKENESS_CGAL_SKULL_MESH), each checked for complete
// placement on the bone, left/right mirror symmetry through the fitted plane, the vertical order of the
// midline and anthropometric distances. The figures in the comments were measured on these skulls.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "core/error.h"
#include "forensic/dowel_file.h"
#include "forensic/landmark_picks.h"
#include "forensic/rhine_placement.h"
#include "incomplete_skull.h"
#include "mesh/mesh_reader.h"
#include "mesh/test_meshes.h"
#include "shared_data.h"
#include "volume/read_volume.h"
#include "volume/tissue_surface.h"

using namespace likeness;
using namespace likeness::forensic;

namespace {

const std::vector<std::string> kMidline = {"supraglabella",   "glabella",         "nasion",           "end-of-nasals",
                                           "mid-philtrum",    "upper-lip-margin", "lower-lip-margin", "chin-lip-fold",
                                           "mental-eminence", "beneath-chin"};
const std::vector<std::string> kBilateral = {"frontal-eminence", "supraorbital",   "suborbital",   "inferior-malar",
                                             "lateral-orbit",    "zygomatic-arch", "supraglenoid", "gonion",
                                             "supra-m2",         "occlusal-line",  "sub-m2"};

struct Measured {
    double maxMirrorMm = 0.0;  // largest |reflect(left) − right| over the 11 pairs
    double nasionMenton = 0.0, bizygomatic = 0.0, bigonial = 0.0, orbitHeightL = 0.0, orbitHeightR = 0.0;
    std::vector<double> heights;  // of the midline points along the anatomical up axis, kMidline order
};

// Checks a Rhine dowel set on `skull` (bases within `onBoneMm` of the bone) and measures it against the
// mid-sagittal plane of `report`.
Measured measure(const SkullModel& skull, const DowelSet& set, const RhinePlacementReport& report,
                 const RhinePlacementOptions& options, double onBoneMm) {
    REQUIRE(set.dowels.size() == 32);
    CHECK(set.landmarkSet == "rhine");
    std::set<std::string> names;
    for (const Dowel& d : set.dowels) {
        names.insert(d.name);
        CHECK(skull.scene().closestPoint(d.position).distance < onBoneMm);
    }
    for (const std::string& m : kMidline) CHECK(names.count(m) == 1);
    for (const std::string& b : kBilateral) CHECK((names.count(b + "-l") == 1 && names.count(b + "-r") == 1));
    CHECK(std::abs(report.planeNormal.norm() - 1.0) < 1e-9);

    auto at = [&](const std::string& name) {
        const Dowel* d = set.find(name);
        REQUIRE(d != nullptr);
        return d->position;
    };
    const Vec3 n = report.planeNormal;
    auto reflect = [&](const Vec3& p) { return Vec3(p - 2.0 * (n.dot(p) - report.planeOffset) * n); };
    const Vec3 up = options.rotation.row(1).transpose();  // anatomical +Y in skull coordinates
    const Vec3 left = options.rotation.row(0).transpose();
    Measured m;
    for (const std::string& b : kBilateral) {
        const Vec3 l = at(b + "-l"), r = at(b + "-r");
        CHECK(left.dot(l - r) > 0.0);  // -l on the subject's left
        m.maxMirrorMm = std::max(m.maxMirrorMm, (reflect(l) - r).norm());
    }
    for (const std::string& name : kMidline) {
        m.heights.push_back(up.dot(at(name)));
        CHECK(std::abs(n.dot(at(name)) - report.planeOffset) < 1.0);  // midline points on the plane
    }
    m.nasionMenton = (at("nasion") - at("beneath-chin")).norm();
    m.bizygomatic = (at("zygomatic-arch-l") - at("zygomatic-arch-r")).norm();
    m.bigonial = (at("gonion-l") - at("gonion-r")).norm();
    m.orbitHeightL = up.dot(at("supraorbital-l") - at("suborbital-l"));
    m.orbitHeightR = up.dot(at("supraorbital-r") - at("suborbital-r"));
    std::printf(
        "mirror max %.2f mm, nasion-menton %.1f, bizygomatic %.1f, bigonial %.1f, orbit heights %.1f %.1f, "
        "symmetry RMS %.2f mm\n",
        m.maxMirrorMm, m.nasionMenton, m.bizygomatic, m.bigonial, m.orbitHeightL, m.orbitHeightR, report.symmetryRmsMm);
    return m;
}

Measured placeAndMeasure(const SkullModel& skull, const RhinePlacementOptions& options,
                         RhinePlacementReport* reportOut = nullptr) {
    RhinePlacementReport report;
    const DowelSet set = placeRhineDowels(skull, options, &report);
    REQUIRE(report.methods.size() == set.dowels.size());
    for (const Dowel& d : set.dowels) {
        CHECK(d.hasDirection);
        CHECK(d.direction.dot(skull.stableNormal(d.position, 5.0)) > 0.999);
    }
    if (reportOut) *reportOut = report;
    return measure(skull, set, report, options, 1e-6);
}

void checkMidlineOrder(const Measured& m) {
    for (std::size_t i = 1; i < m.heights.size(); ++i) {
        INFO(kMidline[i - 1] << " above " << kMidline[i]);
        CHECK(m.heights[i - 1] > m.heights[i]);
    }
}


// The mean and the largest distance (mm) of `automatic` from the manual placement of `name` (tests/data), and
// the largest over the midline landmarks.
struct ManualDistance {
    double mean = 0, max = 0, midlineMax = 0;
};
ManualDistance fromManual(const SkullModel& skull, const DowelSet& automatic, const std::string& name) {
    const std::string path = std::string(LIKENESS_ASSETS_DIR) + "/../tests/data/forensic/manual-landmarks/" + name + ".json";
    const DowelSet manual = backProjectPicks(skull, readLandmarkPicks(path), path);
    REQUIRE(manual.dowels.size() == 32);
    ManualDistance out;
    for (const Dowel& m : manual.dowels) {
        const Dowel* a = automatic.find(m.name);
        REQUIRE(a);
        const double d = (a->position - m.position).norm();
        out.mean += d / manual.dowels.size();
        out.max = std::max(out.max, d);
        if (std::find(kMidline.begin(), kMidline.end(), m.name) != kMidline.end()) out.midlineMax = std::max(out.midlineMax, d);
    }
    std::printf("%s: automatic against manual landmarks: mean %.2f mm, max %.1f mm, midline max %.1f mm\n", name.c_str(),
                out.mean, out.max, out.midlineMax);
    return out;
}
}  // namespace

TEST_CASE("Rhine placement on the mean skull: complete, symmetric, ordered, plausible", "[rhine][shared]") {
    const std::filesystem::path path = likeness::testing::sharedDataFile("mean-skull-skin/skull.obj");
    const SkullModel skull(mesh::readMesh(path.string()));
    const Measured m = placeAndMeasure(skull, {});
    checkMidlineOrder(m);
    // Measured: mirror max 5.8 mm (the mean skull's orbits sit ~2.5 mm off its cranial plane), nasion-menton
    // 115.1, bizygomatic 126.8, bigonial 91.9, orbit heights 43.0 / 44.5 mm (supraorbital to suborbital).
    CHECK(m.maxMirrorMm < 7.0);
    CHECK(m.nasionMenton > 100.0);
    CHECK(m.nasionMenton < 135.0);
    CHECK(m.bizygomatic > 110.0);
    CHECK(m.bizygomatic < 150.0);
    CHECK(m.bigonial > 85.0);
    CHECK(m.bigonial < 115.0);
    CHECK(m.orbitHeightL > 30.0);
    CHECK(m.orbitHeightL < 50.0);
    CHECK(m.orbitHeightR > 30.0);
    CHECK(m.orbitHeightR < 50.0);
}

TEST_CASE("Rhine placement follows a rigid pre-transform: the same points on a rotated mean skull", "[rhine][shared]") {
    const std::filesystem::path path = likeness::testing::sharedDataFile("mean-skull-skin/skull.obj");
    mesh::TriangleMesh anatomical = mesh::readMesh(path.string());
    mesh::TriangleMesh turned = anatomical;
    Mat3 R;  // skull = R × anatomical + t: the skull lies face down along −Y, crown along +Z (as CGAL's)
    R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    const Vec3 t(120.0, 40.0, 100.0);
    for (Vec3& p : turned.positions) p = R * p + t;
    const SkullModel a(std::move(anatomical)), b(std::move(turned));
    const DowelSet da = placeRhineDowels(a);
    RhinePlacementOptions options;
    options.rotation = R.transpose();
    options.translation = -R.transpose() * t;
    const DowelSet db = placeRhineDowels(b, options);
    REQUIRE(da.dowels.size() == db.dowels.size());
    for (std::size_t i = 0; i < da.dowels.size(); ++i) {
        INFO(da.dowels[i].name);
        CHECK(db.dowels[i].name == da.dowels[i].name);
        CHECK((R * da.dowels[i].position + t - db.dowels[i].position).norm() < 0.5);
    }
}

TEST_CASE("Rhine placement on the CGAL sample skull (segmented from skull_2.9.inr)", "[rhine][data]") {
    const char* path = std::getenv("LIKENESS_CGAL_SKULL_MESH");
    if (!path || !std::filesystem::exists(path)) {
        WARN("LIKENESS_CGAL_SKULL_MESH not set; skipped");
        SUCCEED("skipped");  // a skip, not a test without assertions
        return;
    }
    const SkullModel skull(mesh::readMesh(path));
    RhinePlacementOptions options;  // the segmented CT lies face towards −Y, crown towards +Z: frame "x,z,-y"
    options.rotation << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    RhinePlacementReport report;
    const Measured m = placeAndMeasure(skull, options, &report);
    checkMidlineOrder(m);
    // Measured on this 4 mm-voxel scan with the mouth wide open: nasion-menton 100.8 (jaw open), bizygomatic
    // 142.4. Known gap: the automatic orbit runs on into the temporal fossa behind the unresolved lateral rim,
    // so the orbit points differ between the sides (mirror max 8.6 mm, left orbit height 51.5 mm); the
    // sample case corrects them by hand (next section).
    CHECK(m.maxMirrorMm < 10.0);
    CHECK(m.nasionMenton > 90.0);
    CHECK(m.nasionMenton < 140.0);
    CHECK(m.bizygomatic > 110.0);
    CHECK(m.bizygomatic < 150.0);

    SECTION("the sample case's hand-corrected dowels lie on this mesh and pass the checks") {
        const DowelSet sample = readDowelFile(std::string(LIKENESS_ASSETS_DIR) + "/cases/cgal-skull/dowels.json");
        // Positions only, but for the two suborbital dowels, set level and forward by hand.
        for (const Dowel& d : sample.dowels) CHECK(d.hasDirection == (d.name.rfind("suborbital-", 0) == 0));
        const Measured c = measure(skull, sample, report, options, 0.01);
        checkMidlineOrder(c);
        std::printf("sample case: mirror max %.2f mm, nasion-menton %.1f, orbit heights %.1f %.1f\n", c.maxMirrorMm,
                    c.nasionMenton, c.orbitHeightL, c.orbitHeightR);
        // Measured: mirror max 4.8 mm, nasion-menton 117.5, orbit heights 42.0 / 42.0 mm.
        CHECK(c.maxMirrorMm < 5.0);
        CHECK(c.nasionMenton > 100.0);
        CHECK(c.nasionMenton < 135.0);
        CHECK(c.orbitHeightL > 30.0);
        CHECK(c.orbitHeightL < 50.0);
        CHECK(c.orbitHeightR > 30.0);
        CHECK(c.orbitHeightR < 50.0);
    }
}

TEST_CASE("Rhine placement fails naming the landmark when too little is left to orient the skull", "[rhine]") {
    const SkullModel sphere(mesh::test::icosphere(4, 80.0));
    CHECK_THROWS_WITH(placeRhineDowels(sphere), Catch::Contains("Rhine placement: "));
}

TEST_CASE("The Frankfurt horizontal on cthead: ear openings found, the skull levelled, the tilt turns it",
          "[rhine][frankfurt][shared]") {
    const std::filesystem::path path = likeness::testing::sharedDataFile("cthead/CThead.nhdr");
    const SkullModel skull(volume::extractBoneSurface(volume::readVolume(path.string()), {1300.0}).mesh);
    RhinePlacementOptions options;  // cthead: superior −z, anterior −y, the subject's left −x
    options.rotation << -1, 0, 0, 0, 0, -1, 0, -1, 0;
    RhinePlacementReport level, tilted;
    const DowelSet a = placeRhineDowels(skull, options, &level);
    options.frankfurtTiltDeg = 5.0;
    const DowelSet b = placeRhineDowels(skull, options, &tilted);
    const FrankfurtEstimate& fh = level.frankfurt;
    REQUIRE(fh.found);
    CHECK(fh.applied);
    for (int side = 0; side < 2; ++side) {
        REQUIRE(fh.porion[side]);
        REQUIRE(fh.orbitale[side]);
    }
    // Measured: the scan's frame pitched 10.8 deg; porions 5.1 mm from mirror images, Frankfurt lines 84.5 and
    // 81.1 mm long (left, right).
    std::printf("cthead Frankfurt: input pitch %.2f deg\n", fh.inputPitchDeg);
    const AnatomicalFrame& f = level.frame;
    auto local = [&](const std::optional<Vec3>& p) { return f.toLocal(*p); };
    const Vec3 meanLine = 0.5 * (local(fh.orbitale[0]) + local(fh.orbitale[1]) - local(fh.porion[0]) - local(fh.porion[1]));
    CHECK(std::abs(std::atan2(meanLine.y(), meanLine.z())) < 1e-6);  // levelled: orbitale and porion at one height
    for (int side = 0; side < 2; ++side) {
        const Vec3 line = local(fh.orbitale[side]) - local(fh.porion[side]);
        CHECK(std::abs(std::atan2(line.y(), line.z()) * 180.0 / M_PI) < 3.0);
        CHECK(line.norm() > 65.0);
        CHECK(line.norm() < 95.0);
        CHECK((side == 0 ? 1 : -1) * local(fh.porion[side]).x() > 40.0);  // on its own side
    }
    const Vec3 pl = local(fh.porion[0]), pr = local(fh.porion[1]);
    const double mirror = (Vec3(-pl.x(), pl.y(), pl.z()) - pr).norm();
    std::printf("cthead Frankfurt: porions %.1f mm from mirror images, lines %.1f and %.1f mm\n", mirror,
                (local(fh.orbitale[0]) - pl).norm(), (local(fh.orbitale[1]) - pr).norm());
    CHECK(mirror < 6.0);
    // The tilt turns the frame about its left-right axis by exactly minus the tilt, the face up: in the tilted
    // frame orbitale lies above porion.
    const Mat3 turn = tilted.frame.rotation * level.frame.rotation.transpose();
    CHECK((turn - Eigen::AngleAxisd(-5.0 * M_PI / 180.0, Vec3::UnitX()).toRotationMatrix()).norm() < 1e-9);
    const Vec3 tiltedLine = tilted.frame.toLocal(*fh.orbitale[0]) - tilted.frame.toLocal(*fh.porion[0]);
    CHECK(tiltedLine.y() > 0.0);
    REQUIRE(a.dowels.size() == b.dowels.size());
    // Against the manual placement (measured: mean 3.86 mm, max 15.9 mm at sub-m2-r, midline max 3.3 mm).
    const ManualDistance m = fromManual(skull, a, "cthead");
    CHECK(m.mean < 4.5);
    CHECK(m.max < 20.0);
    CHECK(m.midlineMax < 4.0);
}

TEST_CASE("Without an ear opening (the smoothed mean skull) the frame's own pitch is kept", "[rhine][frankfurt][shared]") {
    const std::filesystem::path path = likeness::testing::sharedDataFile("mean-skull-skin/skull.obj");
    const SkullModel skull(mesh::readMesh(path.string()));
    RhinePlacementReport with, without;
    RhinePlacementOptions options;
    const DowelSet a = placeRhineDowels(skull, options, &with);
    options.frankfurt = false;
    const DowelSet b = placeRhineDowels(skull, options, &without);
    CHECK(!with.frankfurt.found);
    CHECK(!with.frankfurt.applied);
    CHECK(with.frankfurt.orbitale[0].has_value());  // the orbits are found; the meatus is too shallow
    REQUIRE(a.dowels.size() == b.dowels.size());
    for (std::size_t i = 0; i < a.dowels.size(); ++i) CHECK(a.dowels[i].position == b.dowels[i].position);
    // Against the manual placement (measured: mean 3.18 mm, max 7.1 mm at frontal-eminence-l, midline max 2.4 mm).
    const ManualDistance m = fromManual(skull, a, "mean-skull-skin");
    CHECK(m.mean < 3.5);
    CHECK(m.max < 8.0);
    CHECK(m.midlineMax < 3.0);
}

namespace {

// The mean skull, whole and with `part` cut away, and its whole-skull placement.
struct CutSkull {
    DowelSet whole;
    std::unique_ptr<SkullModel> cut;
};

CutSkull meanSkullWithout(likeness::testing::MissingPart part) {
    const std::string path = likeness::testing::sharedDataFile("mean-skull-skin/skull.obj");
    mesh::TriangleMesh mesh = mesh::readMesh(path);
    CutSkull c;
    c.whole = placeRhineDowels(SkullModel(mesh));
    c.cut = std::make_unique<SkullModel>(likeness::testing::withoutPart(std::move(mesh), c.whole, part));
    return c;
}

}  // namespace

TEST_CASE("Rhine placement on the mean skull without mandible places what the bone allows and says what it left out",
          "[rhine][incomplete][shared]") {
    const CutSkull c = meanSkullWithout(likeness::testing::MissingPart::Mandible);
    RhinePlacementReport report;
    const DowelSet set = placeRhineDowels(*c.cut, {}, &report);
    std::printf("no mandible: %zu dowels placed; not placed: %s\n", set.dowels.size(),
                describeSkipped(report.skipped).c_str());
    REQUIRE(set.dowels.size() + report.skipped.size() == 32);
    std::set<std::string> skipped;
    for (const SkippedLandmark& k : report.skipped) {
        skipped.insert(k.name);
        CHECK_FALSE(k.reason.empty());
        CHECK_FALSE(set.find(k.name));
    }
    // Measured: 24 placed; the chin's four, the gonions and sub-m2 left out. The cut keeps the rami above the
    // occlusal plane, where occlusal-line is placed (15-17 mm higher than on the whole skull, as the bite height
    // rises with the upper incisors' cut crowns).
    CHECK(set.dowels.size() == 24);
    for (const char* name : {"beneath-chin", "mental-eminence", "chin-lip-fold", "lower-lip-margin", "gonion-l",
                             "gonion-r", "sub-m2-l", "sub-m2-r"})
        CHECK(skipped.count(name) == 1);
    CHECK(report.skipped.front().name == "lower-lip-margin");  // the catalogue's order
    for (const SkippedLandmark& k : report.skipped)
        if (k.name == "beneath-chin")
            CHECK(k.reason == "no mandible under the front of the skull");
        else if (k.name == "mental-eminence" || k.name == "gonion-l")
            CHECK(k.reason == "depends on beneath-chin");
    // The rest stands where the whole skull's placement put it (measured: within 2.6 mm, most within 0.6).
    for (const Dowel& d : set.dowels) {
        INFO(d.name);
        if (d.name.rfind("occlusal-line", 0) != 0) CHECK((d.position - c.whole.find(d.name)->position).norm() < 3.0);
    }
}

TEST_CASE("Rhine placement on the mean skull without nasal bones, a zygomatic arch or teeth",
          "[rhine][incomplete][shared]") {
    using likeness::testing::MissingPart;
    for (const auto& [part, label] : {std::pair{MissingPart::NasalBones, "no nasal bones"},
                                      std::pair{MissingPart::LeftZygomaticArch, "no left zygomatic arch"},
                                      std::pair{MissingPart::Teeth, "edentulous"}}) {
        INFO(label);
        const CutSkull c = meanSkullWithout(part);
        RhinePlacementReport report;
        const DowelSet set = placeRhineDowels(*c.cut, {}, &report);
        std::printf("%s: %zu dowels placed; not placed: %s\n", label, set.dowels.size(),
                    describeSkipped(report.skipped).c_str());
        for (const Dowel& d : set.dowels) {
            const double moved = (d.position - c.whole.find(d.name)->position).norm();
            if (moved > 3.0) std::printf("  %s moved %.1f mm\n", d.name.c_str(), moved);
        }
        CHECK(set.dowels.size() + report.skipped.size() == 32);
    }
}
