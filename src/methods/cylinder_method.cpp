// Seed 001 (Linköping thesis), section 15.3, "Perform Mesh Calculations": a cylinder mesh placed around the
// skull (Fig. 15.4), more rows and columns over the eyes, mouth and chin than at the back, the rows spread
// evenly between chosen heights, the rows below the skull forming the neck (Fig. 15.5); each vertex projected
// along a straight line towards the origin of its cylinder segment (the axis point at its height) onto the
// skull; then moved by
//   direction = || Σ_{i=1..N} dir_i / dist_i² ||,    distance = Σ len_i / dist_i²  /  Σ 1 / dist_i²
// (inverse_square_interpolation.cpp) over the contributing dowels: a vertex on the right takes the midline
// and right dowels, one on the left the midline and left dowels.
// Section 15.2, "Cover Holes in the Skull": where a ray meets no bone (temples, cheeks) the thesis lets the
// user outline the opening and covers it with a surface. Here every miss, and every vertex inside a user
// outline, takes its distance from the projection target from a discrete harmonic fill over the grid
// (edge weights 1 / length²), the hits being fixed: a membrane over the opening spanned by its rim.
// Beyond the thesis: the top is a hemisphere of rings projecting towards one axis point, so the crown is
// closed; directions are by default interpolated in each point's cylindrical frame (see the header).
#include "methods/cylinder_method.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <string_view>

#include "core/error.h"
#include "core/printf_string.h"
#include "core/stopwatch.h"
#include "mesh/remove_unreferenced_vertices.h"
#include "mesh/vertex_normals.h"
#include "methods/inverse_square_interpolation.h"
#include "raycast/ray_scene.h"

namespace likeness::methods {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool hasSuffix(std::string_view s, std::string_view suffix) {
    return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::string_view baseName(std::string_view name) {
    return hasSuffix(name, "-l") || hasSuffix(name, "-r") ? name.substr(0, name.size() - 2) : name;
}

// Even-odd test of (θ, h) against a polygon in (θ, h), also at θ ± 2π (an outline may cross the back).
bool insideOutline(const std::vector<Vec2>& polygon, double theta, double h) {
    for (double shift : {0.0, 2 * kPi, -2 * kPi}) {
        const Vec2 q(theta + shift, h);
        bool inside = false;
        for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
            const Vec2 &a = polygon[i], &b = polygon[j];
            if ((a.y() > q.y()) != (b.y() > q.y()) &&
                q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
                inside = !inside;
        }
        if (inside) return true;
    }
    return false;
}

// `from`..`to` cut at the band edges, each piece into even steps of the dense or coarse spacing; the
// values in ascending order, `to` included.
std::vector<double> spreadRows(double from, double to, const std::vector<HeightBand>& bands, double dense,
                               double coarse) {
    std::vector<double> cuts{from, to};
    for (const HeightBand& b : bands)
        for (double h : {b.from, b.to})
            if (h > from && h < to) cuts.push_back(h);
    std::sort(cuts.begin(), cuts.end());
    std::vector<double> rows;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const double a = cuts[k], b = cuts[k + 1];
        if (b - a < 1e-9) continue;
        const double mid = 0.5 * (a + b);
        const bool inBand = std::any_of(bands.begin(), bands.end(),
                                        [&](const HeightBand& band) { return mid >= band.from && mid <= band.to; });
        const int n = std::max(1, static_cast<int>(std::ceil((b - a) / (inBand ? dense : coarse) - 1e-9)));
        for (int i = 0; i < n; ++i) rows.push_back(a + (b - a) * i / n);
    }
    rows.push_back(to);
    return rows;
}

}  // namespace

std::vector<HeightBand> CylinderMethod::faceBands(const CylinderFrame& frame,
                                                  const std::vector<forensic::Dowel>& dowels, double marginMm) {
    // Eyes, mouth and chin in the Rhine, Helmer and Manhein catalogues (assets/landmarks).
    const std::vector<std::vector<std::string_view>> groups{
        {"supraorbital", "suborbital", "lateral-orbit", "medial-supraorbital", "orbitale", "lateral-eye-orbit"},
        {"mid-philtrum", "upper-lip-margin", "lower-lip-margin", "subnasale", "upper-lip", "lower-lip", "supracanine",
         "subcanine"},
        {"chin-lip-fold", "mental-eminence", "beneath-chin", "labiomental", "pogonion", "gnathion"}};
    std::vector<HeightBand> bands;
    for (const auto& group : groups) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const forensic::Dowel& d : dowels)
            if (std::find(group.begin(), group.end(), baseName(d.name)) != group.end()) {
                lo = std::min(lo, frame.height(d.position));
                hi = std::max(hi, frame.height(d.position));
            }
        if (lo <= hi) bands.push_back({lo - marginMm, hi + marginMm});
    }
    return bands;
}

