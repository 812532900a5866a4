#include "evaluation/heatmap.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "evaluation/surface_distance.h"

namespace likeness::evaluation {

mesh::Rgb8 heatmapColor(double signedMm, double clampMm) {
    assert(clampMm > 0.0);
    const double t = std::min(std::abs(signedMm) / clampMm, 1.0);
    const auto fade = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - t)));
    if (signedMm > 0.0) return {255, fade, fade};
    if (signedMm < 0.0) return {fade, fade, 255};
    return {255, 255, 255};
}

mesh::TriangleMesh heatmapMesh(const mesh::TriangleMesh& truth, const raycast::RayScene& reconstruction,
                               const FaceRegion* region, const HeatmapOptions& options) {
    mesh::TriangleMesh out = truth;
    out.computeVertexNormals();
    SurfaceSamples vertices;
    vertices.points = out.positions;
    vertices.normals = out.normals;
    vertices.areas.assign(out.positions.size(), 1.0);
    const std::vector<double> d = signedDistances(vertices, reconstruction, SignFrom::SampleNormal);
    out.colors.resize(out.positions.size());
    for (std::size_t i = 0; i < out.positions.size(); ++i)
        out.colors[i] =
            region && !region->contains(out.positions[i]) ? options.outsideRegion : heatmapColor(d[i], options.clampMm);
    return out;
}

}  // namespace likeness::evaluation
