// The Riolo atlas in assets/ and the targets it gives: every atlas pair reaches exactly its scaled
// distance, the displacement is the smallest one (first-order condition), and the fallbacks.
#include <Eigen/Dense>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "growth/atlas_targets.h"

using namespace likeness;
using namespace likeness::growth;

namespace {

const GrowthAtlas& riolo() {
    static const GrowthAtlas atlas = readGrowthAtlas(std::string(LIKENESS_ASSETS_DIR) + "/growth/riolo.json");
    return atlas;
}

// Cephalometric landmarks of a six-year-old skull, roughly (mm; +Y up, +Z anterior, +X left).
std::vector<std::pair<std::string, Vec3>> childSkull() {
    return {{"sella", {0, 20, -10}},
            {"nasion", {0, 25, 60}},
            {"basion", {0, -15, -22}},
            {"anterior-nasal-spine", {0, -18, 70}},
            {"posterior-nasal-spine", {0, -20, 8}},
            {"pogonion", {0, -70, 55}},
            {"gnathion", {0, -76, 50}},
            {"menton", {0, -79, 44}},
            {"condylion-l", {44, -2, -6}},
            {"condylion-r", {-44, -1, -5}},
            {"gonion-l", {43, -52, 2}},
            {"gonion-r", {-44, -53, 1}},
            {"articulare-l", {43, -8, -12}},
            {"articulare-r", {-43, -8, -11}},
            {"vertex", {0, 95, -5}}};
}

}  // namespace

TEST_CASE("the Riolo atlas asset holds its figures and interpolates between ages", "[growth][atlas]") {
    const GrowthAtlas& a = riolo();
    CHECK(a.id == "riolo");
    CHECK(a.citation.find("Riolo ML") != std::string::npos);
    CHECK(a.distances.size() == 13);
    CHECK(a.angles.size() == 3);
    const auto find = [&](const std::string& code) -> const AtlasMeasure& {
        for (const AtlasMeasure& m : a.distances)
            if (m.code == code) return m;
        FAIL("no measure " << code);
        return a.distances.front();
    };
    // The README's example figures (male ME-N 106.7 / 123.3 / 136.8; the 2021 fix of ANS-N at 16).
    CHECK(atlasMean(find("ME-N"), Sex::Male, 6) == 106.7);
    CHECK(atlasMean(find("ME-N"), Sex::Male, 12) == 123.3);
    CHECK(atlasMean(find("ME-N"), Sex::Male, 16) == 136.8);
    CHECK(atlasMean(find("ANS-N"), Sex::Male, 16) == 59.7);
    CHECK(atlasMean(find("ME-N"), Sex::Male, 6.5) == Approx((106.7 + 110.7) / 2));
    CHECK(atlasMean(find("GO-PG"), Sex::Female, 12) == 76.6);
    CHECK_THROWS_WITH(atlasMean(find("ME-N"), Sex::Female, 18), Catch::Contains("ME-N") && Catch::Contains("18"));
    CHECK(a.landmark("GO")->bilateral);
    CHECK(a.landmark("GO")->name == "gonion");
}

TEST_CASE("Riolo targets reproduce the atlas distance ratios with the smallest displacement", "[growth][atlas]") {
    std::vector<std::string> names;
    std::vector<Vec3> x;
    for (const auto& [n, p] : childSkull()) {
        names.push_back(n);
        x.push_back(p);
    }
    for (Sex sex : {Sex::Male, Sex::Female}) {
        AtlasTargetOptions o;
        o.sex = sex;
        o.fromAge = 6;
        o.toAge = 12;
        const AtlasTargets t = atlasTargets(riolo(), names, x, o);
        CHECK(t.converged);
        CHECK(t.pairs.size() == 19);  // bilateral measures pair each side, CO-GO and S-GO same-side only
        for (const AtlasPair& p : t.pairs) {
            const AtlasMeasure* m = nullptr;
            for (const AtlasMeasure& d : riolo().distances)
                if (d.code == p.measure) m = &d;
            REQUIRE(m);
            const double ratio = atlasMean(*m, sex, 12) / atlasMean(*m, sex, 6);
            CHECK(p.ratio == Approx(ratio).epsilon(1e-12));
            CHECK(std::abs(p.achievedMm - p.measuredMm * ratio) < 1e-9);
            CHECK(p.ratio > 1.0);
        }
        CHECK_FALSE(t.driven.back());  // "vertex" is not an atlas landmark
        CHECK(t.positions.back() == x.back());
        // First-order optimality: y - x lies in the row space of the constraint Jacobian at y.
        Eigen::MatrixXd J =
            Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(t.pairs.size()), 3 * static_cast<Eigen::Index>(x.size()));
        Eigen::VectorXd d(3 * static_cast<Eigen::Index>(x.size()));
        for (std::size_t i = 0; i < x.size(); ++i)
            d.segment<3>(3 * static_cast<Eigen::Index>(i)) = t.positions[i] - x[i];
        for (std::size_t r = 0; r < t.pairs.size(); ++r) {
            const Vec3 u = (t.positions[t.pairs[r].a] - t.positions[t.pairs[r].b]).normalized();
            J.block<1, 3>(static_cast<Eigen::Index>(r), 3 * t.pairs[r].a) = u.transpose();
            J.block<1, 3>(static_cast<Eigen::Index>(r), 3 * t.pairs[r].b) = -u.transpose();
        }
        const Eigen::VectorXd lambda = J.transpose().colPivHouseholderQr().solve(d);
        CHECK((J.transpose() * lambda - d).norm() < 1e-7 * d.norm());
        CHECK(d.norm() > 5.0);
    }
}