CylinderMethod::CylinderMethod(const forensic::SkullModel& skull, const CylinderFrame& frame,
                               std::vector<forensic::Dowel> dowels, CylinderOptions options)
    : frame_(frame), options_(std::move(options)), dowels_(std::move(dowels)) {
    Stopwatch clock;
    for (std::size_t k = 0; k < options_.fillOutlines.size(); ++k)
        if (options_.fillOutlines[k].size() < 3)
            throw Error("cylinder method: fill outline " + std::to_string(k) + " has fewer than three points");

    // Dowel sides: by name, else by distance from the mid-sagittal plane (which holds the axis).
    for (const forensic::Dowel& d : dowels_) {
        int side = 0;
        if (hasSuffix(d.name, "-l"))
            side = 1;
        else if (hasSuffix(d.name, "-r"))
            side = -1;
        else if (d.name.empty()) {
            const double lateral = (d.position - frame_.origin).dot(frame_.left());
            side = std::abs(lateral) <= options_.midlineToleranceMm ? 0 : lateral > 0 ? 1 : -1;
        }
        side_.push_back(side);
        (side > 0 ? report_.leftDowels : side < 0 ? report_.rightDowels : report_.midlineDowels)++;
    }
    if (report_.midlineDowels + report_.leftDowels == 0 || report_.midlineDowels + report_.rightDowels == 0)
        throw Error("cylinder method: no dowel contributes to the " +
                    std::string(report_.midlineDowels + report_.leftDowels == 0 ? "left" : "right") +
                    " side of the head (midline dowels count for both sides)");

    // The skull's extent about the axis.
    const std::vector<Vec3>& positions = skull.mesh().positions;
    double top = -std::numeric_limits<double>::infinity(), bottom = -top, horizontal = 0.0;
    for (const Vec3& p : positions) {
        const double h = frame_.height(p);
        top = std::max(top, h);
        bottom = std::min(bottom, h);
        horizontal = std::max(horizontal, (p - frame_.axisPoint(h)).norm());
    }
    const bool cap = options_.capRings > 0;
    capH_ = cap ? std::max(bottom, top - options_.capDepthMm) : top;
    double capReach = 0.0;
    if (cap)
        for (const Vec3& p : positions)
            if (frame_.height(p) > capH_) capReach = std::max(capReach, (p - frame_.axisPoint(capH_)).norm());
    radius_ = std::max(horizontal, capReach) + options_.radiusMarginMm;

    // Columns, symmetric about the midline: the half from θ = 0 to π, mirrored.
    const double front = std::clamp(options_.frontHalfAngleDeg, 0.0, 180.0) * kPi / 180.0;
    const int nf =
        front > 0 ? std::max(1, static_cast<int>(std::ceil(front / (options_.denseColumnDeg * kPi / 180) - 1e-9))) : 0;
    const int nb =
        front < kPi
            ? std::max(1, static_cast<int>(std::ceil((kPi - front) / (options_.coarseColumnDeg * kPi / 180) - 1e-9)))
            : 0;
    std::vector<double> half{0.0};
    for (int k = 1; k <= nf; ++k) half.push_back(front * k / nf);
    for (int k = 1; k <= nb; ++k) half.push_back(front + (kPi - front) * k / nb);
    for (std::size_t k = half.size() - 2; k >= 1; --k) theta_.push_back(-half[k]);
    theta_.insert(theta_.end(), half.begin(), half.end());
    const int C = static_cast<int>(theta_.size());

    // Rows: the neck, then the side rows between band edges, then the cap rings.
    std::vector<HeightBand> bands = options_.denseBands;
    if (options_.bandsFromDowels)
        for (const HeightBand& b : faceBands(frame_, dowels_, options_.bandMarginMm)) bands.push_back(b);
    for (HeightBand& b : bands) {
        b.from -= bottom;  // heights below are relative to the skull's lowest point
        b.to -= bottom;
    }
    if (options_.neckLengthMm > 0) {
        neckRows_ = std::max(1, static_cast<int>(std::ceil(options_.neckLengthMm / options_.neckRowMm - 1e-9)));
        for (int k = 0; k < neckRows_; ++k)
            rowH_.push_back(bottom - options_.neckLengthMm + options_.neckLengthMm * k / neckRows_);
    }
    for (double h : spreadRows(0.0, capH_ - bottom, bands, options_.denseRowMm, options_.coarseRowMm))
        rowH_.push_back(bottom + h);
    const int sideRows = static_cast<int>(rowH_.size());
    const int rings = cap ? options_.capRings : 0;
    const int gridRows = sideRows + rings;

    // Cylinder points and projection targets (the axis point of the segment), row by row, then the pole.
    const Vec3 capCentre = frame_.axisPoint(capH_);
    for (int r = 0; r < gridRows; ++r)
        for (int j = 0; j < C; ++j) {
            if (r < sideRows) {
                target_.push_back(frame_.axisPoint(rowH_[r]));
                cylinderPoint_.push_back(target_.back() + radius_ * frame_.radial(theta_[j]));
            } else {
                const double polar = 0.5 * kPi * (1.0 - double(r - sideRows + 1) / (rings + 1));
                target_.push_back(capCentre);
                cylinderPoint_.push_back(
                    capCentre + radius_ * (std::cos(polar) * frame_.up() + std::sin(polar) * frame_.radial(theta_[j])));
            }
        }
    if (cap) {
        target_.push_back(capCentre);
        cylinderPoint_.push_back(capCentre + radius_ * frame_.up());
    }
    const std::size_t firstHead = static_cast<std::size_t>(neckRows_) * C, total = cylinderPoint_.size();
    const std::size_t headCount = total - firstHead;

    // Projection: the first bone along the line from the cylinder towards the axis.
    std::vector<raycast::Ray> rays(headCount);
    for (std::size_t k = 0; k < headCount; ++k) {
        const Vec3 d = target_[firstHead + k] - cylinderPoint_[firstHead + k];
        rays[k].origin = cylinderPoint_[firstHead + k];
        rays[k].direction = d.normalized();
        rays[k].tFar = d.norm();
    }
    const std::vector<raycast::Hit> hits = skull.scene().intersect(rays);
    std::vector<double> reach(headCount, 0.0);  // distance of the skull point from its target
    filled_.assign(headCount, false);
    for (std::size_t k = 0; k < headCount; ++k) {
        if (hits[k].hit) {
            ++report_.hits;
            reach[k] = rays[k].tFar - hits[k].distance;
        } else {
            filled_[k] = true;
        }
        const Vec3& p = cylinderPoint_[firstHead + k];
        const double theta = k + firstHead < static_cast<std::size_t>(gridRows) * C ? theta_[(k + firstHead) % C] : 0.0;
        if (hits[k].hit &&
            std::any_of(options_.fillOutlines.begin(), options_.fillOutlines.end(),
                        [&](const std::vector<Vec2>& o) { return insideOutline(o, theta, frame_.height(p)); })) {
            filled_[k] = true;
            ++report_.outlineFilled;
        }
    }
    if (report_.hits == 0) throw Error("cylinder method: no ray from the cylinder meets the skull");
    report_.projectMs = clock.elapsedMs();
    clock.restart();

    // Holes: the harmonic fill of `reach` over the head part of the grid, hits fixed.
    const int holeCount = static_cast<int>(std::count(filled_.begin(), filled_.end(), true));
    report_.holesFilled = holeCount - report_.outlineFilled;
    if (options_.fillHoles && holeCount > 0) {
        std::vector<int> unknown(headCount, -1);
        int n = 0;
        for (std::size_t k = 0; k < headCount; ++k)
            if (filled_[k]) unknown[k] = n++;
        std::vector<Eigen::Triplet<double>> entries;
        Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
        const auto link = [&](std::size_t a, std::size_t b) {
            const double w = 1.0 / (cylinderPoint_[firstHead + a] - cylinderPoint_[firstHead + b]).squaredNorm();
            for (auto [p, q] : {std::pair{a, b}, std::pair{b, a}}) {
                if (unknown[p] < 0) continue;
                entries.emplace_back(unknown[p], unknown[p], w);
                if (unknown[q] >= 0)
                    entries.emplace_back(unknown[p], unknown[q], -w);
                else
                    rhs[unknown[p]] += w * reach[q];
            }
        };
        const std::size_t headRows = static_cast<std::size_t>(gridRows - neckRows_);
        for (std::size_t r = 0; r < headRows; ++r)
            for (std::size_t j = 0; j < static_cast<std::size_t>(C); ++j) {
                link(r * C + j, r * C + (j + 1) % C);
                if (r + 1 < headRows)
                    link(r * C + j, (r + 1) * C + j);
                else if (cap)
                    link(r * C + j, headCount - 1);
            }
        Eigen::SparseMatrix<double> L(n, n);
        L.setFromTriplets(entries.begin(), entries.end());
        const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(L);
        const Eigen::VectorXd x = solver.solve(rhs);
        for (std::size_t k = 0; k < headCount; ++k)
            if (unknown[k] >= 0) reach[k] = x[unknown[k]];
    }
    bone_.resize(headCount);
    for (std::size_t k = 0; k < headCount; ++k) bone_[k] = target_[firstHead + k] + reach[k] * (-rays[k].direction);
    report_.fillMs = clock.elapsedMs();

    report_.columns = C;
    report_.rows = sideRows;
    report_.neckRows = neckRows_;
    report_.capRings = rings;
    report_.radiusMm = radius_;
    report_.headVertices = static_cast<int>(headCount);
}

