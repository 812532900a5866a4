// CPU snapshot renderer: one orthographic ray per pixel and mesh through RayScene, the hits composited
// front to back, analytic spheres and cylinders for markers.
#include "cli/snapshot_render.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "core/error.h"
#include "raycast/ray_scene.h"

namespace likeness::cli {
namespace {

struct View {
    Vec3 forward, up;
};

View viewNamed(const std::string& name) {
    if (name == "front") return {{0, 0, -1}, {0, 1, 0}};
    if (name == "back") return {{0, 0, 1}, {0, 1, 0}};
    if (name == "left") return {{-1, 0, 0}, {0, 1, 0}};
    if (name == "right") return {{1, 0, 0}, {0, 1, 0}};
    if (name == "top") return {{0, -1, 0}, {0, 0, 1}};
    if (name == "bottom") return {{0, 1, 0}, {0, 0, 1}};
    if (name == "oblique") return {Vec3(-1, 0, -1).normalized(), {0, 1, 0}};
    throw Error("unknown view '" + name + "' (front, back, left, right, top, bottom, oblique)");
}

constexpr std::array<std::array<double, 3>, 6> kPalette{{{0.90, 0.86, 0.76},    // bone
                                                         {0.86, 0.62, 0.52},    // skin
                                                         {0.45, 0.62, 0.90},    // blue
                                                         {0.55, 0.82, 0.50},    // green
                                                         {0.85, 0.75, 0.35},    // ochre
                                                         {0.75, 0.55, 0.85}}};  // violet

struct Layer {
    double t = std::numeric_limits<double>::infinity();
    Vec3 normal = Vec3::Zero();
    std::array<double, 3> color{};
    double alpha = 1.0;
};

bool clipped(const std::optional<ClipPlane>& clip, const Vec3& p) {
    if (!clip) return false;
    return clip->keepBelow ? p[clip->axis] > clip->value : p[clip->axis] < clip->value;
}

// Nearest t > 0 where the ray meets the sphere, or infinity.
double hitSphere(const Vec3& o, const Vec3& d, const Vec3& c, double r, Vec3& n) {
    const Vec3 oc = o - c;
    const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - r * r);
    if (disc < 0) return std::numeric_limits<double>::infinity();
    const double t = -b - std::sqrt(disc);
    if (t <= 0) return std::numeric_limits<double>::infinity();
    n = (o + t * d - c).normalized();
    return t;
}

// Nearest t > 0 where the ray meets the side of the capped-off cylinder from a to b, or infinity.
double hitCylinder(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, double r, Vec3& n) {
    const Vec3 axis = b - a;
    const double len = axis.norm();
    if (len <= 0) return std::numeric_limits<double>::infinity();
    const Vec3 w = axis / len;
    const Vec3 dp = d - d.dot(w) * w, op = (o - a) - (o - a).dot(w) * w;
    const double A = dp.squaredNorm(), B = 2 * dp.dot(op), C = op.squaredNorm() - r * r;
    const double disc = B * B - 4 * A * C;
    if (A <= 1e-18 || disc < 0) return std::numeric_limits<double>::infinity();
    const double t = (-B - std::sqrt(disc)) / (2 * A);
    if (t <= 0) return std::numeric_limits<double>::infinity();
    const Vec3 p = o + t * d;
    const double s = (p - a).dot(w);
    if (s < 0 || s > len) return std::numeric_limits<double>::infinity();
    n = ((p - a) - s * w).normalized();
    return t;
}

}  // namespace

