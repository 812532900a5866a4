// Orthographic skull projections (seed 000, section III.A: "the skull 3D image is projected on the front,
// right and left planes ... an inverse transformation is applied over them to recover the whole 3D image").
// The inverse transformation of an orthographic view is the view ray through the image point: its first hit
// on the skull is the back-projected landmark.
#include "forensic/skull_projection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace likeness::forensic {

const char* projectionViewName(ProjectionView view) {
    switch (view) {
        case ProjectionView::Front: return "front";
        case ProjectionView::Left: return "left";
        case ProjectionView::Right: return "right";
        case ProjectionView::Below: return "below";
    }
    return "?";
}

ProjectionView parseProjectionView(const std::string& name) {
    for (ProjectionView v : {ProjectionView::Front, ProjectionView::Left, ProjectionView::Right, ProjectionView::Below})
        if (name == projectionViewName(v)) return v;
    throw Error("projection view \"" + name + "\": expected front, left, right or below");
}

SkullProjection::SkullProjection(const SkullModel& skull, const AnatomicalFrame& frame, ProjectionView view,
                                 const SkullProjectionOptions& options)
    : skull_(skull), frame_(frame), view_(view), pixel_(options.pixelMm) {
    if (!(pixel_ > 0.0)) throw Error("skull projection: the pixel size must be positive");
    switch (view) {
        case ProjectionView::Front: direction_ = -Vec3::UnitZ(), up_ = Vec3::UnitY(); break;
        case ProjectionView::Left: direction_ = -Vec3::UnitX(), up_ = Vec3::UnitY(); break;
        case ProjectionView::Right: direction_ = Vec3::UnitX(), up_ = Vec3::UnitY(); break;
        case ProjectionView::Below: direction_ = Vec3::UnitY(), up_ = Vec3::UnitZ(); break;
    }
    right_ = direction_.cross(up_);
    double uLo = std::numeric_limits<double>::infinity(), uHi = -uLo, vLo = uLo, vHi = -uLo, dLo = uLo;
    for (const Vec3& p : skull.mesh().positions) {
        const Vec3 q = frame_.toLocal(p);
        uLo = std::min(uLo, right_.dot(q)), uHi = std::max(uHi, right_.dot(q));
        vLo = std::min(vLo, up_.dot(q)), vHi = std::max(vHi, up_.dot(q));
        dLo = std::min(dLo, direction_.dot(q));
    }
    if (!std::isfinite(uLo)) throw Error("skull projection: the skull has no vertices");
    planeOffset_ = dLo - options.marginMm;
    u0_ = uLo - options.marginMm;
    v1_ = vHi + options.marginMm;
    width_ = int(std::ceil((uHi - uLo + 2 * options.marginMm) / pixel_)) + 1;
    height_ = int(std::ceil((vHi - vLo + 2 * options.marginMm) / pixel_)) + 1;
    std::vector<raycast::Ray> rays(std::size_t(width_) * height_);
    const Vec3 dir = frame_.rotation.transpose() * direction_;
    for (int r = 0; r < height_; ++r)
        for (int c = 0; c < width_; ++c) {
            const Vec2 uv = uvOf(c, r);
            raycast::Ray& ray = rays[std::size_t(r) * width_ + c];
            ray.origin = frame_.toSkull(uv.x() * right_ + uv.y() * up_ + planeOffset_ * direction_);
            ray.direction = dir;
        }
    const std::vector<raycast::Hit> hits = skull.scene().intersect(rays);
    depth_.resize(hits.size());
    shade_.resize(hits.size());
    for (std::size_t i = 0; i < hits.size(); ++i) {
        depth_[i] = hits[i].hit ? float(hits[i].distance) : std::numeric_limits<float>::quiet_NaN();
        shade_[i] = hits[i].hit ? float(std::abs(hits[i].normal.dot(dir))) : 0.0f;
    }
}

Vec2 SkullProjection::project(const Vec3& skullPoint) const {
    const Vec3 q = frame_.toLocal(skullPoint);
    return {right_.dot(q), up_.dot(q)};
}

Vec2 SkullProjection::pixelOf(const Vec2& uv) const { return {(uv.x() - u0_) / pixel_, (v1_ - uv.y()) / pixel_}; }

Vec2 SkullProjection::uvOf(double column, double row) const { return {u0_ + column * pixel_, v1_ - row * pixel_}; }

double SkullProjection::depth(int column, int row) const {
    if (column < 0 || row < 0 || column >= width_ || row >= height_) return std::numeric_limits<double>::quiet_NaN();
    return depth_[std::size_t(row) * width_ + column];
}

std::optional<Vec3> SkullProjection::backProject(const Vec2& uv) const {
    raycast::Ray ray;
    ray.origin = frame_.toSkull(uv.x() * right_ + uv.y() * up_ + planeOffset_ * direction_);
    ray.direction = frame_.rotation.transpose() * direction_;
    const raycast::Hit h = skull_.scene().intersect(ray);
    if (!h.hit) return std::nullopt;
    return h.point;
}