Vec3 CylinderMethod::targetOf(const Vec3& x) const {
    const double h = frame_.height(x);
    return options_.capRings > 0 && h > capH_ ? frame_.axisPoint(capH_) : frame_.axisPoint(h);
}

Mat3 CylinderMethod::localFrame(const Vec3& x, const Vec3& target) const {
    Vec3 out = x - target;
    out = out.norm() > 1e-9 ? Vec3(out.normalized()) : frame_.anterior();
    Vec3 around = frame_.up().cross(out);
    around = around.norm() > 1e-9 ? Vec3(around.normalized()) : frame_.left();
    Mat3 F;
    F.col(0) = out;
    F.col(1) = around;
    F.col(2) = out.cross(around);
    return F;
}

CylinderVariant CylinderMethod::reconstruct(const std::vector<double>& depths) const {
    if (depths.size() != dowels_.size())
        throw Error("cylinder method: the depth set has " + std::to_string(depths.size()) + " depths for " +
                    std::to_string(dowels_.size()) + " dowels");
    for (std::size_t i = 0; i < depths.size(); ++i)
        if (!std::isfinite(depths[i]) || depths[i] < 0.0)
            throw Error("cylinder method: dowel " + std::to_string(i) + " (" + dowels_[i].name +
                        ") has a negative or non-finite depth");
    Stopwatch clock;
    CylinderVariant v;
    v.depths = depths;
    const bool cylindrical = options_.directionFrame == CylinderDirectionFrame::Cylindrical;
    std::vector<WeightedDowel> left, right, all;
    for (std::size_t i = 0; i < dowels_.size(); ++i) {
        const forensic::Dowel& d = dowels_[i];
        v.tips.push_back(d.position + depths[i] * d.direction);
        const Vec3 dir =
            cylindrical ? Vec3(localFrame(d.position, targetOf(d.position)).transpose() * d.direction) : d.direction;
        const WeightedDowel w{d.position, dir, depths[i]};
        all.push_back(w);
        if (side_[i] >= 0) left.push_back(w);
        if (side_[i] <= 0) right.push_back(w);
    }

    const int C = static_cast<int>(theta_.size());
    const std::size_t firstHead = static_cast<std::size_t>(neckRows_) * C;
    const std::size_t gridVertices = firstHead + bone_.size();
    mesh::TriangleMesh& m = v.mesh;
    m.positions.resize(gridVertices);
    for (std::size_t k = 0; k < bone_.size(); ++k) {
        const std::size_t vertex = firstHead + k;
        const bool pole = vertex >= static_cast<std::size_t>(report_.rows + report_.capRings) * C;
        const double theta = pole ? 0.0 : theta_[vertex % C];
        const bool midline = pole || std::abs(theta) < 1e-12 || std::abs(theta - kPi) < 1e-12;
        const std::vector<WeightedDowel>& contributing = midline ? all : theta > 0 ? left : right;
        const InterpolatedDisplacement s = inverseSquareDisplacement(bone_[k], contributing);
        const Mat3 F = localFrame(cylinderPoint_[vertex], target_[vertex]);
        Vec3 dir = cylindrical ? Vec3(F * s.direction) : s.direction;
        if (dir.norm() < 0.5) dir = F.col(0);  // the weighted directions cancelled: straight out
        m.positions[vertex] = bone_[k] + s.length * dir;
    }
    // The neck: each column tapers from the skin of its lowest head row to the neck circle.
    for (int j = 0; j < C && neckRows_ > 0; ++j) {
        const Vec3& above = m.positions[firstHead + j];
        const double reach = (above - frame_.axisPoint(frame_.height(above))).norm();
        const double bottomH = rowH_[0], topH = frame_.height(above);
        for (int r = 0; r < neckRows_; ++r) {
            const double t = topH > bottomH ? (rowH_[r] - bottomH) / (topH - bottomH) : 0.0;
            const double radius = options_.neckRadiusMm + t * (reach - options_.neckRadiusMm);
            m.positions[static_cast<std::size_t>(r) * C + j] =
                frame_.axisPoint(rowH_[r]) + radius * frame_.radial(theta_[j]);
        }
    }

    // Quads between rows and columns (counter-clockwise seen from outside), the pole's fan on top.
    const int gridRows = report_.rows + report_.capRings;
    const auto at = [C](int r, int j) { return r * C + (j % C); };
    for (int r = 0; r + 1 < gridRows; ++r)
        for (int j = 0; j < C; ++j) {
            m.faces.emplace_back(at(r, j), at(r, j + 1), at(r + 1, j + 1));
            m.faces.emplace_back(at(r, j), at(r + 1, j + 1), at(r + 1, j));
        }
    if (report_.capRings > 0) {
        const int pole = gridRows * C;
        for (int j = 0; j < C; ++j) m.faces.emplace_back(at(gridRows - 1, j), at(gridRows - 1, j + 1), pole);
    }
    m.uvs.resize(gridVertices);
    for (std::size_t i = 0; i < gridVertices; ++i) {
        const bool pole = i >= static_cast<std::size_t>(gridRows) * C;
        m.uvs[i] = pole ? Vec2(0.5, 1.0)
                        : Vec2(theta_[i % C] / (2 * kPi) + 0.5, double(i / static_cast<std::size_t>(C)) / gridRows);
    }
    if (!options_.fillHoles) {
        // Without the fill, faces over missed rays are left out (the thesis's Fig. 15.3 artefacts otherwise).
        std::erase_if(m.faces, [&](const Vec3i& f) {
            for (int k = 0; k < 3; ++k)
                if (static_cast<std::size_t>(f[k]) >= firstHead && filled_[f[k] - firstHead]) return true;
            return false;
        });
        mesh::removeUnreferencedVertices(m);
    }
    mesh::computeAngleWeightedNormals(m);
    v.interpolateMs = clock.elapsedMs();
    return v;
}

