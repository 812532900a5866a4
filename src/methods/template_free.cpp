// Seed 000, "Computerized Three-Dimensional Craniofacial Reconstruction from Skulls Based on Landmarks",
// section IV (Skin Mesh Generation Module): IV.A–C, the subdivision of the reference network, the
// projection onto the skull and the blend, are methods/network_subdivision.h (shared with the extra dowels).
//   IV.D  the mesh: the paper triangulates the points by Delaunay; we use the regular subdivision of each
//         network triangle, whose vertices on a shared edge are shared, so the skin is one consistently
//         oriented surface over the network. Where d_max rejected points, the missing skull is filled
//         first: the signed projection distance along each point's axis is interpolated from the accepted
//         points around by a bi-Laplacian fill (smooth across the rim, exact for a quadratic bulge such as
//         a sphere's over a flat triangle), and eq. 3-12 then apply as everywhere else.
#include "methods/template_free.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "core/printf_string.h"
#include "core/stopwatch.h"
#include "mesh/remove_unreferenced_vertices.h"

namespace likeness::methods {

TemplateFreeReconstructor::TemplateFreeReconstructor(const forensic::SkullModel& skull,
                                                     std::vector<forensic::Dowel> dowels,
                                                     const forensic::ReferenceNetwork& network,
                                                     const TemplateFreeOptions& options)
    : dowels_(std::move(dowels)), options_(options) {
    Stopwatch clock;
    const int n = std::max(options.levelOfDetail, 1);
    const double dMax = options.maxProjectionMm;
    const double dOut = std::max(dMax, options.maxOutwardMm);  // the limit for bone outside the network

    // The network over the dowels present.
    std::map<std::string, int> byName;
    for (std::size_t i = 0; i < dowels_.size(); ++i)
        if (!dowels_[i].name.empty()) byName.try_emplace(dowels_[i].name, static_cast<int>(i));
    for (const auto& t : network.triangles) {
        std::array<int, 3> idx{};
        bool present = true;
        for (int k = 0; k < 3; ++k) {
            auto it = byName.find(t[k]);
            if (it == byName.end()) {
                present = false;
                std::vector<std::string>& missing = report_.missingLandmarks;
                if (std::find(missing.begin(), missing.end(), t[k]) == missing.end()) missing.push_back(t[k]);
            } else
                idx[k] = it->second;
        }
        if (present)
            triangles_.push_back(idx);
        else
            report_.droppedTriangles.push_back(t[0] + ", " + t[1] + ", " + t[2]);
    }
    if (triangles_.empty())
        throw Error(network.file + ": no triangle of the network has all three landmarks among the dowels");
    // IV.A: the network subdivided (turned round when it faces into the skull, as a mirrored scan's does).
    const NetworkSubdivision net(dowels_, triangles_, n);
    triangles_ = net.triangles();
    report_.flippedNetwork = net.flipped();
    report_.networkTriangles = static_cast<int>(triangles_.size());
    report_.landmarks = net.landmarkCount();
    report_.edgePoints = net.edgePointCount();
    report_.interiorPoints = net.interiorPointCount();
    const std::vector<NetworkPoint>& subdivision = net.points();
    const std::size_t first = static_cast<std::size_t>(report_.landmarks);
    for (std::size_t i = 0; i < subdivision.size(); ++i) {
        const NetworkPoint& s = subdivision[i];
        Point p;
        p.reference = s.reference;
        p.from = s.from;
        p.weights = s.weights;
        if (i < first) {  // a landmark: on the skull already
            p.skull = s.reference;
            p.normal = dowels_[s.from[0]].direction;
            p.accepted = true;
        }
        points_.push_back(p);
    }

    // IV.B: projection of the intermediate points, d < d_max.
    const std::vector<NetworkHit> hits = projectNetworkPoints(skull, subdivision, first, dMax, dOut);
    std::vector<double> along(points_.size(), 0.0);  // signed skull distance along the axis
    for (std::size_t i = first; i < points_.size(); ++i) {
        if (!hits[i].accepted) {
            ++report_.rejected;
            continue;
        }
        Point& p = points_[i];
        ++report_.projected;
        report_.maxAcceptedMm = std::max(report_.maxAcceptedMm, (hits[i].point - p.reference).norm());
        p.accepted = true;
        p.skull = hits[i].point;
        along[i] = hits[i].along;
    }
    // IV.D: the faces of each triangle's regular subdivision, wound like the triangle.
    faces_ = net.faces();
    neighbours_.assign(points_.size(), {});
    for (const auto& f : faces_)
        for (int e = 0; e < 3; ++e) {
            const int a = f[e], b = f[(e + 1) % 3];
            if (std::find(neighbours_[a].begin(), neighbours_[a].end(), b) == neighbours_[a].end()) {
                neighbours_[a].push_back(b);
                neighbours_[b].push_back(a);
            }
        }
    // Holes: groups of rejected points connected along subdivision edges.
    std::vector<char> seen(points_.size(), 0);
    for (std::size_t i = 0; i < points_.size(); ++i) {
        if (points_[i].accepted || seen[i]) continue;
        ++report_.holes;
        std::vector<int> stack{static_cast<int>(i)};
        seen[i] = 1;
        while (!stack.empty()) {
            const int v = stack.back();
            stack.pop_back();
            for (int w : neighbours_[v])
                if (!points_[w].accepted && !seen[w]) {
                    seen[w] = 1;
                    stack.push_back(w);
                }
        }
    }
    if (options_.fillHoles && report_.rejected > 0) {
        fillSkull(along);
        for (std::size_t i = first; i < points_.size(); ++i)
            if (!points_[i].accepted) points_[i].skull = points_[i].reference + along[i] * subdivision[i].axis;
        report_.filled = report_.rejected;
    }
    // IV.C: the weights at the (projected or filled) skull point, then the normal (eq. 5, 10).
    for (std::size_t i = first; i < points_.size(); ++i) {
        Point& p = points_[i];
        const Vec3& at = p.accepted || options_.fillHoles ? p.skull : p.reference;
        p.weights = blendWeights(subdivision[i], at, dowels_);
        p.normal = blendedDirection(subdivision[i], p.weights, dowels_);
    }
    report_.setupMs = clock.elapsedMs();
}

void TemplateFreeReconstructor::fillSkull(std::vector<double>& along) const {
    // Bi-Laplacian fill: (L² x)_r = 0 at every rejected point r, with L the uniform graph Laplacian of the
    // subdivision and the accepted values fixed. Every hole touches accepted points (its triangle's corners at
    // least), so the rejected block of L² = LᵀL is positive definite.
    const int count = static_cast<int>(points_.size());
    std::vector<Eigen::Triplet<double>> entries;
    for (int i = 0; i < count; ++i) {
        entries.emplace_back(i, i, static_cast<double>(neighbours_[i].size()));
        for (int j : neighbours_[i]) entries.emplace_back(i, j, -1.0);
    }
    Eigen::SparseMatrix<double> L(count, count);
    L.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SparseMatrix<double> L2 = L * L;
    std::vector<int> unknown(points_.size(), -1);
    int unknowns = 0;
    for (int i = 0; i < count; ++i)
        if (!points_[i].accepted) unknown[i] = unknowns++;
    std::vector<Eigen::Triplet<double>> block;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(unknowns);
    for (int col = 0; col < L2.outerSize(); ++col)
        for (Eigen::SparseMatrix<double>::InnerIterator it(L2, col); it; ++it) {
            const int r = unknown[it.row()];
            if (r < 0) continue;
            if (unknown[col] >= 0)
                block.emplace_back(r, unknown[col], it.value());
            else
                rhs[r] -= it.value() * along[col];
        }
    Eigen::SparseMatrix<double> A(unknowns, unknowns);
    A.setFromTriplets(block.begin(), block.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    const Eigen::VectorXd x = solver.solve(rhs);
    for (int i = 0; i < count; ++i)
        if (unknown[i] >= 0) along[i] = x[unknown[i]];
}

TemplateFreeVariant TemplateFreeReconstructor::reconstruct(const std::vector<double>& depths) const {
    Stopwatch clock;
    TemplateFreeVariant out;
    mesh::TriangleMesh& m = out.mesh;
    m.positions.resize(points_.size());
    // Eq. 3 with eq. 4 / 9: skin = skull point + normal × blended depth.
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const Point& p = points_[i];
        double depth = 0;
        for (int k = 0; k < 3; ++k) depth += p.weights[k] * depths[p.from[k]];
        m.positions[i] = p.skull + depth * p.normal;
    }
    for (std::size_t i = 0; i < dowels_.size(); ++i)
        out.tips.push_back(dowels_[i].position + depths[i] * dowels_[i].direction);
    m.faces = faces_;
    if (!options_.fillHoles && report_.rejected > 0) {
        std::erase_if(m.faces, [&](const Eigen::Vector3i& f) {
            return !points_[f[0]].accepted || !points_[f[1]].accepted || !points_[f[2]].accepted;
        });
        mesh::removeUnreferencedVertices(m);
    }
    m.computeVertexNormals();
    out.ms = clock.elapsedMs();
    return out;
}

TemplateFreeVariant reconstructTemplateFree(const forensic::SkullModel& skull,
                                            const std::vector<forensic::Dowel>& dowels,
                                            const forensic::ReferenceNetwork& network,
                                            const TemplateFreeOptions& options, TemplateFreeReport* report) {
    std::vector<double> depths;
    for (const forensic::Dowel& d : dowels) {
        if (!d.depthMm) throw Error("template-free reconstruction: dowel '" + d.name + "' has no depth");
        depths.push_back(*d.depthMm);
    }
    const TemplateFreeReconstructor recon(skull, dowels, network, options);
    if (report) *report = recon.report();
    return recon.reconstruct(depths);
}

// ===== ReconstructionMethod =====

MethodFace TemplateFreeReconstructor::face(const std::vector<double>& depths) {
    if (depths.size() != dowels_.size())
        throw Error("template-free: " + std::to_string(depths.size()) + " depths for " +
                    std::to_string(dowels_.size()) + " dowels");
    TemplateFreeVariant v = reconstruct(depths);
    MethodFace f;
    f.depths = depths;
    f.ms = v.ms;
    f.figures = {{"reconstruct_ms", v.ms}};
    f.tips = std::move(v.tips);
    f.mesh = std::move(v.mesh);
    return f;
}

Json TemplateFreeReconstructor::setupReport() const {
    const TemplateFreeReport& r = report_;
    return {{"level_of_detail", options_.levelOfDetail},
            {"d_max_mm", options_.maxProjectionMm},
            {"d_max_out_mm", std::max(options_.maxProjectionMm, options_.maxOutwardMm)},
            {"fill_holes", options_.fillHoles},
            {"network_triangles", r.networkTriangles},
            {"dropped_triangles", r.droppedTriangles},
            {"missing_landmarks", r.missingLandmarks},
            {"flipped_network", r.flippedNetwork},
            {"landmarks", r.landmarks},
            {"edge_points", r.edgePoints},
            {"interior_points", r.interiorPoints},
            {"projected", r.projected},
            {"rejected_d_max", r.rejected},
            {"holes", r.holes},
            {"filled", r.filled},
            {"max_accepted_mm", r.maxAcceptedMm}};
}

std::string TemplateFreeReconstructor::setupSummary() const {
    const TemplateFreeReport& r = report_;
    std::string line = printfString(
        "reconstruct (template-free): %d network triangles (%zu dropped), LOD %d: %d edge + %d interior points, "
        "%d projected, %d rejected by d_max %.1f mm (%d holes, %d filled); set-up %.1f ms",
        r.networkTriangles, r.droppedTriangles.size(), options_.levelOfDetail, r.edgePoints, r.interiorPoints,
        r.projected, r.rejected, options_.maxProjectionMm, r.holes, r.filled, r.setupMs);
    if (!r.missingLandmarks.empty()) {
        std::string names;
        for (const std::string& n : r.missingLandmarks) names += (names.empty() ? "" : ", ") + n;
        line += "\n  left out: the network triangles at " + names + " (no dowel there); the face ends at their edge";
    }
    return line;
}

std::string TemplateFreeReconstructor::faceSummary(const MethodFace& face) const {
    return printfString("%zu faces, %.1f ms", face.mesh.faceCount(), face.ms);
}

}  // namespace likeness::methods
