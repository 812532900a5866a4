#include "methods/template_modes.h"

#include <cmath>

#include <tbb/parallel_for.h>

#include "spline/closest_parameter.h"

namespace likeness::methods {

std::vector<std::vector<Vec3>> modesInTemplateFrame(const forensic::HeadTransform& transform,
                                                    std::vector<std::vector<Vec3>> modes) {
    const Mat3 linear = transform.scale * transform.rotation;
    for (std::vector<Vec3>& mode : modes)
        for (Vec3& d : mode) d = linear * d;
    return modes;
}

HeadModes templateModes(const TemplateBuild& build, const std::vector<std::vector<Vec3>>& localModes,
                        const ModeProjectionOptions& options) {
    return projectModes(build.head.surface, build.mesh, build.samples, localModes, options);
}

ModeFidelity modeFidelity(const spline::HierarchicalSurface& surface, const HeadModes& modes,
                          const mesh::TriangleMesh& mesh, const std::vector<std::vector<Vec3>>& localModes,
                          const FaceBox& face) {
    std::vector<std::size_t> inside;
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i)
        if (face.contains(mesh.positions[i])) inside.push_back(i);
    const spline::ClosestParameterFinder finder(surface);
    std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> basis(inside.size());
    tbb::parallel_for(std::size_t(0), inside.size(), [&](std::size_t k) {
        const Vec2 uv = finder.find(mesh.positions[inside[k]]).uv;
        basis[k] = modes.basisAt(surface, uv.x(), uv.y());
    });
    ModeFidelity f;
    f.vertices = static_cast<int>(inside.size());
    const int K = std::min<int>(modes.count(), static_cast<int>(localModes.size()));
    for (int m = 0; m < K; ++m) {
        double err = 0.0, mag = 0.0;
        for (std::size_t k = 0; k < inside.size(); ++k) {
            const Vec3 truth = localModes[m][inside[k]];
            err += (Vec3(basis[k].col(m)) - truth).squaredNorm();
            mag += truth.squaredNorm();
        }
        const double n = std::max<double>(1.0, static_cast<double>(inside.size()));
        f.rmsErrorMm.push_back(std::sqrt(err / n));
        f.rmsModeMm.push_back(std::sqrt(mag / n));
    }
    return f;
}

}  // namespace likeness::methods
