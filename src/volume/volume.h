#pragma once
// A scalar 3D image on a regular grid: the CT volume every reader returns and the isosurface
// extractor consumes. Voxel (i,j,k) sits at world point origin + direction * (spacing ∘ (i,j,k)), mm.

#include <cstddef>
#include <vector>

#include "core/types.h"

namespace likeness::volume {

class Volume {
  public:
    Volume() = default;
    // An nx x ny x nz grid of zeros. Precondition: dims > 0, spacing > 0 (mm), direction invertible with
    // unit columns (the world directions of the i, j and k axes; orthogonal for scanner data).
    explicit Volume(const Vec3i& dims, const Vec3& spacing = Vec3::Ones(), const Vec3& origin = Vec3::Zero(),
                    const Mat3& direction = Mat3::Identity());

    // ===== grid
    const Vec3i& dims() const { return dims_; }
    int nx() const { return dims_.x(); }
    int ny() const { return dims_.y(); }
    int nz() const { return dims_.z(); }
    std::size_t voxelCount() const { return voxels_.size(); }
    bool empty() const { return voxels_.empty(); }

    // ===== geometry (mm)
    const Vec3& spacing() const { return spacing_; }
    const Vec3& origin() const { return origin_; }
    const Mat3& direction() const { return direction_; }
    void setSpacing(const Vec3& spacing) { spacing_ = spacing; }
    void setOrigin(const Vec3& origin) { origin_ = origin; }
    void setDirection(const Mat3& direction) {
        direction_ = direction;
        inverseDirection_ = direction.inverse();
    }
    // Continuous index (i,j,k) -> world point, mm.
    Vec3 indexToWorld(const Vec3& ijk) const { return origin_ + direction_ * spacing_.cwiseProduct(ijk); }
    // World point, mm -> continuous index (inverse of indexToWorld).
    Vec3 worldToIndex(const Vec3& p) const { return (inverseDirection_ * (p - origin_)).cwiseQuotient(spacing_); }

    // ===== values
    // True when the values are Hounsfield units; otherwise they are the file's raw stored values.
    bool hounsfield() const { return hounsfield_; }
    void setHounsfield(bool hounsfield) { hounsfield_ = hounsfield; }
    // Linear index of voxel (i,j,k): i fastest, then j, then k.
    std::size_t index(int i, int j, int k) const {
        return (static_cast<std::size_t>(k) * dims_.y() + j) * dims_.x() + i;
    }
    float& at(int i, int j, int k) { return voxels_[index(i, j, k)]; }
    float at(int i, int j, int k) const { return voxels_[index(i, j, k)]; }
    std::vector<float>& voxels() { return voxels_; }
    const std::vector<float>& voxels() const { return voxels_; }

    // Trilinear interpolation at a continuous index; `outside` when ijk is not within [0, n-1] on
    // every axis.
    float sampleIndex(const Vec3& ijk, float outside = 0.0f) const;
    // Trilinear interpolation at a world point (mm); `outside` beyond the grid.
    float sample(const Vec3& p, float outside = 0.0f) const { return sampleIndex(worldToIndex(p), outside); }

  private:
    Vec3i dims_ = Vec3i::Zero();
    Vec3 spacing_ = Vec3::Ones();
    Vec3 origin_ = Vec3::Zero();
    Mat3 direction_ = Mat3::Identity();
    Mat3 inverseDirection_ = Mat3::Identity();
    bool hounsfield_ = false;
    std::vector<float> voxels_;
};

}  // namespace likeness::volume
