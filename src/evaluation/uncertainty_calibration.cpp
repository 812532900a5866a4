#include "evaluation/uncertainty_calibration.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace likeness::evaluation {
namespace {

void checkCounts(const mesh::TriangleMesh& face, const std::vector<float>& sd) {
    if (sd.size() != face.vertexCount())
        throw Error("uncertainty: " + std::to_string(sd.size()) + " values for " + std::to_string(face.vertexCount()) +
                    " face vertices");
}

SdSummary summary(const std::string& name, std::vector<double> values) {
    SdSummary s{name, static_cast<int>(values.size()), 0.0, 0.0};
    if (values.empty()) return s;
    for (double v : values) s.meanMm += v;
    s.meanMm /= static_cast<double>(values.size());
    const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(std::ceil(0.95 * values.size())) - 1);
    std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
    s.p95Mm = values[k];
    return s;
}

}  // namespace

std::vector<SdSummary> summariseSd(const mesh::TriangleMesh& face, const std::vector<float>& sd,
                                   const FaceRegion* region) {
    checkCounts(face, sd);
    std::vector<double> all;
    std::vector<std::vector<double>> parts(kFaceSubRegionCount);
    for (std::size_t i = 0; i < sd.size(); ++i) {
        if (region && !region->contains(face.positions[i])) continue;
        all.push_back(sd[i]);
        if (region)
            if (const auto sub = region->subRegion(face.positions[i])) parts[static_cast<int>(*sub)].push_back(sd[i]);
    }
    std::vector<SdSummary> out{summary(region ? "face" : "all", all)};
    for (int k = 0; k < kFaceSubRegionCount; ++k)
        if (!parts[k].empty())
            out.push_back(summary(std::string(faceSubRegionName(static_cast<FaceSubRegion>(k))), parts[k]));
    return out;
}

Calibration calibrate(const mesh::TriangleMesh& face, const std::vector<float>& sd, const raycast::RayScene& truth,
                      const FaceRegion* region) {
    checkCounts(face, sd);
    std::vector<Vec3> points;
    std::vector<double> sds;
    for (std::size_t i = 0; i < sd.size(); ++i)
        if (!region || region->contains(face.positions[i])) {
            points.push_back(face.positions[i]);
            sds.push_back(sd[i]);
        }
    if (points.empty()) throw Error("uncertainty: no face vertex lies in the region");
    const std::vector<raycast::ClosestPoint> cps = truth.closestPoints(points);
    Calibration c;
    c.vertices = static_cast<int>(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double e = cps[i].distance;
        c.within1Sd += e <= sds[i];
        c.within2Sd += e <= 2.0 * sds[i];
        c.meanSdMm += sds[i];
        c.meanErrorMm += e;
    }
    const double n = static_cast<double>(points.size());
    const auto share = [&](double s0) {
        int in = 0;
        for (std::size_t i = 0; i < points.size(); ++i) in += cps[i].distance <= std::hypot(sds[i], s0);
        return in / n;
    };
    if (share(0.0) < 0.683) {
        double lo = 0.0, hi = 1.0;
        while (share(hi) < 0.683 && hi < 1e3) hi *= 2.0;
        for (int it = 0; it < 40; ++it) (share(0.5 * (lo + hi)) < 0.683 ? lo : hi) = 0.5 * (lo + hi);
        c.missingSdMm = hi;
    }
    c.within1Sd /= n;
    c.within2Sd /= n;
    c.meanSdMm /= n;
    c.meanErrorMm /= n;
    return c;
}

}  // namespace likeness::evaluation
