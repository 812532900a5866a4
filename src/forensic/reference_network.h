#pragma once
// The reference triangle network of seed 000 (section IV.A, Fig. 4): triangles over named landmarks,
// triangulated by hand for shape and distribution, that the template-free method subdivides. Stored as
// JSON in assets/networks/<catalogue>.json:
//   {"format": "likeness-landmark-network/1", "catalogue": "rhine", "note": "...",
//    "triangles": [["supraglabella", "frontal-eminence-r", "frontal-eminence-l"], ...]}
// Triangles run counter-clockwise seen from outside the head.

#include <array>
#include <string>
#include <vector>

#include "forensic/landmark_catalogue.h"

namespace likeness::forensic {

struct ReferenceNetwork {
    std::string catalogue;  // the catalogue its names come from
    std::string note;       // how it was made
    std::vector<std::array<std::string, 3>> triangles;
    std::string file;  // where it was read from (for messages)

    // The distinct landmark names, in order of first use.
    std::vector<std::string> names() const;
};

// How a network hangs together, from its triangles alone.
struct NetworkTopology {
    int vertices = 0, edges = 0, triangles = 0;
    int boundaryEdges = 0;
    int nonManifoldEdges = 0;     // edges of three or more triangles
    int inconsistentEdges = 0;    // edges two triangles run the same way (orientation flipped)
    int nonManifoldVertices = 0;  // vertices whose triangles form more than one fan
    int components = 0;           // connected through shared vertices

    // A single consistently oriented manifold patch (a disc: V - E + F = 1) or closed surface.
    bool isOrientedPatch() const;
};

// Reads a network file. Throws Error "<path>: triangles[i]: ..." for a missing field, a wrong format, a
// triangle that is not three distinct names, or a repeated triangle.
ReferenceNetwork readReferenceNetwork(const std::string& path);

// `<assets>/networks/<catalogue>.json`, the catalogue's network file; throws Error naming the path when there
// is none.
std::string referenceNetworkFile(const std::string& assets, const std::string& catalogue);

// Loads `<assets>/networks/<catalogue>.json`; throws Error naming the path when there is none.
ReferenceNetwork loadReferenceNetwork(const std::string& assets, const std::string& catalogue);

// Counts edges, boundary, orientation and fans of `triangles` (index triples). O(F log F).
NetworkTopology networkTopology(const std::vector<std::array<int, 3>>& triangles);

// Throws Error naming the network's file and the names that `catalogue` does not list.
void checkNetworkNames(const ReferenceNetwork& network, const LandmarkCatalogue& catalogue);

}  // namespace likeness::forensic
