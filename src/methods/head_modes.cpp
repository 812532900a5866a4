#include "methods/head_modes.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <numeric>

#include "core/atomic_file.h"
#include "core/error.h"
#include "methods/head_level_system.h"

namespace likeness::methods {
namespace {

static_assert(std::endian::native == std::endian::little, "mode files are little-endian float32");

std::vector<int> firstUnknowns(const std::vector<int>& dofs) {
    std::vector<int> first(dofs.size(), 0);
    for (std::size_t l = 1; l < dofs.size(); ++l) first[l] = first[l - 1] + dofs[l - 1];
    return first;
}

std::string countsText(const std::vector<int>& dofs) {
    std::string s;
    for (int d : dofs) s += (s.empty() ? "" : ", ") + std::to_string(d);
    return "[" + s + "]";
}

}  // namespace

HeadModes::HeadModes(std::vector<int> dofs, Eigen::MatrixXd basis)
    : dofs_(std::move(dofs)), first_(firstUnknowns(dofs_)), basis_(std::move(basis)) {
    const long total = std::accumulate(dofs_.begin(), dofs_.end(), 0L);
    if (basis_.rows() != 3 * total)
        throw Error("head modes: " + std::to_string(basis_.rows()) + " rows for " + std::to_string(total) +
                    " unknowns");
}

HeadModes HeadModes::truncated(int count) const {
    if (count < 0 || count >= this->count()) return *this;
    return HeadModes(dofs_, basis_.leftCols(count));
}

void HeadModes::checkMatches(const spline::HierarchicalSurface& surface, const std::string& context) const {
    std::vector<int> own;
    for (int l = 0; l < surface.levelCount(); ++l) own.push_back(surface.dofCount(l));
    if (own != dofs_)
        throw Error(context + ": the modes are for unknowns " + countsText(dofs_) + " per level, the surface has " +
                    countsText(own));
}

Eigen::Matrix<double, 3, Eigen::Dynamic> HeadModes::basisAt(const spline::HierarchicalSurface& surface, double u,
                                                             double v) const {
    Eigen::Matrix<double, 3, Eigen::Dynamic> b = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, count());
    for (int l = 0; l < static_cast<int>(dofs_.size()); ++l) {
        const spline::DofStencil st = surface.dofStencil(l, u, v, false);
        for (int k = 0; k < st.count; ++k) b += st.w[k] * basis_.middleRows(3 * (first_[l] + st.dof[k]), 3);
    }
    return b;
}

spline::HierarchicalSurface modelHead(const spline::HierarchicalSurface& head, const HeadModes& modes,
                                      const Eigen::VectorXd& w) {
    if (w.size() > modes.count())
        throw Error("model head: " + std::to_string(w.size()) + " weights for " + std::to_string(modes.count()) +
                    " modes");
    modes.checkMatches(head, "model head");
    spline::HierarchicalSurface h = head;
    if (w.size() == 0) return h;
    const Eigen::VectorXd d = modes.basis().leftCols(w.size()) * w;
    const auto at = [&](long unknown) { return Vec3(d[3 * unknown], d[3 * unknown + 1], d[3 * unknown + 2]); };
    std::vector<Vec3> u0 = h.level0Unknowns();
    for (std::size_t j = 0; j < u0.size(); ++j) u0[j] += at(static_cast<long>(j));
    h.setLevel0Unknowns(u0);
    long first = modes.dofs()[0];
    for (int l = 1; l < head.levelCount(); ++l) {
        const auto points = head.activeControlPoints(l);
        const spline::TensorSurface world = head.levelContribution(l);
        std::vector<Vec3> local(points.size());
        for (std::size_t k = 0; k < points.size(); ++k) {
            const auto [i, j] = points[k];
            local[k] = h.frame(l, i, j).transpose() * (world.controlPoint(i, j) + at(first + static_cast<long>(k)));
        }
        h.setOffsets(l, points, local);
        first += modes.dofs()[l];
    }
    return h;
}