// ===== ReconstructionMethod =====

MethodFace CylinderMethod::face(const std::vector<double>& depths) {
    CylinderVariant v = reconstruct(depths);
    MethodFace f;
    f.ms = v.interpolateMs;
    f.figures = {{"interpolate_ms", v.interpolateMs}};
    f.depths = std::move(v.depths);
    f.tips = std::move(v.tips);
    f.mesh = std::move(v.mesh);
    return f;
}

Json CylinderMethod::setupReport() const {
    const CylinderReport& r = report_;
    return {{"axis_origin", vec3ToJson(frame_.origin)},
            {"up", vec3ToJson(frame_.up())},
            {"up_from", frame_.upFrom},
            {"anterior", vec3ToJson(frame_.anterior())},
            {"radius_mm", r.radiusMm},
            {"columns", r.columns},
            {"rows", r.rows},
            {"neck_rows", r.neckRows},
            {"cap_rings", r.capRings},
            {"head_vertices", r.headVertices},
            {"hits", r.hits},
            {"holes_filled", r.holesFilled},
            {"outline_filled", r.outlineFilled},
            {"dowels_left", r.leftDowels},
            {"dowels_right", r.rightDowels},
            {"dowels_midline", r.midlineDowels},
            {"projection_ms", r.projectMs},
            {"fill_ms", r.fillMs}};
}

std::string CylinderMethod::setupSummary() const {
    const CylinderReport& r = report_;
    const std::string up = frame_.upFrom.empty() || frame_.upFrom == "chin"
                               ? std::string()
                               : "; up from the " + frame_.upFrom + " (no chin dowel)";
    return printfString(
        "reconstruct (cylinder): %zu dowels (%d left, %d right, %d midline)%s; %d columns x %d rows (%d neck) + "
        "%d cap rings, radius %.0f mm; %d of %d rays met bone, %d holes filled; projection %.1f ms, fill %.1f ms",
        dowels_.size(), r.leftDowels, r.rightDowels, r.midlineDowels, up.c_str(), r.columns, r.rows, r.neckRows,
        r.capRings, r.radiusMm, r.hits, r.headVertices, r.holesFilled, r.projectMs, r.fillMs);
}

std::string CylinderMethod::faceSummary(const MethodFace& face) const {
    return printfString("interpolate %.1f ms", face.ms);
}

}  // namespace likeness::methods
