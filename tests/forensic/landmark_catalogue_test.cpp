#include <catch2/catch.hpp>

#include <map>
#include <set>

#include "core/error.h"
#include "forensic/landmark_catalogue.h"
#include "forensic/tissue_depth_library.h"
#include "tables_fixtures.h"

using namespace likeness;
using namespace likeness::forensic;

namespace {

struct Counts {
    std::size_t entries, points, midline, left, right;
};

Counts count(const LandmarkCatalogue& c) {
    Counts k{c.landmarks().size(), c.pointCount(), 0, 0, 0};
    for (const Landmark& l : c.landmarks()) {
        k.midline += l.side == Side::Midline;
        k.left += l.side == Side::Left;
        k.right += l.side == Side::Right;
    }
    return k;
}

}  // namespace

TEST_CASE("the three catalogues load with the seed's point counts", "[forensic][catalogue]") {
    CHECK(landmarkCatalogueNames(test::assets()) == std::vector<std::string>{"helmer", "manhein", "rhine"});
    // Rhine: 32 dowels = 10 midline + 11 bilateral pairs, 21 numbered points 1-22 without 17 (Appendix B).
    const Counts rhine = count(loadLandmarkCatalogue(test::assets(), "rhine"));
    CHECK(rhine.entries == 32);
    CHECK(rhine.points == 21);
    CHECK(rhine.midline == 10);
    CHECK(rhine.left == 11);
    CHECK(rhine.right == 11);
    // Manhein: 19 points (Appendix C), 7 on the midline.
    const Counts manhein = count(loadLandmarkCatalogue(test::assets(), "manhein"));
    CHECK(manhein.points == 19);
    CHECK(manhein.midline == 7);
    CHECK(manhein.entries == 7 + 2 * 12);
    // Helmer: 34 points (Appendix D), 15 on the midline.
    const Counts helmer = count(loadLandmarkCatalogue(test::assets(), "helmer"));
    CHECK(helmer.points == 34);
    CHECK(helmer.midline == 15);
    CHECK(helmer.entries == 15 + 2 * 19);
}

TEST_CASE("Rhine's dowels carry the issue's names and the appendix numbers", "[forensic][catalogue]") {
    const LandmarkCatalogue c = loadLandmarkCatalogue(test::assets(), "rhine");
    const std::vector<std::string> midline = {
        "supraglabella",    "glabella",         "nasion",        "end-of-nasals",   "mid-philtrum",
        "upper-lip-margin", "lower-lip-margin", "chin-lip-fold", "mental-eminence", "beneath-chin"};
    const std::vector<std::string> bilateral = {"frontal-eminence", "supraorbital",   "suborbital",   "inferior-malar",
                                                "lateral-orbit",    "zygomatic-arch", "supraglenoid", "gonion",
                                                "supra-m2",         "occlusal-line",  "sub-m2"};
    for (std::size_t i = 0; i < midline.size(); ++i) {
        const Landmark& l = c.at(midline[i]);
        CHECK(l.number == static_cast<int>(i) + 1);
        CHECK(l.side == Side::Midline);
        CHECK(l.tableLandmark == midline[i]);
    }
    for (std::size_t i = 0; i < bilateral.size(); ++i) {
        const int number = static_cast<int>(i) + (i < 6 ? 11 : 12);  // 11-16, then 18-22 (no 17)
        const Landmark& l = c.at(bilateral[i] + "-l");
        const Landmark& r = c.at(bilateral[i] + "-r");
        CHECK(l.number == number);
        CHECK(r.number == number);
        CHECK(l.side == Side::Left);
        CHECK(r.side == Side::Right);
        CHECK(l.tableLandmark == bilateral[i]);
        CHECK(r.tableLandmark == bilateral[i]);
    }
    CHECK(c.find("supraorbital") == nullptr);
    CHECK_THROWS_WITH(c.at("supraorbital"), Catch::Contains("has no landmark 'supraorbital'"));
}

