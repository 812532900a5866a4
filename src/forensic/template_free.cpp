// Seed 000, "Computerized Three-Dimensional Craniofacial Reconstruction from Skulls Based on Landmarks",
// section IV (Skin Mesh Generation Module):
//   IV.A  intermediate points: each edge of the reference network cut into LOD equal segments, each
//         triangle subdivided regularly, n = sum_{i=1}^{LOD-2} i interior points (eq. 1). The paper also
//         calls LOD "the number of evaluation points on one edge minus two", one more than eq. 1 gives;
//         we follow the equation.
//   IV.B  projection: an interior point along its triangle's normal, an edge point along p = n1 + n2, the
//         sum of the normals of the triangles sharing the edge (eq. 2; a boundary edge has one); the point is
//         kept only when d < d_max. Both directions along the line are tried: the ray starts d_max outside
//         the point and runs 2 d_max inwards, and its first hit is taken, so the outer bone surface wins
//         over the inner table or the far wall of a sinus when both lie within d_max.
//   IV.C  skin point p' = p_i + n_i l_i (eq. 3); inside a triangle l_i and n_i are blended from its three
//         landmarks by areas (eq. 4–8), on an edge from its two landmarks by distances (eq. 9–12). The
//         areas and distances are measured in the triangle's plane and along the edge: the projection is
//         perpendicular to both, so the weights are the point's place in the subdivision and sum to 1.
//   IV.D  the mesh: the paper triangulates the points by Delaunay; we use the regular subdivision of each
//         network triangle, whose vertices on a shared edge are shared, so the skin is one consistently
//         oriented surface over the network. Where d_max rejected points, the missing skull is filled
//         first: the signed projection distance along each point's axis is interpolated from the accepted
//         points around by a bi-Laplacian fill (smooth across the rim, exact for a quadratic bulge such as
//         a sphere's over a flat triangle), and eq. 3-12 then apply as everywhere else.
#include "forensic/template_free.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "core/stopwatch.h"
#include "mesh/remove_unreferenced_vertices.h"

