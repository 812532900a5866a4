#include <catch2/catch.hpp>

#include "core/error.h"
#include "forensic/depth_lookup.h"
#include "tables_fixtures.h"

using namespace likeness;
using namespace likeness::forensic;

namespace {

TissueDepthLibrary builtIn() {
    return TissueDepthLibrary::loadDirectory(test::assets() + "/tissue-depth");
}

std::vector<std::string> names(const LandmarkCatalogue& c) {
    std::vector<std::string> out;
    for (const Landmark& l : c.landmarks()) out.push_back(l.name);
    return out;
}

}  // namespace

TEST_CASE("all 32 Rhine dowels get depths from every Rhine table, left and right alike", "[forensic][lookup]") {
    const TissueDepthLibrary library = builtIn();
    const LandmarkCatalogue rhine = loadLandmarkCatalogue(test::assets(), "rhine");
    DepthLookupOptions options;
    options.catalogue = &rhine;
    for (const TissueDepthTable& t : library.tables()) {
        if (t.set() != "rhine") continue;
        INFO(t.id());
        const DepthLookup r = lookupDepths(library, t.id(), names(rhine), options);
        CHECK(r.tableId == t.id());
        CHECK(r.fills.empty());
        REQUIRE(r.depths.size() == 32);
        for (std::size_t i = 0; i < r.depths.size(); ++i) {
            const Landmark& l = rhine.landmarks()[i];
            CHECK(r.depths[i].landmark == l.name);
            CHECK(r.depths[i].row == l.tableLandmark);
            CHECK(r.depths[i].depthMm == *t.depth(l.tableLandmark));
            CHECK(r.depths[i].n == t.n());
            CHECK(r.depths[i].tableId == t.id());
        }
    }
    const DepthLookup r =
        lookupDepths(library, "rhine:american-black:male:obese", {"gonion-l", "gonion-r", "gonion"}, options);
    CHECK(r.depths[0].depthMm == 24.0);
    CHECK(r.depths[1].depthMm == 24.0);
    CHECK(r.depths[2].depthMm == 24.0);
}

TEST_CASE("a missing cell is an error naming every missing landmark", "[forensic][lookup]") {
    const TissueDepthLibrary library = builtIn();
    const LandmarkCatalogue manhein = loadLandmarkCatalogue(test::assets(), "manhein");
    DepthLookupOptions options;
    options.catalogue = &manhein;
    // Female 45-55 (N = 5): the nasion and root-of-zygoma means are damaged ("0.9").
    try {
        lookupDepths(library, "manhein:black:female:45-55", names(manhein), options);
        FAIL("expected an error");
    } catch (const Error& e) {
        const std::string m = e.what();
        CHECK_THAT(m, Catch::StartsWith("manhein:black:female:45-55: no depth for 3 of 31 landmarks: "));
        CHECK_THAT(m, Catch::Contains("nasion (mean: "));
        CHECK_THAT(m, Catch::Contains("root-of-zygoma-l (row root-of-zygoma)"));
        CHECK_THAT(m, Catch::Contains("root-of-zygoma-r (row root-of-zygoma)"));
        CHECK_THAT(m, Catch::Contains("choose a fill policy"));
        CHECK(m.find('\n') == std::string::npos);
    }
    CHECK_THROWS_WITH(lookupDepths(library, "rhine:american-black:male:normal", {"nasion", "tragion"}),
                      Catch::Contains("no depth for 1 of 2 landmarks: tragion (not a landmark of this table)"));
    CHECK_THROWS_WITH(lookupDepths(library, "rhine:no-such:male:normal", {"nasion"}),
                      Catch::Contains("unknown table id"));
}

