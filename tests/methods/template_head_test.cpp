#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "forensic/forensic_fixtures.h"
#include "methods/template_head.h"
#include "spline/tessellate.h"

using namespace likeness;
using namespace likeness::forensic;
using namespace likeness::methods;
namespace fs = std::filesystem;

namespace {

// A template assembled by hand: the analytic head, every catalogue landmark at some (u,v).
TemplateHead handMadeTemplate() {
    TemplateHead t;
    t.surface = likeness::testing::analyticHead();
    t.sourceMesh = "analytic.ply";
    t.transform.scale = 17.0;
    t.transform.rotation = Eigen::AngleAxisd(0.3, Vec3::UnitX()).toRotationMatrix();
    t.transform.translation = Vec3(1.0, -2.0, 3.0);
    t.report.rays = 100;
    t.report.fitSamples = 90;
    t.report.unknowns = {180, 600};
    t.report.meshToSurfaceFace = {12, 0.25, 0.2, 0.75};
    const auto& names = skinLandmarkCatalogue();
    for (std::size_t k = 0; k < names.size(); ++k) {
        const Vec2 uv(0.3 + 0.4 * k / names.size(), 0.35 + 0.3 * k / names.size());
        t.landmarks.push_back({names[k], uv, t.surface.evaluate(uv.x(), uv.y()).position, 0.0});
    }
    return t;
}

std::string writeText(const std::string& name, const std::string& text) {
    const fs::path p = fs::temp_directory_path() / name;
    std::ofstream(p) << text;
    return p.string();
}

}  // namespace

TEST_CASE("skin landmarks may carry every catalogue's names; Rhine's 32 are required", "[forensic][template]") {
    const auto& names = skinLandmarkCatalogue();
    CHECK(names.size() == 95);  // Rhine 32, then Manhein's 18 new names, then Helmer's 45 new names
    CHECK(names.front() == "supraglabella");
    CHECK(names[31] == "sub-m2-r");
    CHECK(names[32] == "lateral-nostril-l");
    CHECK(names[50] == "vertex");
    CHECK(names.back() == "opisthocranion");
    CHECK(std::count(names.begin(), names.end(), "gonion-l") == 1);  // in all three catalogues, listed once
    CHECK(std::count(names.begin(), names.end(), "end-of-nasal") == 1);
    const auto& required = requiredSkinLandmarks();
    CHECK(required.size() == 32);
    CHECK(std::equal(required.begin(), required.end(), names.begin()));
    CHECK(coveredCatalogues(required) == std::vector<std::string>{"rhine"});
    CHECK(coveredCatalogues(names) == std::vector<std::string>{"rhine", "manhein", "helmer"});
    REQUIRE(skinLandmarkCatalogues().size() == 3);
    CHECK(skinLandmarkCatalogues()[1].catalogue == "manhein");
    CHECK(skinLandmarkCatalogues()[1].names.size() == 31);
    CHECK(skinLandmarkCatalogues()[2].names.size() == 53);
}

TEST_CASE("a template survives a save and load exactly", "[forensic][template]") {
    const TemplateHead t = handMadeTemplate();
    const std::string path = (fs::temp_directory_path() / "likeness_template_roundtrip.json").string();
    writeTemplate(path, t);
    const TemplateHead back = readTemplate(path);
    CHECK(back.sourceMesh == t.sourceMesh);
    CHECK(back.transform.scale == t.transform.scale);
    CHECK(back.transform.rotation == t.transform.rotation);
    CHECK(back.transform.translation == t.transform.translation);
    CHECK(back.surface.levelCount() == t.surface.levelCount());
    CHECK(back.surface.flattened().controlPoints() == t.surface.flattened().controlPoints());
    REQUIRE(back.landmarks.size() == t.landmarks.size());
    for (std::size_t k = 0; k < t.landmarks.size(); ++k) {
        CHECK(back.landmarks[k].name == t.landmarks[k].name);
        CHECK(back.landmarks[k].uv == t.landmarks[k].uv);
        CHECK(back.landmarks[k].skin == t.landmarks[k].skin);
    }
    CHECK(back.report.unknowns == t.report.unknowns);
    CHECK(back.report.meshToSurfaceFace.rms == 0.25);
    CHECK(back.face.minZ == t.face.minZ);
    REQUIRE(back.landmark("nasion") != nullptr);
    CHECK(back.landmark("nasion")->uv == t.landmark("nasion")->uv);
    CHECK(back.landmark("bregma") == nullptr);
    fs::remove(path);
}