TEST_CASE("atlas growth vectors: atlas landmarks, keyframes, and the similarity for the rest", "[growth][atlas]") {
    std::vector<GrowthLandmark> ls;
    std::vector<Vec3> x;
    for (const auto& [n, p] : childSkull()) {
        ls.push_back({n, 0, {{6.0, p}}, std::nullopt});
        x.push_back(p);
    }
    GrowthLandmark keyed{"bregma", 0, {{5.0, Vec3(0, 90, 20)}, {13.0, Vec3(0, 98, 22)}}, std::nullopt};
    ls.push_back(keyed);
    x.push_back(Vec3(0, 91, 20.25));
    AtlasTargetOptions o;
    o.fromAge = 6;
    o.toAge = 12;
    const AtlasGrowth g = atlasGrowthVectors(riolo(), ls, x, o);
    CHECK(g.sources[0] == GrowthSource::Atlas);
    CHECK(g.sources[ls.size() - 2] == GrowthSource::Similarity);  // "vertex": one keyframe only
    CHECK(g.sources.back() == GrowthSource::Keyframes);
    CHECK((g.deltas.back() - Vec3(0, 6, 1.5)).norm() < 1e-12);
    CHECK(g.similarityScale > 1.05);
    CHECK(g.similarityScale < 1.25);
    CHECK(g.deltas[ls.size() - 2].y() > 5.0);  // the crown rises as the skull grows about the face
}

TEST_CASE("atlas targets refuse landmarks the atlas cannot join and ages it does not cover", "[growth][atlas]") {
    const std::vector<std::string> names = {"nasion", "bregma", "lambda"};
    const std::vector<Vec3> x = {Vec3(0, 0, 60), Vec3(0, 90, 0), Vec3(0, 60, -80)};
    AtlasTargetOptions o;
    o.fromAge = 6;
    o.toAge = 12;
    CHECK_THROWS_WITH(atlasTargets(riolo(), names, x, o), Catch::Contains("no atlas distance joins"));
    // Three points in a line whose three distances grow by different ratios cannot be met exactly: a
    // least-squares compromise, reported as such.
    const std::vector<std::string> line = {"menton", "anterior-nasal-spine", "nasion"};
    const std::vector<Vec3> lx = {Vec3(0, -80, 50), Vec3(0, -20, 52), Vec3(0, 25, 53.5)};
    const AtlasTargets compromise = atlasTargets(riolo(), line, lx, o);
    CHECK_FALSE(compromise.converged);
    CHECK(compromise.maxResidualMm > 0.1);
    CHECK(compromise.maxResidualMm < 5.0);
    for (const Vec3& p : compromise.positions) CHECK(p.allFinite());
    const std::vector<std::string> pair = {"nasion", "sella"};
    const std::vector<Vec3> px = {Vec3(0, 0, 60), Vec3(0, 0, 0)};
    o.toAge = 20;
    CHECK_THROWS_WITH(atlasTargets(riolo(), pair, px, o), Catch::Contains("S-N") && Catch::Contains("16"));
    CHECK_THROWS_WITH(parseSex("boy", "--atlas"), Catch::Contains("--atlas"));
}
