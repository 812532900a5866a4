// Reference triangle networks (seed 000, Fig. 4): the shipped ones load, use only catalogue names, form one
// manifold disc, face outwards; bad files are rejected with the field named.
#include <catch2/catch.hpp>
#include <fstream>
#include <map>

#include "forensic/forensic_fixtures.h"
#include "forensic/reference_network.h"
#include "mesh/test_meshes.h"

using namespace likeness;
using namespace likeness::forensic;
using likeness::evaluation::FaceLandmark;

namespace {

std::vector<std::array<int, 3>> indexed(const ReferenceNetwork& net) {
    std::map<std::string, int> id;
    for (const std::string& n : net.names()) id.emplace(n, static_cast<int>(id.size()));
    std::vector<std::array<int, 3>> out;
    for (const auto& t : net.triangles) out.push_back({id.at(t[0]), id.at(t[1]), id.at(t[2])});
    return out;
}

std::string writeNetwork(const std::string& triangles) {
    const std::string path = mesh::test::tempPath("network.json");
    std::ofstream(path) << R"({"format": "likeness-landmark-network/1", "catalogue": "rhine", "triangles": )"
                        << triangles << "}";
    return path;
}

}  // namespace

TEST_CASE("The shipped networks cover their catalogues as one outward-facing manifold disc", "[network]") {
    const std::string assets = LIKENESS_ASSETS_DIR;
    const std::vector<std::pair<std::string, std::vector<FaceLandmark>>> cases{
        {"rhine", test::syntheticLandmarks()}, {"helmer", test::syntheticHelmerLandmarks()}};
    for (const auto& [name, landmarks] : cases) {
        INFO(name);
        const ReferenceNetwork net = loadReferenceNetwork(assets, name);
        const LandmarkCatalogue catalogue = loadLandmarkCatalogue(assets, name);
        CHECK(net.catalogue == name);
        CHECK_NOTHROW(checkNetworkNames(net, catalogue));
        // Every landmark of the catalogue is a corner.
        CHECK(net.names().size() == catalogue.landmarks().size());
        const NetworkTopology topo = networkTopology(indexed(net));
        CHECK(topo.nonManifoldEdges == 0);
        CHECK(topo.inconsistentEdges == 0);
        CHECK(topo.nonManifoldVertices == 0);
        CHECK(topo.components == 1);
        CHECK(topo.vertices - topo.edges + topo.triangles == 1);
        CHECK(topo.isOrientedPatch());
        // Outward on plausible positions (+X left, +Y up, +Z anterior): each normal points away from a
        // centre inside the braincase, and the mirrored triangles agree.
        std::map<std::string, Vec3> at;
        for (const FaceLandmark& l : landmarks) at[l.name] = l.position;
        REQUIRE(at.size() == catalogue.landmarks().size());
        const Vec3 centre(0, 20, -5);
        int outward = 0;
        for (const auto& t : net.triangles) {
            const Vec3 a = at.at(t[0]), b = at.at(t[1]), c = at.at(t[2]);
            const Vec3 normal = (b - a).cross(c - a).normalized();
            outward += normal.dot(((a + b + c) / 3.0 - centre).normalized()) > 0 ? 1 : 0;
        }
        CHECK(outward == static_cast<int>(net.triangles.size()));
    }
}

TEST_CASE("networkTopology spots flipped, non-manifold and split networks", "[network]") {
    // A square of two triangles, then one flipped, then a fin on its diagonal, then two squares at a vertex.
    CHECK(networkTopology({{0, 1, 2}, {0, 2, 3}}).isOrientedPatch());
    CHECK(networkTopology({{0, 1, 2}, {0, 3, 2}}).inconsistentEdges == 1);
    CHECK(networkTopology({{0, 1, 2}, {0, 2, 3}, {2, 0, 4}}).nonManifoldEdges == 1);
    const NetworkTopology bow = networkTopology({{0, 1, 2}, {0, 2, 3}, {0, 4, 5}, {0, 5, 6}});
    CHECK(bow.nonManifoldVertices == 1);
    CHECK_FALSE(bow.isOrientedPatch());
    CHECK(networkTopology({{0, 1, 2}, {3, 4, 5}}).components == 2);
}

TEST_CASE("Bad network files name the triangle", "[network]") {
    CHECK_THROWS_WITH(readReferenceNetwork(writeNetwork(R"([["nasion", "glabella"]])")),
                      Catch::Contains("triangles[0]: expected three landmark names"));
    CHECK_THROWS_WITH(readReferenceNetwork(writeNetwork(R"([["nasion", "glabella", "nasion"]])")),
                      Catch::Contains("triangles[0]: a landmark is repeated"));
    CHECK_THROWS_WITH(readReferenceNetwork(writeNetwork(
                          R"([["nasion", "glabella", "supraorbital-l"], ["glabella", "supraorbital-l", "nasion"]])")),
                      Catch::Contains("triangles[1]: the triangle is listed twice"));
    const ReferenceNetwork stray = readReferenceNetwork(writeNetwork(R"([["nasion", "glabella", "bregma"]])"));
    CHECK_THROWS_WITH(checkNetworkNames(stray, loadLandmarkCatalogue(LIKENESS_ASSETS_DIR, "rhine")),
                      Catch::Contains("not in catalogue 'rhine': bregma"));
    CHECK_THROWS_WITH(loadReferenceNetwork(LIKENESS_ASSETS_DIR, "manhein"),
                      Catch::Contains("no reference triangle network"));
}