TEST_CASE("nearest-age-group fills from the nearest age group of the same population and sex", "[forensic][lookup]") {
    const TissueDepthLibrary library = builtIn();
    DepthLookupOptions options;
    options.fill = FillPolicy::NearestAgeGroup;
    // 35-45 (mid-age 40) is nearer to 45-55 (50) than 19-34 (26.5) is.
    const DepthLookup r =
        lookupDepths(library, "manhein:black:female:45-55", {"glabella", "nasion", "root-of-zygoma"}, options);
    REQUIRE(r.depths.size() == 3);
    CHECK(r.depths[0].depthMm == 4.8);
    CHECK(r.depths[0].tableId == "manhein:black:female:45-55");
    CHECK(r.depths[1].depthMm == 5.2);
    CHECK(r.depths[2].depthMm == 5.6);
    REQUIRE(r.fills.size() == 2);
    CHECK(r.fills[0].landmark == "nasion");
    CHECK(r.fills[0].fromTableId == "manhein:black:female:35-45");
    CHECK(r.fills[0].depthMm == 5.2);
    CHECK_THAT(r.fills[0].reason, Catch::StartsWith("mean: "));
    CHECK(r.fills[1].landmark == "root-of-zygoma");
    CHECK(r.depths[1].tableId == "manhein:black:female:35-45");
    CHECK(r.depths[1].n == 21);

    // The absent male 45-55 column: every depth comes from male 35-45, and every fill is recorded.
    const LandmarkCatalogue manhein = loadLandmarkCatalogue(test::assets(), "manhein");
    options.catalogue = &manhein;
    const DepthLookup all = lookupDepths(library, "manhein:black:male:45-55", names(manhein), options);
    CHECK(all.fills.size() == 31);
    const TissueDepthTable& older = library.resolve("manhein:black:male:35-45");
    for (std::size_t i = 0; i < all.fills.size(); ++i) {
        CHECK(all.fills[i].fromTableId == older.id());
        CHECK(all.fills[i].depthMm == *older.depth(all.depths[i].row));
    }

    // Helmer opisthocranion survives only for women 20-29; from 50-59 the fill passes over the
    // equally near 40-49 and 60+ (both damaged) and the nearer 30-39 (damaged) to reach it.
    const DepthLookup o = lookupDepths(library, "helmer:white-european:female:50-59", {"opisthocranion"}, options);
    CHECK(o.fills.at(0).fromTableId == "helmer:white-european:female:20-29");
    CHECK(o.depths.at(0).depthMm == 4.5);
    const auto order =
        fillCandidates(library, library.resolve("helmer:white-european:female:50-59"), FillPolicy::NearestAgeGroup);
    REQUIRE(order.size() == 4);
    CHECK(order[0]->group() == "40-49");
    CHECK(order[1]->group() == "60+");
    CHECK(order[2]->group() == "30-39");
    CHECK(order[3]->group() == "20-29");
    // Nothing to fill from: men have no surviving opisthocranion.
    CHECK_THROWS_WITH(lookupDepths(library, "helmer:white-european:male:20-29", {"opisthocranion"}, options),
                      Catch::Contains("fill policy nearest-age-group found no related table"));
}

TEST_CASE("nearest-build fills from the nearest build of the same source, population and sex", "[forensic][lookup]") {
    const std::string path = test::writeTemp("builds.csv",
                                             "set,population_id,sex,group,build,landmark,mean_mm\n"
                                             "lab,local,male,normal,normal,nasion,\n"
                                             "lab,local,male,normal,normal,gonion,\n"
                                             "lab,local,male,obese,obese,nasion,8\n"
                                             "lab,local,male,obese,obese,gonion,\n"
                                             "lab,local,male,emaciated,emaciated,nasion,5\n"
                                             "lab,local,male,emaciated,emaciated,gonion,9\n"
                                             "lab,local,female,obese,obese,gonion,12\n");
    TissueDepthLibrary library;
    library.addFile(path);
    DepthLookupOptions options;
    options.fill = FillPolicy::NearestBuild;
    const DepthLookup r = lookupDepths(library, "lab:local:male:normal", {"nasion", "gonion"}, options);
    REQUIRE(r.fills.size() == 2);
    CHECK(r.fills[0].fromTableId == "lab:local:male:obese");  // normal: obese first
    CHECK(r.fills[0].depthMm == 8);
    CHECK(r.fills[1].fromTableId == "lab:local:male:emaciated");  // obese lacks it too; never the other sex
    CHECK(r.fills[1].depthMm == 9);
    const auto fromEmaciated =
        fillCandidates(library, library.resolve("lab:local:male:emaciated"), FillPolicy::NearestBuild);
    REQUIRE(fromEmaciated.size() == 2);
    CHECK(fromEmaciated[0]->build() == "normal");
    CHECK(fromEmaciated[1]->build() == "obese");
    // Without a policy the same request is an error naming both landmarks.
    CHECK_THROWS_WITH(lookupDepths(library, "lab:local:male:normal", {"nasion", "gonion"}),
                      Catch::Contains("no depth for 2 of 2 landmarks: nasion (mean: empty in " + path + "); gonion"));
    // Manhein has a single build: nothing to fill from.
    const TissueDepthLibrary builtin = builtIn();
    CHECK(fillCandidates(builtin, builtin.resolve("manhein:white:female:46-55"), FillPolicy::NearestBuild).empty());
    CHECK(fillCandidates(builtin, builtin.resolve("rhine:american-black:female:normal"), FillPolicy::NearestBuild)
              .size() == 2);
    CHECK(fillCandidates(builtin, builtin.resolve("rhine:american-black:female:normal"), FillPolicy::NearestAgeGroup)
              .empty());
}

TEST_CASE("fill policy names", "[forensic][lookup]") {
    for (FillPolicy p : {FillPolicy::None, FillPolicy::NearestBuild, FillPolicy::NearestAgeGroup})
        CHECK(parseFillPolicy(fillPolicyName(p)) == p);
    CHECK_THROWS_WITH(parseFillPolicy("nearest"), Catch::Contains("unknown fill policy 'nearest'"));
}
