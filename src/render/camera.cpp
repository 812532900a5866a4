#include "render/camera.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace likeness::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dvec3 toGlm(const Vec3& v) {
    return {v.x(), v.y(), v.z()};
}

Vec3 rotate(const Vec3& v, const Vec3& axis, double radians) {
    return Eigen::AngleAxisd(radians, axis.normalized()) * v;
}

}  // namespace

void Camera::setViewport(int width, int height) {
    assert(width >= 1 && height >= 1);
    width_ = width;
    height_ = height;
}

void Camera::setFieldOfView(double degrees) {
    assert(degrees > 0 && degrees < 170);
    fovDeg_ = degrees;
}

void Camera::lookFrom(StandardView view, const AnatomicalFrame& frame) {
    const ViewDirection d = viewDirection(view, frame);
    toEye_ = d.toEye.normalized();
    up_ = (d.up - d.up.dot(toEye_) * toEye_).normalized();
    orbitAxis_ = frame.up().normalized();
}

void Camera::fit(const mesh::AxisBox& box, double margin) {
    if (box.empty()) return;
    target_ = 0.5 * (box.min + box.max);
    const Vec3 right = up_.cross(toEye_);
    const double tanY = std::tan(0.5 * fovDeg_ * kPi / 180.0);
    const double tanX = tanY * width_ / height_;
    // Each corner at (x, y) across the view and z towards the eye must satisfy |x| <= (d - z) tan(fovX/2),
    // likewise for y: the smallest such distance d, exact for the box. Orthographic uses the same
    // distance, its scale being the perspective lens's at the target.
    double distance = 0.0, extent = 0.0;
    for (int c = 0; c < 8; ++c) {
        const Vec3 corner((c & 1) ? box.max.x() : box.min.x(), (c & 2) ? box.max.y() : box.min.y(),
                          (c & 4) ? box.max.z() : box.min.z());
        const Vec3 p = corner - target_;
        const double x = std::abs(p.dot(right)) * margin, y = std::abs(p.dot(up_)) * margin, z = p.dot(toEye_);
        distance = std::max({distance, z + x / tanX, z + y / tanY});
        extent = std::max({extent, x / tanX, y / tanY});
    }
    distance_ = orthographic_ ? std::max(extent, 1e-3) : std::max(distance, 1e-3);
    depthRadius_ = std::max(0.5 * box.size().norm() * margin, 1e-3);
}

void Camera::orbit(double yawDeg, double pitchDeg) {
    const double yaw = yawDeg * kPi / 180.0;
    toEye_ = rotate(toEye_, orbitAxis_, yaw);
    up_ = rotate(up_, orbitAxis_, yaw);
    // Pitch, clamped so the eye never passes over the orbit axis's poles.
    const double elevation = std::asin(std::clamp(toEye_.dot(orbitAxis_), -1.0, 1.0));
    const double limit = (90.0 - 1.0) * kPi / 180.0;
    const double pitch = std::clamp(elevation + pitchDeg * kPi / 180.0, -limit, limit) - elevation;
    const Vec3 right = up_.cross(toEye_);
    if (right.squaredNorm() > 0) {
        toEye_ = rotate(toEye_, right, -pitch).normalized();
        up_ = rotate(up_, right, -pitch);
        up_ = (up_ - up_.dot(toEye_) * toEye_).normalized();
    }
}

void Camera::pan(double dxPixels, double dyPixels) {
    const double mmPerPixel = 2.0 * distance_ * std::tan(0.5 * fovDeg_ * kPi / 180.0) / height_;
    const Vec3 right = up_.cross(toEye_);
    target_ += mmPerPixel * (-dxPixels * right + dyPixels * up_);
}

void Camera::zoom(double factor) {
    assert(factor > 0);
    distance_ /= factor;
}

glm::dmat4 Camera::view() const {
    return glm::lookAt(toGlm(eye()), toGlm(target_), toGlm(up_));
}

glm::dmat4 Camera::projection() const {
    const double aspect = static_cast<double>(width_) / height_;
    const double fov = fovDeg_ * kPi / 180.0;
    if (orthographic_) {
        const double h = distance_ * std::tan(0.5 * fov), w = h * aspect;
        return glm::ortho(-w, w, -h, h, distance_ - 2.0 * depthRadius_, distance_ + 2.0 * depthRadius_);
    }
    const double zFar = distance_ + 2.0 * depthRadius_;
    const double zNear = std::max(distance_ - 2.0 * depthRadius_, 1e-3 * zFar);
    return glm::perspective(fov, aspect, zNear, zFar);
}

Vec2 Camera::project(const Vec3& world) const {
    const glm::dvec4 clip = projection() * view() * glm::dvec4(toGlm(world), 1.0);
    const double x = clip.x / clip.w, y = clip.y / clip.w;
    return {0.5 * (x + 1.0) * width_, 0.5 * (1.0 - y) * height_};
}

ViewRay Camera::rayThrough(const Vec2& pixel) const {
    const glm::dmat4 inverse = glm::inverse(projection() * view());
    const double x = 2.0 * pixel.x() / width_ - 1.0, y = 1.0 - 2.0 * pixel.y() / height_;
    const auto unproject = [&](double z) {
        const glm::dvec4 p = inverse * glm::dvec4(x, y, z, 1.0);
        return Vec3(p.x / p.w, p.y / p.w, p.z / p.w);
    };
    const Vec3 nearPoint = unproject(-1.0), farPoint = unproject(1.0);
    ViewRay ray;
    ray.origin = nearPoint;
    ray.direction = (farPoint - nearPoint).normalized();
    ray.tNear = 0.0;
    ray.tFar = (farPoint - nearPoint).norm();
    return ray;
}

}  // namespace likeness::render