TEST_CASE("corrupt template files are refused with errors naming the file and the problem", "[forensic][template]") {
    const Json good = templateToJson(handMadeTemplate());
    auto refuse = [](const Json& doc, const std::string& needle) {
        const std::string path = writeText("likeness_template_bad.json", doc.dump());
        CHECK_THROWS_WITH(readTemplate(path), Catch::Contains("likeness_template_bad.json") && Catch::Contains(needle));
    };
    Json j = good;
    j["format"] = "likeness-hspline/1";
    refuse(j, "expected \"likeness-template/1\"");
    j = good;
    j.erase("landmarks");
    refuse(j, "missing field 'landmarks'");
    j = good;
    j["landmarks"][3]["name"] = "bregma";
    refuse(j, "unknown landmark 'bregma'");
    j = good;
    j["landmarks"].erase(j["landmarks"].begin() + 5);  // a Rhine name
    refuse(j, "missing landmark 'upper-lip-margin'");
    j = good;
    j["landmarks"][0]["uv"] = {0.5, 1.5};
    refuse(j, "uv must lie in");
    j = good;
    j["surface"]["level0"].erase(j["surface"]["level0"].begin());
    refuse(j, "level0 must hold");
    j = good;
    j["source"]["transform"]["rotation"][0] = {2.0, 0.0, 0.0};
    refuse(j, "orthonormal");
    const std::string broken = writeText("likeness_template_bad.json", good.dump().substr(0, 200));
    CHECK_THROWS_WITH(readTemplate(broken), Catch::Contains("not valid JSON"));
}

TEST_CASE("a template's landmarks tell which catalogues it covers", "[forensic][template]") {
    TemplateHead t = handMadeTemplate();
    CHECK(coveredCatalogues(t) == std::vector<std::string>{"rhine", "manhein", "helmer"});
    // Without one Helmer-only name the template still covers Rhine and Manhein.
    t.landmarks.erase(std::find_if(t.landmarks.begin(), t.landmarks.end(),
                                   [](const TemplateLandmark& l) { return l.name == "euryon-l"; }));
    CHECK(coveredCatalogues(t) == std::vector<std::string>{"rhine", "manhein"});
    // A file with only Rhine's names reads back and covers Rhine alone; an optional name alone is kept.
    Json j = templateToJson(t);
    Json kept = Json::array();
    for (const Json& l : j["landmarks"]) {
        const std::string name = l["name"].get<std::string>();
        const auto& req = requiredSkinLandmarks();
        if (std::find(req.begin(), req.end(), name) != req.end() || name == "pogonion") kept.push_back(l);
    }
    std::reverse(kept.begin(), kept.end());  // read back in catalogue order whatever the file's order
    j["landmarks"] = kept;
    const TemplateHead back = templateFromJson(j, "T.json");
    REQUIRE(back.landmarks.size() == 33);
    CHECK(back.landmarks.front().name == "supraglabella");
    CHECK(back.landmarks.back().name == "pogonion");
    CHECK(coveredCatalogues(back) == std::vector<std::string>{"rhine"});
}

