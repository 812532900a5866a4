#include "forensic/reference_network.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "core/error.h"
#include "core/json_file.h"
#include "mesh/connected_components.h"
#include "mesh/mesh_topology.h"

namespace likeness::forensic {
namespace {

constexpr const char* kFormat = "likeness-landmark-network/1";

}  // namespace

std::vector<std::string> ReferenceNetwork::names() const {
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (const auto& t : triangles)
        for (const std::string& n : t)
            if (seen.insert(n).second) out.push_back(n);
    return out;
}

bool NetworkTopology::isOrientedPatch() const {
    const int euler = vertices - edges + triangles;
    return triangles > 0 && nonManifoldEdges == 0 && inconsistentEdges == 0 && nonManifoldVertices == 0 &&
           components == 1 && euler == (boundaryEdges > 0 ? 1 : 2);
}

ReferenceNetwork readReferenceNetwork(const std::string& path) {
    const Json doc = readJsonFile(path);
    requireFormat(doc, kFormat, path);
    ReferenceNetwork net;
    net.file = path;
    const Json& catalogue = requireField(doc, "catalogue", path);
    if (!catalogue.is_string() || catalogue.get<std::string>().empty())
        throw Error(path + ": 'catalogue' must be a non-empty string");
    net.catalogue = catalogue.get<std::string>();
    if (doc.contains("note") && doc["note"].is_string()) net.note = doc["note"].get<std::string>();
    const Json& list = requireField(doc, "triangles", path);
    if (!list.is_array() || list.empty()) throw Error(path + ": 'triangles' must be a non-empty array");
    std::set<std::array<std::string, 3>> seen;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string at = path + ": triangles[" + std::to_string(i) + "]";
        const Json& t = list[i];
        if (!t.is_array() || t.size() != 3) throw Error(at + ": expected three landmark names");
        std::array<std::string, 3> tri;
        for (int k = 0; k < 3; ++k) {
            if (!t[k].is_string() || t[k].get<std::string>().empty())
                throw Error(at + ": expected three landmark names");
            tri[k] = t[k].get<std::string>();
        }
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
            throw Error(at + ": a landmark is repeated in the triangle");
        std::array<std::string, 3> key = tri;
        std::sort(key.begin(), key.end());
        if (!seen.insert(key).second) throw Error(at + ": the triangle is listed twice");
        net.triangles.push_back(tri);
    }
    return net;
}

std::string referenceNetworkFile(const std::string& assets, const std::string& catalogue) {
    const std::string path = assets + "/networks/" + catalogue + ".json";
    if (!std::filesystem::exists(path))
        throw Error(path + ": no reference triangle network for catalogue '" + catalogue + "'");
    return path;
}

ReferenceNetwork loadReferenceNetwork(const std::string& assets, const std::string& catalogue) {
    return readReferenceNetwork(referenceNetworkFile(assets, catalogue));
}

NetworkTopology networkTopology(const std::vector<std::array<int, 3>>& triangles) {
    NetworkTopology topo;
    mesh::TriangleMesh m;
    int maxIndex = -1;
    for (const auto& t : triangles) {
        m.faces.emplace_back(t[0], t[1], t[2]);
        maxIndex = std::max({maxIndex, t[0], t[1], t[2]});
    }
    m.positions.assign(static_cast<std::size_t>(maxIndex + 1), Vec3::Zero());
    const mesh::EdgeCounts counts = mesh::countEdges(m);
    topo.edges = static_cast<int>(counts.edges);
    topo.triangles = static_cast<int>(triangles.size());
    topo.boundaryEdges = static_cast<int>(counts.boundaryEdges);
    topo.nonManifoldEdges = static_cast<int>(counts.nonManifoldEdges);
    topo.inconsistentEdges = static_cast<int>(counts.inconsistentEdges);
    topo.components = triangles.empty() ? 0 : static_cast<int>(mesh::connectedComponents(m).sizes.size());
    // Fans: the triangles around a vertex, joined where they share an edge out of it; one fan each.
    std::map<int, std::vector<std::array<int, 2>>> around;  // vertex -> the (other, other) pairs of its triangles
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) around[t[k]].push_back({t[(k + 1) % 3], t[(k + 2) % 3]});
    topo.vertices = static_cast<int>(around.size());
    for (const auto& [v, pairs] : around) {
        std::vector<char> reached(pairs.size(), 0);
        std::vector<std::size_t> stack{0};
        reached[0] = 1;
        while (!stack.empty()) {
            const auto& p = pairs[stack.back()];
            stack.pop_back();
            for (std::size_t j = 0; j < pairs.size(); ++j)
                if (!reached[j] &&
                    (pairs[j][0] == p[0] || pairs[j][0] == p[1] || pairs[j][1] == p[0] || pairs[j][1] == p[1])) {
                    reached[j] = 1;
                    stack.push_back(j);
                }
        }
        if (std::find(reached.begin(), reached.end(), 0) != reached.end()) ++topo.nonManifoldVertices;
    }
    return topo;
}

void checkNetworkNames(const ReferenceNetwork& network, const LandmarkCatalogue& catalogue) {
    std::string unknown;
    for (const std::string& n : network.names())
        if (!catalogue.find(n)) unknown += (unknown.empty() ? "" : ", ") + n;
    if (!unknown.empty())
        throw Error(network.file + ": landmarks not in catalogue '" + catalogue.name() + "': " + unknown);
}

}  // namespace likeness::forensic