RgbImage renderSnapshot(const std::vector<mesh::TriangleMesh>& meshes, const std::vector<SnapshotMarker>& markers,
                        const SnapshotOptions& options) {
    std::vector<View> views;
    for (const std::string& name : options.views) views.push_back(viewNamed(name));
    if (views.empty()) throw Error("no view to render");

    // Frame: the bounding sphere of every mesh and marker, the same for every tile.
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    std::vector<raycast::RayScene> scenes;
    std::vector<std::vector<Vec3>> normals;
    for (const mesh::TriangleMesh& m : meshes) {
        if (m.faceCount() == 0) continue;
        scenes.emplace_back(m);
        mesh::TriangleMesh copy;
        copy.positions = m.positions;
        copy.faces = m.faces;
        if (m.normals.size() == m.positions.size()) {
            normals.push_back(m.normals);
        } else {
            copy.computeVertexNormals();
            normals.push_back(copy.normals);
        }
        for (const Vec3& p : m.positions) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    }
    for (const SnapshotMarker& mk : markers) {
        lo = lo.cwiseMin(mk.base);
        hi = hi.cwiseMax(mk.base);
        if (mk.tip) {
            lo = lo.cwiseMin(*mk.tip);
            hi = hi.cwiseMax(*mk.tip);
        }
    }
    if (scenes.empty() && markers.empty()) throw Error("nothing to render: no faces and no markers");
    const Vec3 centre = 0.5 * (lo + hi);
    const double radius = std::max(0.5 * (hi - lo).norm(), 1e-3) * 1.02;

    const int tile = std::max(16, options.tileSize);
    RgbImage image;
    image.width = tile * static_cast<int>(views.size());
    image.height = tile;
    image.rgb.assign(static_cast<std::size_t>(image.width) * image.height * 3, 0);

    const std::vector<const mesh::TriangleMesh*> drawn = [&] {
        std::vector<const mesh::TriangleMesh*> v;
        for (const mesh::TriangleMesh& m : meshes)
            if (m.faceCount() > 0) v.push_back(&m);
        return v;
    }();
    std::vector<double> meshAlpha(drawn.size(), 1.0);
    for (std::size_t i = 0, k = 0; i < meshes.size(); ++i) {
        if (meshes[i].faceCount() == 0) continue;
        if (i < options.seeThrough.size() && options.seeThrough[i]) meshAlpha[k] = 0.4;
        ++k;
    }

    tbb::parallel_for(0, image.height, [&](int row) {
        std::vector<Layer> layers;
        for (int col = 0; col < image.width; ++col) {
            const View& view = views[col / tile];
            const Vec3 right = view.forward.cross(view.up).normalized();
            const Vec3 up = right.cross(view.forward).normalized();
            const double x = (2.0 * ((col % tile) + 0.5) / tile - 1.0) * radius;
            const double y = (1.0 - 2.0 * (row + 0.5) / tile) * radius;
            const Vec3 origin = centre + x * right + y * up - 2.0 * radius * view.forward;
            const Vec3& d = view.forward;
            layers.clear();
            for (std::size_t s = 0; s < scenes.size(); ++s) {
                raycast::Ray ray;
                ray.origin = origin;
                ray.direction = d;
                ray.tFar = 4.0 * radius;
                raycast::Hit hit;
                if (options.clip) {
                    for (const raycast::Hit& h : scenes[s].intersectAll(ray))
                        if (!clipped(options.clip, h.point)) {
                            hit = h;
                            break;
                        }
                } else {
                    hit = scenes[s].intersect(ray);
                }
                if (!hit.hit) continue;
                const Vec3i& f = drawn[s]->faces[hit.face];
                const double b1 = hit.barycentric.x(), b2 = hit.barycentric.y();
                Vec3 n = (1 - b1 - b2) * normals[s][f[0]] + b1 * normals[s][f[1]] + b2 * normals[s][f[2]];
                if (n.squaredNorm() < 1e-20) n = hit.normal;
                Layer layer;
                layer.t = hit.distance;
                layer.normal = n.normalized();
                layer.color = kPalette[s % kPalette.size()];
                layer.alpha = meshAlpha[s];
                layers.push_back(layer);
            }
            for (const SnapshotMarker& mk : markers) {
                Vec3 n;
                const std::array<double, 3> base{mk.color[0] / 255.0, mk.color[1] / 255.0, mk.color[2] / 255.0};
                double t = hitSphere(origin, d, mk.base, options.markerRadius, n);
                if (t < std::numeric_limits<double>::infinity()) layers.push_back({t, n, base, 1.0});
                if (!mk.tip) continue;
                t = hitCylinder(origin, d, mk.base, *mk.tip, 0.4 * options.markerRadius, n);
                if (t < std::numeric_limits<double>::infinity()) layers.push_back({t, n, {0.95, 0.85, 0.30}, 1.0});
                t = hitSphere(origin, d, *mk.tip, 0.7 * options.markerRadius, n);
                if (t < std::numeric_limits<double>::infinity()) layers.push_back({t, n, {0.20, 0.80, 0.30}, 1.0});
            }
            std::sort(layers.begin(), layers.end(), [](const Layer& a, const Layer& b) { return a.t < b.t; });
            // Background: a dark vertical gradient.
            const double g = 0.16 + 0.10 * row / image.height;
            std::array<double, 3> out{0, 0, 0};
            double remaining = 1.0;
            for (const Layer& layer : layers) {
                // Headlight: two-sided Lambert plus ambient, so back faces seen through holes stay visible.
                const double lambert = std::abs(layer.normal.dot(d));
                const double shade = 0.18 + 0.82 * lambert;
                for (int c = 0; c < 3; ++c) out[c] += remaining * layer.alpha * shade * layer.color[c];
                remaining *= 1.0 - layer.alpha;
                if (remaining <= 1e-3) break;
            }
            for (int c = 0; c < 3; ++c) out[c] += remaining * g;
            std::uint8_t* px = &image.rgb[(static_cast<std::size_t>(row) * image.width + col) * 3];
            for (int c = 0; c < 3; ++c)
                px[c] = static_cast<std::uint8_t>(std::clamp(std::lround(255.0 * out[c]), 0L, 255L));
        }
    });
    return image;
}

}  // namespace likeness::cli