TEST_CASE("skin landmark files are checked name by name", "[forensic][template]") {
    SkinLandmarks s;
    s.mesh = "head.off";
    for (const std::string& name : requiredSkinLandmarks()) s.landmarks.push_back({name, Vec3(1, 2, 3)});
    const Json good = skinLandmarksToJson(s);
    const SkinLandmarks back = skinLandmarksFromJson(good, "L.json");
    CHECK(back.landmarks.size() == 32);
    {
        // Other catalogues' names are accepted and kept, in catalogue order (Manhein's before Helmer's).
        Json extra = good;
        extra["landmarks"].insert(extra["landmarks"].begin(), Json{{"name", "euryon-r"}, {"position", {4, 5, 6}}});
        extra["landmarks"].push_back({{"name", "lateral-nostril-l"}, {"position", {7, 8, 9}}});
        const SkinLandmarks more = skinLandmarksFromJson(extra, "L.json");
        REQUIRE(more.landmarks.size() == 34);
        CHECK(more.landmarks[0].name == "supraglabella");
        CHECK(more.landmarks[32].name == "lateral-nostril-l");
        CHECK(more.landmarks[32].position == Vec3(7, 8, 9));
        CHECK(more.landmarks[33].name == "euryon-r");
        CHECK(more.landmarks[33].position == Vec3(4, 5, 6));
    }
    {
        // A missing Rhine name is an error naming it.
        Json missing = good;
        missing["landmarks"].erase(missing["landmarks"].begin() + 24);
        CHECK_THROWS_WITH(skinLandmarksFromJson(missing, "L.json"),
                          Catch::Contains("L.json") && Catch::Contains("missing landmark 'gonion-l'"));
    }
    Json j = good;
    j["landmarks"][0]["name"] = "nose-tip";
    CHECK_THROWS_WITH(skinLandmarksFromJson(j, "L.json"),
                      Catch::Contains("L.json") && Catch::Contains("unknown landmark 'nose-tip'"));
    j = good;
    j["landmarks"][1]["name"] = j["landmarks"][0]["name"];
    CHECK_THROWS_WITH(skinLandmarksFromJson(j, "L.json"), Catch::Contains("given twice"));
    j = good;
    j["transform"]["scale"] = -1.0;
    CHECK_THROWS_WITH(skinLandmarksFromJson(j, "L.json"), Catch::Contains("scale must be a positive number"));
    j = good;
    j["transform"]["rotation"] = {{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // a mirror
    CHECK_THROWS_WITH(skinLandmarksFromJson(j, "L.json"), Catch::Contains("determinant +1"));
    j = good;
    j["landmarks"][2].erase("position");
    CHECK_THROWS_WITH(skinLandmarksFromJson(j, "L.json"), Catch::Contains("missing field 'position'"));
}

TEST_CASE("building a template projects each skin landmark to its foot point", "[forensic][template]") {
    const spline::HierarchicalSurface truth = likeness::testing::analyticHead();
    // The mesh in its own frame: the truth scaled down by 17 and turned; the transform undoes it.
    HeadTransform tr;
    tr.scale = 17.0;
    tr.rotation = Eigen::AngleAxisd(-0.4, Vec3::UnitY()).toRotationMatrix();
    tr.translation = Vec3(2.0, 5.0, -1.0);
    mesh::TriangleMesh m = spline::tessellate(truth, {256, 256, false});
    auto toSource = [&](const Vec3& x) { return Vec3(tr.rotation.transpose() * ((x - tr.translation) / tr.scale)); };
    for (Vec3& p : m.positions) p = toSource(p);
    SkinLandmarks s;
    s.transform = tr;
    const auto& names = skinLandmarkCatalogue();
    for (std::size_t k = 0; k < names.size(); ++k) {
        const double u = 0.3 + 0.4 * k / names.size(), v = 0.3 + 0.45 * k / names.size();
        s.landmarks.push_back({names[k], toSource(truth.evaluate(u, v).position)});
    }
    TemplateBuildOptions o;
    o.fit.samplesU = 256;
    o.fit.samplesV = 192;
    o.fit.meshSampleSpacing = 4.0;
    o.sourceMesh = "analytic.ply";
    const TemplateBuild b = buildTemplate(m, s, o);
    REQUIRE(b.head.landmarks.size() == names.size());
    for (std::size_t k = 0; k < names.size(); ++k) {
        const TemplateLandmark& l = b.head.landmarks[k];
        INFO(l.name);
        CHECK(l.name == names[k]);
        CHECK((l.skin - tr.apply(s.landmarks[k].position)).norm() < 1e-9);
        CHECK((b.head.surface.evaluate(l.uv.x(), l.uv.y()).position - l.skin).norm() ==
              Approx(l.distance).margin(1e-9));
        CHECK(l.distance < 0.05);
    }
    CHECK(b.head.transform.scale == 17.0);
    CHECK(b.report.meshToSurfaceFace.rms < 0.03);
}