HeadModes projectModes(const spline::HierarchicalSurface& head, const mesh::TriangleMesh& mesh,
                       const std::vector<HeadMeshSample>& samples, const std::vector<std::vector<Vec3>>& vertexModes,
                       const ModeProjectionOptions& o) {
    const int K = static_cast<int>(vertexModes.size());
    const long S = static_cast<long>(samples.size());
    for (int k = 0; k < K; ++k)
        if (vertexModes[k].size() != mesh.vertexCount())
            throw Error("mode projection: mode " + std::to_string(k) + " has " + std::to_string(vertexModes[k].size()) +
                        " vertices, the mesh " + std::to_string(mesh.vertexCount()));
    std::vector<Vec2> uv(S);
    Eigen::MatrixXd D(S, 3 * K);
    for (long i = 0; i < S; ++i) {
        const HeadMeshSample& s = samples[i];
        uv[i] = s.uv;
        const Eigen::Vector3i& f = mesh.faces.at(s.face);
        const double b[3] = {1.0 - s.barycentric.x() - s.barycentric.y(), s.barycentric.x(), s.barycentric.y()};
        for (int k = 0; k < K; ++k) {
            const Vec3 v = b[0] * vertexModes[k][f[0]] + b[1] * vertexModes[k][f[1]] + b[2] * vertexModes[k][f[2]];
            D.block(i, 3 * k, 1, 3) = v.transpose();
        }
    }
    std::vector<HeadLevelSystem> systems;
    std::vector<Eigen::MatrixXd> X;
    for (int l = 0; l < head.levelCount(); ++l) {
        systems.push_back(headLevelSystem(head, l, uv, o.smoothness, o.damping));
        X.push_back(Eigen::MatrixXd::Zero(head.dofCount(l), 3 * K));
    }
    Eigen::MatrixXd predicted = Eigen::MatrixXd::Zero(S, 3 * K);
    for (int pass = 0; pass < o.passes; ++pass)
        for (int l = 0; l < head.levelCount(); ++l) {
            const HeadLevelSystem& sys = systems[l];
            if (sys.empty()) continue;
            const long rows = static_cast<long>(sys.sampleOfRow.size());
            Eigen::MatrixXd residual(rows, 3 * K);
            for (long r = 0; r < rows; ++r)
                residual.row(r) = D.row(sys.sampleOfRow[r]) - predicted.row(sys.sampleOfRow[r]);
            const Eigen::MatrixXd step = sys.solve(residual, l > 0 ? &X[l] : nullptr);
            X[l] += step;
            const Eigen::MatrixXd moved = sys.data * step;
            for (long r = 0; r < rows; ++r) predicted.row(sys.sampleOfRow[r]) += moved.row(r);
        }
    std::vector<int> dofs;
    long total = 0;
    for (int l = 0; l < head.levelCount(); ++l) {
        dofs.push_back(head.dofCount(l));
        total += dofs.back();
    }
    Eigen::MatrixXd basis(3 * total, K);
    long first = 0;
    for (int l = 0; l < head.levelCount(); ++l) {
        for (long j = 0; j < X[l].rows(); ++j)
            for (int k = 0; k < K; ++k)
                for (int c = 0; c < 3; ++c) basis(3 * (first + j) + c, k) = X[l](j, 3 * k + c);
        first += dofs[l];
    }
    return HeadModes(std::move(dofs), std::move(basis));
}

std::vector<std::vector<Vec3>> readVertexModes(const std::string& path, int vertices, int count) {
    const std::string bytes = readFile(path);
    const std::size_t perMode = static_cast<std::size_t>(vertices) * 3 * sizeof(float);
    if (vertices <= 0 || bytes.size() % perMode != 0)
        throw Error(path + ": " + std::to_string(bytes.size()) + " bytes is not a whole number of modes of " +
                    std::to_string(vertices) + " vertices (float32 x, y, z)");
    const int inFile = static_cast<int>(bytes.size() / perMode);
    if (count < 0) count = inFile;
    if (count > inFile)
        throw Error(path + ": holds " + std::to_string(inFile) + " modes, " + std::to_string(count) + " asked");
    std::vector<std::vector<Vec3>> modes(count, std::vector<Vec3>(vertices));
    const char* p = bytes.data();
    for (int k = 0; k < count; ++k)
        for (int i = 0; i < vertices; ++i) {
            float xyz[3];
            std::memcpy(xyz, p, sizeof xyz);
            p += sizeof xyz;
            if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
                throw Error(path + ": mode " + std::to_string(k) + ", vertex " + std::to_string(i) + " is not finite");
            modes[k][i] = Vec3(xyz[0], xyz[1], xyz[2]);
        }
    return modes;
}

void writeModes(const std::string& path, const HeadModes& modes) {
    const Eigen::MatrixXd& b = modes.basis();
    std::string bytes(static_cast<std::size_t>(b.size()) * sizeof(float), '\0');
    char* p = bytes.data();
    for (long k = 0; k < b.cols(); ++k)
        for (long r = 0; r < b.rows(); ++r) {
            const float f = static_cast<float>(b(r, k));
            std::memcpy(p, &f, sizeof f);
            p += sizeof f;
        }
    writeFileAtomic(path, bytes);
}

HeadModes readModes(const std::string& path, const std::vector<int>& dofs, int count) {
    const long total = std::accumulate(dofs.begin(), dofs.end(), 0L);
    const std::string bytes = readFile(path);
    const std::size_t expected = static_cast<std::size_t>(count) * total * 3 * sizeof(float);
    if (count < 0 || bytes.size() != expected)
        throw Error(path + ": " + std::to_string(bytes.size()) + " bytes, expected " + std::to_string(expected) +
                    " (" + std::to_string(count) + " modes of " + std::to_string(total) + " unknowns, float32 x, y, z)");
    Eigen::MatrixXd basis(3 * total, count);
    const char* p = bytes.data();
    for (long k = 0; k < count; ++k)
        for (long r = 0; r < 3 * total; ++r) {
            float f;
            std::memcpy(&f, p, sizeof f);
            p += sizeof f;
            if (!std::isfinite(f)) throw Error(path + ": mode " + std::to_string(k) + " holds a value that is not finite");
            basis(r, k) = f;
        }
    return HeadModes(dofs, std::move(basis));
}

}  // namespace likeness::methods