namespace likeness::forensic {
namespace {

// The triangle (p1, p2, p3)'s area vector: half the cross product.
Vec3 areaVector(const Vec3& p1, const Vec3& p2, const Vec3& p3) {
    return 0.5 * (p2 - p1).cross(p3 - p1);
}

}  // namespace

std::array<double, 3> areaWeights(const Vec3& p, const Vec3& p1, const Vec3& p2, const Vec3& p3) {
    const Vec3 whole = areaVector(p1, p2, p3);
    const double area2 = whole.squaredNorm();
    // Signed areas in the plane: the component of each sub-triangle's area vector along the whole's.
    const double u = areaVector(p, p2, p3).dot(whole) / area2;  // eq. 6
    const double v = areaVector(p1, p, p3).dot(whole) / area2;  // eq. 7
    const double w = areaVector(p1, p2, p).dot(whole) / area2;  // eq. 8
    return {u, v, w};
}

std::array<double, 2> distanceWeights(const Vec3& p, const Vec3& p1, const Vec3& p2) {
    const Vec3 e = p2 - p1;
    const double t = (p - p1).dot(e) / e.squaredNorm();  // distance(p1, p') / distance(p1, p2) along the edge
    return {1.0 - t, t};                                 // eq. 11, 12
}

TemplateFreeReconstructor::TemplateFreeReconstructor(const SkullModel& skull, std::vector<Dowel> dowels,
                                                     const ReferenceNetwork& network,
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
            if (it == byName.end())
                present = false;
            else
                idx[k] = it->second;
        }
        if (present)
            triangles_.push_back(idx);
        else
            report_.droppedTriangles.push_back(t[0] + ", " + t[1] + ", " + t[2]);
    }
    if (triangles_.empty())
        throw Error(network.file + ": no triangle of the network has all three landmarks among the dowels");
    auto base = [&](int d) -> const Vec3& { return dowels_[d].position; };
    // The network should face out of the skull, like the dowels; a mirrored scan turns it round.
    double facing = 0;
    for (const auto& t : triangles_)
        facing += areaVector(base(t[0]), base(t[1]), base(t[2]))
                      .dot(dowels_[t[0]].direction + dowels_[t[1]].direction + dowels_[t[2]].direction);
    if (facing < 0) {
        report_.flippedNetwork = true;
        for (auto& t : triangles_) std::swap(t[1], t[2]);
    }
    report_.networkTriangles = static_cast<int>(triangles_.size());

    std::vector<Vec3> normals;
    for (const auto& t : triangles_) {
        const Vec3 a = areaVector(base(t[0]), base(t[1]), base(t[2]));
        normals.push_back(a.norm() > 0 ? Vec3(a.normalized()) : Vec3::Zero());
    }

    // Vertices: the landmarks, then LOD - 1 points per edge (from the lower dowel index to the higher),
    // then each triangle's interior points.
    std::map<int, int> landmarkVertex;
    for (const auto& t : triangles_)
        for (int d : t) landmarkVertex.try_emplace(d, 0);
    for (auto& [d, v] : landmarkVertex) {
        v = static_cast<int>(points_.size());
        Point p;
        p.reference = p.skull = base(d);
        p.normal = dowels_[d].direction;
        p.accepted = true;
        p.from = {d, d, d};
        p.weights = {1.0, 0.0, 0.0};
        points_.push_back(p);
    }
    report_.landmarks = static_cast<int>(points_.size());
    std::map<std::pair<int, int>, Vec3> edgeAxis;  // eq. 2: sum of the normals of the triangles on the edge
    for (std::size_t k = 0; k < triangles_.size(); ++k)
        for (int e = 0; e < 3; ++e) {
            const int a = triangles_[k][e], b = triangles_[k][(e + 1) % 3];
            edgeAxis.try_emplace({std::min(a, b), std::max(a, b)}, Vec3::Zero()).first->second += normals[k];
        }
    std::map<std::pair<int, int>, int> edgeFirst;  // first vertex of the edge's intermediate points
    std::vector<Vec3> axes(points_.size(), Vec3::Zero());
    for (const auto& [edge, axis] : edgeAxis) {
        edgeFirst[edge] = static_cast<int>(points_.size());
        for (int i = 1; i < n; ++i) {
            const double s = double(i) / n;
            Point p;
            p.reference = (1 - s) * base(edge.first) + s * base(edge.second);
            p.from = {edge.first, edge.second, edge.first};
            p.weights = {1 - s, s, 0.0};  // kept where the edge is degenerate
            points_.push_back(p);
            axes.push_back(axis.norm() > 0 ? Vec3(axis.normalized()) : Vec3::Zero());
        }
    }
    report_.edgePoints = static_cast<int>(points_.size()) - report_.landmarks;

    // vertexOf(k, a, b): the vertex at barycentric ((n - a - b), a, b) / n of triangle k.
    std::vector<int> interiorFirst;
    auto edgeVertex = [&](int from, int to, int step) {  // step-th of n along from -> to, 0 < step < n
        const int lo = std::min(from, to), hi = std::max(from, to);
        return edgeFirst.at({lo, hi}) + (from == lo ? step : n - step) - 1;
    };
    auto vertexOf = [&](std::size_t k, int a, int b) {
        const auto& t = triangles_[k];
        if (a == 0 && b == 0) return landmarkVertex.at(t[0]);
        if (a == n) return landmarkVertex.at(t[1]);
        if (b == n) return landmarkVertex.at(t[2]);
        if (b == 0) return edgeVertex(t[0], t[1], a);
        if (a == 0) return edgeVertex(t[0], t[2], b);
        if (a + b == n) return edgeVertex(t[1], t[2], b);
        // Interior (a, b) with a, b >= 1, a + b <= n - 1, numbered row by row.
        int offset = 0;
        for (int r = 1; r < a; ++r) offset += n - 1 - r;
        return interiorFirst[k] + offset + (b - 1);
    };
    for (std::size_t k = 0; k < triangles_.size(); ++k) {
        const auto& t = triangles_[k];
        interiorFirst.push_back(static_cast<int>(points_.size()));
        for (int a = 1; a < n; ++a)
            for (int b = 1; a + b < n; ++b) {
                Point p;
                p.reference = (double(n - a - b) * base(t[0]) + double(a) * base(t[1]) + double(b) * base(t[2])) / n;
                p.from = t;
                p.weights = {double(n - a - b) / n, double(a) / n, double(b) / n};  // kept where degenerate
                points_.push_back(p);
                axes.push_back(normals[k]);
            }
    }
    report_.interiorPoints = static_cast<int>(points_.size()) - report_.landmarks - report_.edgePoints;

    // IV.B: projection of the intermediate points, d < d_max.
    const std::size_t first = static_cast<std::size_t>(report_.landmarks);
    std::vector<raycast::Ray> rays;
    std::vector<std::size_t> cast;  // the point of each ray (a degenerate triangle's points have no axis)
    for (std::size_t i = first; i < points_.size(); ++i) {
        if (axes[i].squaredNorm() == 0 || !(dMax > 0)) continue;
        raycast::Ray ray;
        ray.origin = points_[i].reference + dOut * axes[i];
        ray.direction = -axes[i];
        ray.tFar = dOut + dMax;
        rays.push_back(ray);
        cast.push_back(i);
    }
    std::vector<raycast::Hit> hits(points_.size());
    const std::vector<raycast::Hit> found = skull.scene().intersect(rays);
    for (std::size_t r = 0; r < cast.size(); ++r) hits[cast[r]] = found[r];
    const std::size_t firstInterior = first + static_cast<std::size_t>(report_.edgePoints);
    std::vector<double> along(points_.size(), 0.0);  // signed skull distance along the axis
    for (std::size_t i = first; i < points_.size(); ++i) {
        Point& p = points_[i];
        const raycast::Hit& h = hits[i];
        const double d = h.hit ? (h.point - p.reference).norm() : dMax;
        const bool outside = h.hit && (h.point - p.reference).dot(axes[i]) > 0;
        if (!h.hit || !(d < (outside ? dOut : dMax))) {
            ++report_.rejected;
            continue;
        }
        ++report_.projected;
        report_.maxAcceptedMm = std::max(report_.maxAcceptedMm, d);
        p.accepted = true;
        p.skull = h.point;
        along[i] = (h.point - p.reference).dot(axes[i]);
    }
    // IV.D: the faces of each triangle's regular subdivision, wound like the triangle.
    for (std::size_t k = 0; k < triangles_.size(); ++k)
        for (int a = 0; a < n; ++a)
            for (int b = 0; a + b < n; ++b) {
                faces_.emplace_back(vertexOf(k, a, b), vertexOf(k, a + 1, b), vertexOf(k, a, b + 1));
                if (a + b + 2 <= n)
                    faces_.emplace_back(vertexOf(k, a + 1, b), vertexOf(k, a + 1, b + 1), vertexOf(k, a, b + 1));
            }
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
            if (!points_[i].accepted) points_[i].skull = points_[i].reference + along[i] * axes[i];
        report_.filled = report_.rejected;
    }
    // IV.C: the weights at the (projected or filled) skull point, then the normal (eq. 5, 10).
    for (std::size_t i = first; i < points_.size(); ++i) {
        Point& p = points_[i];
        const Vec3& at = p.accepted || options_.fillHoles ? p.skull : p.reference;
        // Two landmarks on one spot make the edge or triangle degenerate: the subdivision's own weights stay.
        const Vec3 &p1 = base(p.from[0]), &p2 = base(p.from[1]), &p3 = base(p.from[2]);
        if (i < firstInterior) {
            if ((p2 - p1).squaredNorm() > 1e-12) {
                const auto w = distanceWeights(at, p1, p2);
                p.weights = {w[0], w[1], 0.0};
            }
        } else if (areaVector(p1, p2, p3).squaredNorm() >
                   1e-12 * std::pow((p2 - p1).squaredNorm() + (p3 - p1).squaredNorm(), 2)) {
            p.weights = areaWeights(at, p1, p2, p3);
        }
        Vec3 normal = Vec3::Zero();
        for (int k = 0; k < 3; ++k) normal += p.weights[k] * dowels_[p.from[k]].direction;
        p.normal = normal.norm() > 0 ? Vec3(normal.normalized()) : axes[i];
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

TemplateFreeVariant reconstructTemplateFree(const SkullModel& skull, const std::vector<Dowel>& dowels,
                                            const ReferenceNetwork& network, const TemplateFreeOptions& options,
                                            TemplateFreeReport* report) {
    std::vector<double> depths;
    for (const Dowel& d : dowels) {
        if (!d.depthMm) throw Error("template-free reconstruction: dowel '" + d.name + "' has no depth");
        depths.push_back(*d.depthMm);
    }
    const TemplateFreeReconstructor recon(skull, dowels, network, options);
    if (report) *report = recon.report();
    return recon.reconstruct(depths);
}

}  // namespace likeness::forensic
