#include "mesh/skull_scale.h"

#include <cmath>

namespace likeness::mesh {
namespace {

constexpr double kPlausibleMinMm = 60.0;
constexpr double kPlausibleMaxMm = 300.0;
constexpr double kTypicalLargestAxisMm = 200.0;

}  // namespace

bool plausibleSkullSize(const AxisBox& box) {
    if (box.empty()) return false;
    const Vec3 s = box.size();
    return s.minCoeff() >= kPlausibleMinMm && s.maxCoeff() <= kPlausibleMaxMm;
}

double suggestSkullScale(const TriangleMesh& mesh) {
    const AxisBox box = mesh.bounds();
    if (box.empty()) return 1.0;
    const double largest = box.size().maxCoeff();
    if (!(largest > 0.0) || !std::isfinite(largest)) return 1.0;
    for (const double unit : {1.0, 10.0, 25.4, 1000.0}) {
        const double mm = largest * unit;
        if (mm >= 150.0 && mm <= 250.0) return unit;
    }
    return kTypicalLargestAxisMm / largest;
}

}  // namespace likeness::mesh
