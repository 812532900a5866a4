#pragma once
// The template-free reconstruction of seed 000 (section IV): no facial template, only the skull, its
// landmark dowels and a reference triangle network over them. Every network triangle is subdivided
// regularly; each new point is projected onto the skull (interior points along the triangle normal, edge
// points along the sum of the two triangles' normals) and kept when the skull lies within d_max; its
// depth and normal are interpolated from the landmarks, and skin = skull point + normal × depth. The
// subdivision's connectivity makes the skin mesh; rejected points (orbits, nasal aperture, gaps in the
// bone) are filled smoothly from their neighbours.

#include <array>
#include <string>
#include <vector>

#include "forensic/dowel.h"
#include "forensic/reference_network.h"
#include "forensic/skull_model.h"
#include "mesh/triangle_mesh.h"
#include "methods/network_subdivision.h"
#include "methods/reconstruction_method.h"

namespace likeness::methods {

struct TemplateFreeOptions {
    // Level of detail: each network edge is cut into this many equal segments, so a triangle gets
    // sum_{i=1}^{LOD-2} i interior points (eq. 1) and LOD - 1 points on each edge. >= 1.
    int levelOfDetail = 16;
    // d_max, mm: a point whose skull projection lies this far or farther is rejected (seed 000 IV.B).
    double maxProjectionMm = 10.0;
    // Bone outside the network (a long chord cutting under the vault) is accepted up to this distance
    // instead; 0 (the paper): d_max both ways. Bone behind the network (orbit floors) always obeys d_max.
    double maxOutwardMm = 0.0;
    // Rejected points get a skull point from their neighbours (bi-Laplacian fill of the projection distance),
    // then skin as everywhere; off: they are left out with their triangles, leaving holes.
    bool fillHoles = true;
};

// What the set-up did; the same for every depth set.
struct TemplateFreeReport {
    int networkTriangles = 0;                   // triangles used
    std::vector<std::string> droppedTriangles;  // "a, b, c" for triangles naming a landmark without a dowel
    std::vector<std::string> missingLandmarks;  // the network's landmarks without a dowel, in network order
    bool flippedNetwork = false;                // the network faced into the skull (a mirrored scan) and was turned
    int landmarks = 0;                          // network corners (dowels)
    int edgePoints = 0, interiorPoints = 0;     // intermediate points generated
    int projected = 0;                          // intermediate points accepted (d < d_max)
    int rejected = 0;                           // intermediate points rejected by d_max
    int holes = 0;                              // connected groups of rejected points
    int filled = 0;              // rejected points given a position by the fill (0 when fillHoles is off)
    double maxAcceptedMm = 0.0;  // the largest accepted projection distance
    double setupMs = 0.0;        // subdivision, projection and interpolation weights
};

// One depth set's skin.
struct TemplateFreeVariant {
    mesh::TriangleMesh mesh;  // skin, outward, with vertex normals
    std::vector<Vec3> tips;   // per dowel: base + depth × direction (the landmark vertices of `mesh`)
    double ms = 0.0;
};

// Set up once per skull, dowels and network; reconstruct() per depth set (depth is the only input that
// varies between variants, so projection and weights are reused).
class TemplateFreeReconstructor : public ReconstructionMethod {
  public:
    // `dowels`: bases on `skull`, directions set (placeDowels). Network names are matched to dowel names;
    // triangles naming a missing dowel are dropped (reported). Throws Error (naming network.file) when no
    // triangle remains. Cost: one ray per intermediate point.
    TemplateFreeReconstructor(const forensic::SkullModel& skull, std::vector<forensic::Dowel> dowels,
                              const forensic::ReferenceNetwork& network, const TemplateFreeOptions& options = {});

    // The skin for one depth per dowel (mm, same order as the dowels). Precondition: depths.size() == dowels.
    TemplateFreeVariant reconstruct(const std::vector<double>& depths) const;

    // ===== ReconstructionMethod =====
    Method method() const override { return Method::TemplateFree; }
    MethodFace face(const std::vector<double>& depths) override;
    // The options and report(): network triangles, points generated, projected, rejected and filled.
    Json setupReport() const override;
    std::string setupSummary() const override;
    double setupMs() const override { return report_.setupMs; }
    std::string faceSummary(const MethodFace& face) const override;

    const TemplateFreeReport& report() const { return report_; }
    const std::vector<forensic::Dowel>& dowels() const { return dowels_; }
    // The network as dowel-index triples, as used (after dropping and any flip).
    const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }

    // Per mesh vertex (before any rejected ones are left out): the skull point (projected, or filled where
    // rejected; the network point when not filled), interpolated unit normal, whether the projection was
    // accepted, its dowels and weights (eq. 4–8 or 9–12; unused corners weigh 0).
    struct Point {
        Vec3 reference = Vec3::Zero();  // on the network
        Vec3 skull = Vec3::Zero();
        Vec3 normal = Vec3::UnitZ();
        bool accepted = false;
        std::array<int, 3> from{};
        std::array<double, 3> weights{};
    };
    const std::vector<Point>& points() const { return points_; }

  private:
    // Fills the rejected points' signed projection distances from the accepted ones.
    void fillSkull(std::vector<double>& along) const;

    std::vector<forensic::Dowel> dowels_;
    TemplateFreeOptions options_;
    std::vector<std::array<int, 3>> triangles_;
    std::vector<Point> points_;
    std::vector<Eigen::Vector3i> faces_;
    std::vector<std::vector<int>> neighbours_;  // per vertex, along subdivision edges
    TemplateFreeReport report_;
};

// One-shot: the skin for the dowels' own depths (every dowel must have depthMm).
TemplateFreeVariant reconstructTemplateFree(const forensic::SkullModel& skull,
                                            const std::vector<forensic::Dowel>& dowels,
                                            const forensic::ReferenceNetwork& network,
                                            const TemplateFreeOptions& options = {},
                                            TemplateFreeReport* report = nullptr);

}  // namespace likeness::methods
