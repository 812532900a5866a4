#pragma once
// Small maths aliases used across the libraries. Units are millimetres throughout.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace likeness {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec3i = Eigen::Vector3i;

// A rigid motion x -> R x + t (R a rotation).
struct RigidTransform {
    Mat3 rotation = Mat3::Identity();
    Vec3 translation = Vec3::Zero();

    Vec3 apply(const Vec3& x) const { return rotation * x + translation; }
    Vec3 applyToVector(const Vec3& d) const { return rotation * d; }
};

}  // namespace likeness
