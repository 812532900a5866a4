#include "volume/volume_limits.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace likeness::volume {
namespace {

std::string sizeText(const Vec3i& dims) {
    return std::to_string(dims.x()) + "x" + std::to_string(dims.y()) + "x" + std::to_string(dims.z());
}

std::string numberText(double value) {
    std::ostringstream s;
    s << value;
    return s.str();
}

}  // namespace

void checkVolumeSize(const Vec3i& dims, const std::string& file) {
    if (dims.minCoeff() <= 0) throwFileError(file, "volume size " + sizeText(dims) + " is not positive");
    const double voxels = static_cast<double>(dims.x()) * dims.y() * dims.z();  // exact below 2^53
    if (voxels > static_cast<double>(kMaxVolumeVoxels))
        throwFileError(file, "volume size " + sizeText(dims) + " (" + numberText(voxels) +
                                 " voxels) is implausibly large (at most " + std::to_string(kMaxVolumeVoxels) +
                                 " voxels are read)");
}

std::size_t checkedVoxelCount(const Vec3i& dims, const std::string& file) {
    checkVolumeSize(dims, file);
    return static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y()) * static_cast<std::size_t>(dims.z());
}

void checkSpacing(double spacing, const std::string& file, const std::string& field) {
    if (!(spacing > 0.0 && spacing <= kMaxSpacingMm))
        throwFileError(file, field + ": spacing " + numberText(spacing) + " mm is outside (0, " +
                                 numberText(kMaxSpacingMm) + "] mm");
}

void checkOrigin(const Vec3& origin, const std::string& file, const std::string& field) {
    for (int a = 0; a < 3; ++a)
        if (!(std::abs(origin[a]) <= kMaxOriginMm))
            throwFileError(file, field + ": coordinate " + numberText(origin[a]) + " mm is not finite or beyond ±" +
                                     numberText(kMaxOriginMm) + " mm");
}

void checkDirections(const Mat3& direction, const std::string& file, const std::string& field) {
    const double det = direction.determinant();
    if (!direction.allFinite() || !std::isfinite(det) || std::abs(det) < 1e-9)
        throwFileError(file, field + ": axis directions are not finite or degenerate");
}

}  // namespace likeness::volume