TEST_CASE("every entry has a placement guide, pairs agree, and its table row exists in every table of its set",
          "[forensic][catalogue]") {
    const TissueDepthLibrary library = TissueDepthLibrary::loadDirectory(test::assets() + "/tissue-depth");
    for (const std::string& name : landmarkCatalogueNames(test::assets())) {
        const LandmarkCatalogue c = loadLandmarkCatalogue(test::assets(), name);
        INFO(name);
        CHECK(c.tableSet() == name);
        std::map<int, std::set<std::string>> rowsByNumber;
        for (const Landmark& l : c.landmarks()) {
            INFO(l.name);
            CHECK(l.description.size() >= 60);
            rowsByNumber[l.number].insert(l.tableLandmark);
            if (l.side != Side::Midline) {
                const std::string stem = l.name.substr(0, l.name.size() - 2);
                const Landmark* other = c.find(stem + (l.side == Side::Left ? "-r" : "-l"));
                REQUIRE(other != nullptr);
                CHECK(other->number == l.number);
                CHECK(other->tableLandmark == l.tableLandmark);
            }
            std::size_t tables = 0;
            for (const TissueDepthTable& t : library.tables()) {
                if (t.set() != c.tableSet()) continue;
                ++tables;
                const DepthCell* cell = t.cell(l.tableLandmark);
                REQUIRE(cell != nullptr);
                CHECK(cell->number == l.number);
            }
            CHECK(tables >= 6);
        }
        for (const auto& [number, rows] : rowsByNumber) CHECK(rows.size() == 1);  // one row per point number
    }
}

TEST_CASE("a bad catalogue gives an error naming the file and the field", "[forensic][catalogue]") {
    auto load = [](const std::string& name, const std::string& landmarks,
                   const std::string& format = "likeness-landmarks/1") {
        const std::string path = test::writeTemp(name, R"({"format": ")" + format +
                                                           R"(", "catalogue": "t", "title": "T", "source": "S",
                                                           "table_set": "t", "landmarks": [)" +
                                                           landmarks + "]}");
        return std::make_pair(path, [path] { return LandmarkCatalogue::load(path); });
    };
    const std::string ok =
        R"({"name": "gonion-l", "number": 3, "side": "left", "description": "d", "table_landmark": "gonion"})";
    {
        auto [path, f] = load("ok.json", ok);
        CHECK(f().landmarks().size() == 1);
    }
    {
        auto [path, f] = load("format.json", ok, "likeness-dowels/1");
        CHECK_THROWS_WITH(f(), Catch::Contains(path) && Catch::Contains("expected \"likeness-landmarks/1\""));
    }
    {
        auto [path, f] =
            load("nodesc.json", R"({"name": "nasion", "number": 3, "side": "midline", "table_landmark": "nasion"})");
        CHECK_THROWS_WITH(f(), Catch::Contains(path) && Catch::Contains("landmarks[0] (nasion)") &&
                                   Catch::Contains("missing field 'description'"));
    }
    {
        auto [path, f] = load(
            "side.json",
            R"({"name": "nasion", "number": 3, "side": "centre", "description": "d", "table_landmark": "nasion"})");
        CHECK_THROWS_WITH(f(), Catch::Contains(path) && Catch::Contains(".side: 'centre'"));
    }
    {
        auto [path, f] = load(
            "suffix.json",
            R"({"name": "gonion-l", "number": 3, "side": "right", "description": "d", "table_landmark": "gonion"})");
        CHECK_THROWS_WITH(f(), Catch::Contains(path) && Catch::Contains("(gonion-l).side"));
    }
    {
        auto [path, f] = load("dup.json", ok + "," + ok);
        CHECK_THROWS_WITH(f(), Catch::Contains(path) && Catch::Contains("landmarks[1] (gonion-l).name: duplicate"));
    }
    {
        auto [path, f] = load(
            "number.json",
            R"({"name": "nasion", "number": "3", "side": "midline", "description": "d", "table_landmark": "nasion"})");
        CHECK_THROWS_WITH(f(),
                          Catch::Contains(path) && Catch::Contains("(nasion).number: expected a positive integer"));
    }
    CHECK_THROWS_WITH(
        loadLandmarkCatalogue(test::assets(), "krogman"),
        Catch::Contains("unknown landmark catalogue 'krogman'") && Catch::Contains("helmer, manhein, rhine"));
}