namespace {

// 3 × 5 digits and a minus sign, rows from the top, bit 2 the left column.
constexpr std::array<std::array<int, 5>, 11> kGlyphs{{
    {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1}, {7, 4, 7, 1, 7},
    {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7}, {0, 0, 7, 0, 0},
}};

void put(RgbImage& im, int x, int y, std::array<std::uint8_t, 3> c) {
    if (x < 0 || y < 0 || x >= im.width || y >= im.height) return;
    std::uint8_t* p = &im.rgb[(std::size_t(y) * im.width + x) * 3];
    p[0] = c[0], p[1] = c[1], p[2] = c[2];
}

// Draws the integer `value` with its top-left corner at (x, y), glyphs scaled by 2.
void text(RgbImage& im, int x, int y, int value, std::array<std::uint8_t, 3> c) {
    const std::string s = std::to_string(value);
    for (char ch : s) {
        const auto& g = kGlyphs[ch == '-' ? 10 : ch - '0'];
        for (int r = 0; r < 5; ++r)
            for (int k = 0; k < 3; ++k)
                if (g[r] >> (2 - k) & 1)
                    for (int dy = 0; dy < 2; ++dy)
                        for (int dx = 0; dx < 2; ++dx) put(im, x + 2 * k + dx, y + 2 * r + dy, c);
        x += 8;
    }
}

}  // namespace

RgbImage SkullProjection::image(double gridMm, const std::vector<Vec2>& marks) const {
    RgbImage im;
    im.width = width_;
    im.height = height_;
    im.rgb.assign(std::size_t(width_) * height_ * 3, 0);
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (float d : depth_)
        if (!std::isnan(d)) lo = std::min(lo, d), hi = std::max(hi, d);
    for (int r = 0; r < height_; ++r)
        for (int c = 0; c < width_; ++c) {
            const float d = depth_[std::size_t(r) * width_ + c];
            if (std::isnan(d)) continue;
            // head-on light, dimmed with depth so that holes and overhangs read
            const double t = hi > lo ? (d - lo) / (hi - lo) : 0.0;
            const double light = 0.25 + 0.75 * shade_[std::size_t(r) * width_ + c];
            const auto g = std::uint8_t(std::lround(std::clamp(255.0 * light * (1.0 - 0.55 * t), 0.0, 255.0)));
            // side views: bone beyond the mid-sagittal plane (the far side) tinted blue
            const bool far = (view_ == ProjectionView::Left || view_ == ProjectionView::Right) && planeOffset_ + d > 0.0;
            if (far) put(im, c, r, {std::uint8_t(g * 0.6), std::uint8_t(g * 0.7), g});
            else put(im, c, r, {g, g, g});
        }
    overlay(im, gridMm, marks);
    return im;
}

RgbImage SkullProjection::section(double offsetMm, double gridMm, const std::vector<Vec2>& marks) const {
    if (!skull_.closed()) throw Error("skull section: the skull mesh is not closed, so its inside is not defined");
    RgbImage im;
    im.width = width_;
    im.height = height_;
    im.rgb.assign(std::size_t(width_) * height_ * 3, 0);
    for (int r = 0; r < height_; ++r)
        for (int c = 0; c < width_; ++c) {
            const Vec2 uv = uvOf(c, r);
            if (skull_.scene().isInside(frame_.toSkull(uv.x() * right_ + uv.y() * up_ + offsetMm * direction_)))
                put(im, c, r, {225, 225, 225});
        }
    overlay(im, gridMm, marks);
    return im;
}

void SkullProjection::overlay(RgbImage& im, double gridMm, const std::vector<Vec2>& marks) const {
    if (gridMm > 0) {
        // every 5th line labelled, or every 10 mm on a fine grid
        const auto labelled = [&](int k) {
            return gridMm < 10.0 ? std::abs(std::remainder(k * gridMm, 10.0)) < 1e-6 : k % 5 == 0;
        };
        const int n0 = int(std::ceil(u0_ / gridMm)), n1 = int(std::floor(uvOf(width_ - 1, 0).x() / gridMm));
        for (int k = n0; k <= n1; ++k) {
            const int c = int(std::lround(pixelOf({k * gridMm, 0}).x()));
            const bool major = k % 5 == 0;
            const std::array<std::uint8_t, 3> col =
                k == 0 ? std::array<std::uint8_t, 3>{0, 200, 255}
                       : (major ? std::array<std::uint8_t, 3>{0, 150, 0} : std::array<std::uint8_t, 3>{0, 90, 0});
            for (int r = 0; r < height_; r += major ? 1 : 2) put(im, c, r, col);
            if (labelled(k)) text(im, c + 2, 2, int(std::lround(k * gridMm)), {255, 255, 0});
        }
        const int m0 = int(std::ceil(uvOf(0, height_ - 1).y() / gridMm)), m1 = int(std::floor(v1_ / gridMm));
        for (int k = m0; k <= m1; ++k) {
            const int r = int(std::lround(pixelOf({0, k * gridMm}).y()));
            const bool major = k % 5 == 0;
            const std::array<std::uint8_t, 3> col =
                k == 0 ? std::array<std::uint8_t, 3>{0, 200, 255}
                       : (major ? std::array<std::uint8_t, 3>{0, 150, 0} : std::array<std::uint8_t, 3>{0, 90, 0});
            for (int c = 0; c < width_; c += major ? 1 : 2) put(im, c, r, col);
            if (labelled(k)) text(im, 2, r + 2, int(std::lround(k * gridMm)), {255, 255, 0});
        }
    }
    for (const Vec2& m : marks) {
        const Vec2 p = pixelOf(m);
        const int x = int(std::lround(p.x())), y = int(std::lround(p.y()));
        for (int k = -4; k <= 4; ++k) put(im, x + k, y, {255, 0, 0}), put(im, x, y + k, {255, 0, 0});
    }
}

}  // namespace likeness::forensic
