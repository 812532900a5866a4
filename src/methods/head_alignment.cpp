// Named pairs give Umeyama's closed form; then, as in ICP (Besl & McKay 1992), every tip is paired with
// its closest point on the transformed template and the similarity refitted, named pairs kept fixed.
#include "methods/head_alignment.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "raycast/ray_scene.h"
#include "spline/tessellate.h"

namespace likeness::methods {

Vec3 inverseApply(const Similarity& T, const Vec3& y) {
    return (T.rotation.transpose() * (y - T.translation)).cwiseQuotient(T.scale);
}

AlignmentResult alignTemplate(const spline::HierarchicalSurface& head, const std::map<std::string, Vec2>& landmarkUv,
                              const std::vector<Vec3>& tips, const std::vector<std::string>& names,
                              const AlignmentOptions& options) {
    std::vector<Vec3> source, target;
    std::vector<double> weights;
    std::vector<std::size_t> unnamed;
    for (std::size_t i = 0; i < tips.size(); ++i) {
        const auto it = names[i].empty() ? landmarkUv.end() : landmarkUv.find(names[i]);
        if (it == landmarkUv.end()) {
            unnamed.push_back(i);
            continue;
        }
        source.push_back(head.evaluate(it->second.x(), it->second.y()).position);
        target.push_back(tips[i]);
        weights.push_back(options.namedWeight);
    }
    AlignmentResult result;
    result.namedPairs = static_cast<int>(source.size());
    // Collinear or too few: the rotation about the line is free.
    double spread = 0;
    if (source.size() >= 3)
        for (std::size_t a = 1; a < source.size(); ++a)
            for (std::size_t b = a + 1; b < source.size(); ++b)
                spread = std::max(spread, (source[a] - source[0]).cross(source[b] - source[0]).norm());
    if (source.size() < 3 || spread < 1.0) {
        std::string known;
        for (const auto& [name, uv] : landmarkUv) known += (known.empty() ? "" : ", ") + name;
        throw Error("aligning the head needs at least three named dowels, not in a line, that the template knows (" +
                    std::to_string(source.size()) + " found; the template knows: " + known + ")");
    }
    SimilarityFitOptions fitOptions;
    fitOptions.anisotropic = options.anisotropic;
    result.transform = fitSimilarity(source, target, weights, fitOptions);

    spline::TessellationOptions tess;
    tess.samplesU = tess.samplesV = options.tessellation;
    tess.normals = false;
    const raycast::RayScene scene(spline::tessellate(head, tess));
    const std::size_t named = source.size();
    std::vector<Vec3> previous;
    for (int it = 0; it < options.closestPointIterations && !unnamed.empty(); ++it) {
        source.resize(named);
        target.resize(named);
        weights.resize(named);
        for (std::size_t i : unnamed) {
            source.push_back(scene.closestPoint(inverseApply(result.transform, tips[i])).point);
            target.push_back(tips[i]);
            weights.push_back(1.0);
        }
        result.transform = fitSimilarity(source, target, weights, fitOptions);
        result.iterations = it + 1;
        double moved = 0;
        if (previous.size() == source.size())
            for (std::size_t k = named; k < source.size(); ++k)
                moved = std::max(moved, (source[k] - previous[k]).norm());
        else
            moved = std::numeric_limits<double>::infinity();
        previous = source;
        if (moved < options.convergenceMm) break;
    }
    double named2 = 0, all2 = 0;
    for (std::size_t k = 0; k < named; ++k) named2 += (result.transform.apply(source[k]) - target[k]).squaredNorm();
    for (std::size_t i = 0; i < tips.size(); ++i) {
        const Vec3 local = inverseApply(result.transform, tips[i]);
        const Vec3 onHead = result.transform.apply(scene.closestPoint(local).point);
        all2 += (onHead - tips[i]).squaredNorm();
    }
    result.rmsNamedMm = std::sqrt(named2 / static_cast<double>(named));
    result.rmsAllMm = std::sqrt(all2 / static_cast<double>(tips.size()));
    return result;
}

}  // namespace likeness::methods
