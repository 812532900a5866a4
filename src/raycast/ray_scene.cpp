// Embree 3 scene over one triangle geometry (Wald et al., "Embree: A Kernel Framework for Efficient CPU
// Ray Tracing", SIGGRAPH 2014). Embree answers in float; each answer is refined in double on the face it
// found (triangle_queries.h), so float only decides which face, never the reported numbers.
//
//   nearest hit   rtcIntersect1, then Möller–Trumbore on the hit face;
//   all hits      rtcIntersect1 with a context filter that records every candidate face and rejects it,
//                 so one traversal visits them all; then refine, sort, merge shared-edge duplicates;
//   closest point rtcPointQuery with a callback running Ericson's closest point in double and shrinking
//                 the query radius (slightly padded, since Embree culls with float bounds).
#include "raycast/ray_scene.h"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "core/error.h"
#include "raycast/embree_device.h"
#include "raycast/triangle_queries.h"

namespace likeness::raycast {
namespace {

// Hits closer than this (relative to the larger distance) on faces sharing a vertex are one crossing.
constexpr double kSameDistance = 1e-9;
// isInside() recasts when a crossing lies this close (barycentric) to an edge of its face.
constexpr double kNearEdge = 1e-7;

// Fixed, deliberately irrational-looking directions for isInside(): none along an axis or a diagonal.
constexpr std::array<std::array<double, 3>, 6> kParityDirections = {{{0.5727, 0.6174, 0.5394},
                                                                     {-0.3141, 0.8279, -0.4647},
                                                                     {0.7071, -0.2718, 0.6529},
                                                                     {-0.6021, -0.4142, 0.6823},
                                                                     {0.1732, -0.9189, -0.3541},
                                                                     {-0.8660, 0.2236, -0.4472}}};

// Embree's intersect context followed by our data, so the filter can reach it (the layout Embree's
// tutorials use: the context must come first).
struct CollectContext {
    RTCIntersectContext context;
    std::vector<unsigned>* faces;
};

void collectFilter(const RTCFilterFunctionNArguments* args) {
    assert(args->N == 1);
    if (args->valid[0] == 0) return;
    const auto* ctx = reinterpret_cast<const CollectContext*>(args->context);
    ctx->faces->push_back(RTCHitN_primID(args->hit, args->N, 0));
    args->valid[0] = 0;  // reject, so traversal continues to every other candidate
}

RTCRayHit toEmbree(const Ray& ray) {
    RTCRayHit rh;
    rh.ray.org_x = static_cast<float>(ray.origin.x());
    rh.ray.org_y = static_cast<float>(ray.origin.y());
    rh.ray.org_z = static_cast<float>(ray.origin.z());
    rh.ray.dir_x = static_cast<float>(ray.direction.x());
    rh.ray.dir_y = static_cast<float>(ray.direction.y());
    rh.ray.dir_z = static_cast<float>(ray.direction.z());
    rh.ray.tnear = static_cast<float>(ray.tNear);
    rh.ray.tfar = static_cast<float>(ray.tFar);
    rh.ray.time = 0.0f;
    rh.ray.mask = ~0u;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

// Spreads the low 10 bits of v so that two zero bits follow each one.
std::uint32_t spreadBits(std::uint32_t v) {
    v &= 0x3ffu;
    v = (v | (v << 16)) & 0x030000ffu;
    v = (v | (v << 8)) & 0x0300f00fu;
    v = (v | (v << 4)) & 0x030c30c3u;
    v = (v | (v << 2)) & 0x09249249u;
    return v;
}

// The indices of `points` sorted by their 30-bit Morton code on a 1024³ grid over their bounding box.
std::vector<std::uint32_t> mortonOrder(std::span<const Vec3> points) {
    Vec3 lower = Vec3::Constant(std::numeric_limits<double>::infinity()), upper = -lower;
    for (const Vec3& p : points)
        if (p.allFinite()) {
            lower = lower.cwiseMin(p);
            upper = upper.cwiseMax(p);
        }
    const Vec3 extent = (upper - lower).cwiseMax(Vec3::Constant(1e-300));
    std::vector<std::pair<std::uint32_t, std::uint32_t>> keyed(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::uint32_t code = 0;
        if (points[i].allFinite())
            for (int k = 0; k < 3; ++k) {
                const double t = std::clamp((points[i][k] - lower[k]) / extent[k], 0.0, 1.0);
                code |= spreadBits(static_cast<std::uint32_t>(t * 1023.0)) << k;
            }
        keyed[i] = {code, static_cast<std::uint32_t>(i)};
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::uint32_t> order(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) order[i] = keyed[i].second;
    return order;
}

}  // namespace

struct RayScene::Impl {
    std::vector<Vec3> positions;
    std::vector<Vec3i> faces;
    double magnitude = 1.0;  // largest |coordinate| of the mesh (at least 1 mm): the scale of float rounding
    RTCScene scene = nullptr;

    ~Impl() {
        if (scene) rtcReleaseScene(scene);
    }

    const Vec3& corner(int face, int k) const { return positions[static_cast<std::size_t>(faces[face][k])]; }

    // The hit of `ray` on `face` at ray parameter t with barycentrics (u,v).
    Hit makeHit(const Ray& ray, int face, double t, const Vec2& uv) const {
        Hit h;
        h.hit = true;
        h.distance = t;
        h.face = face;
        h.barycentric = uv;
        h.point = ray.origin + t * ray.direction;
        h.normal = triangleNormal(corner(face, 0), corner(face, 1), corner(face, 2));
        return h;
    }

    // The exact double intersection of `ray` with the plane of `face`, if not parallel.
    std::optional<TriangleRayHit> exactHit(const Ray& ray, int face) const {
        return intersectTriangle(ray.origin, ray.direction, corner(face, 0), corner(face, 1), corner(face, 2), false);
    }

    bool shareVertex(int a, int b) const {
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                if (faces[a][i] == faces[b][j]) return true;
        return false;
    }
};

namespace {

// Closest-point query state, reached from the Embree callback through userPtr.
struct PointQueryState {
    const std::vector<Vec3>* positions;
    const std::vector<Vec3i>* faces;
    Vec3 query;
    double pad;  // absolute slack added to Embree's float radius, mm
    ClosestPoint best;
};

bool closestPointCallback(RTCPointQueryFunctionArguments* args) {
    auto* state = static_cast<PointQueryState*>(args->userPtr);
    const auto face = static_cast<int>(args->primID);
    const Vec3i& f = (*state->faces)[static_cast<std::size_t>(face)];
    const Vec3& p0 = (*state->positions)[static_cast<std::size_t>(f[0])];
    const Vec3& p1 = (*state->positions)[static_cast<std::size_t>(f[1])];
    const Vec3& p2 = (*state->positions)[static_cast<std::size_t>(f[2])];
    const Vec2 uv = closestPointOnTriangle(state->query, p0, p1, p2);
    const Vec3 p = (1.0 - uv.x() - uv.y()) * p0 + uv.x() * p1 + uv.y() * p2;
    const double d = (p - state->query).norm();
    if (d >= state->best.distance) return false;
    state->best = ClosestPoint{p, d, face, uv, triangleNormal(p0, p1, p2)};
    // Shrink the search sphere, padded so float culling cannot drop a face that is closer in double.
    args->query->radius = static_cast<float>(d * (1.0 + 1e-5) + state->pad);
    return true;
}

}  // namespace

RayScene::RayScene(const mesh::TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
    mesh.validate("RayScene");
    if (mesh.faces.empty()) throw Error("RayScene: the mesh has no triangles");
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        if (!mesh.positions[i].allFinite())
            throw Error("RayScene: vertex " + std::to_string(i) + " has a non-finite coordinate");
    if (mesh.faces.size() > std::numeric_limits<unsigned>::max() / 2)
        throw Error("RayScene: too many triangles for Embree (" + std::to_string(mesh.faces.size()) + ")");
    impl_->positions = mesh.positions;
    impl_->faces = mesh.faces;
    for (const Vec3& p : mesh.positions) impl_->magnitude = std::max(impl_->magnitude, p.cwiseAbs().maxCoeff());

    RTCDevice device = detail::embreeDevice();
    detail::throwIfEmbreeError("before building the scene");  // clear anything left on this thread
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                 3 * sizeof(float), mesh.positions.size()));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(unsigned), mesh.faces.size()));
    if (!vertices || !indices) {
        rtcReleaseGeometry(geometry);
        detail::throwIfEmbreeError("allocating buffers");
        throw Error("embree: RTC_ERROR_OUT_OF_MEMORY: no geometry buffers");
    }
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        for (int k = 0; k < 3; ++k) vertices[3 * i + k] = static_cast<float>(mesh.positions[i][k]);
    for (std::size_t i = 0; i < mesh.faces.size(); ++i)
        for (int k = 0; k < 3; ++k) indices[3 * i + k] = static_cast<unsigned>(mesh.faces[i][k]);
    rtcCommitGeometry(geometry);

    impl_->scene = rtcNewScene(device);
    rtcSetSceneFlags(impl_->scene,
                     static_cast<RTCSceneFlags>(RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION));
    rtcAttachGeometry(impl_->scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(impl_->scene);
    detail::throwIfEmbreeError("building the scene of " + std::to_string(mesh.faces.size()) + " triangles");
}

RayScene::~RayScene() = default;
RayScene::RayScene(RayScene&&) noexcept = default;
RayScene& RayScene::operator=(RayScene&&) noexcept = default;

std::size_t RayScene::faceCount() const {
    return impl_->faces.size();
}

Hit RayScene::intersect(const Ray& ray) const {
    assert(ray.tNear >= 0.0 && ray.tNear <= ray.tFar && ray.direction.squaredNorm() > 0.0);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh = toEmbree(ray);
    rtcIntersect1(impl_->scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return Hit{};
    const int face = static_cast<int>(rh.hit.primID);
    // Embree's float answer stands only where the exact test finds the ray parallel to the face.
    if (const auto exact = impl_->exactHit(ray, face)) return impl_->makeHit(ray, face, exact->t, exact->barycentric);
    return impl_->makeHit(ray, face, rh.ray.tfar, Vec2(rh.hit.u, rh.hit.v));
}

std::vector<Hit> RayScene::intersectAll(const Ray& ray) const {
    assert(ray.tNear >= 0.0 && ray.tNear <= ray.tFar && ray.direction.squaredNorm() > 0.0);
    std::vector<unsigned> candidates;
    CollectContext ctx;
    rtcInitIntersectContext(&ctx.context);
    ctx.context.filter = collectFilter;
    ctx.faces = &candidates;
    RTCRayHit rh = toEmbree(ray);
    rtcIntersect1(impl_->scene, &ctx.context, &rh);

    // A face can reach the filter more than once (e.g. from several BVH leaves); keep one of each.
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    std::vector<Hit> hits;
    hits.reserve(candidates.size());
    for (unsigned f : candidates) {
        const int face = static_cast<int>(f);
        const auto exact = impl_->exactHit(ray, face);
        if (!exact || exact->t < ray.tNear || exact->t > ray.tFar) continue;
        hits.push_back(impl_->makeHit(ray, face, exact->t, exact->barycentric));
    }
    std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
        return a.distance < b.distance || (a.distance == b.distance && a.face < b.face);
    });

    // Merge the hits of one crossing through a shared edge or vertex: same distance, faces sharing a
    // vertex. The lowest face index of a group is kept, whatever the order of equal-distance hits.
    std::vector<Hit> merged;
    merged.reserve(hits.size());
    std::size_t begin = 0;
    while (begin < hits.size()) {
        std::size_t end = begin + 1;
        const double tol = kSameDistance * std::max(1.0, std::abs(hits[begin].distance));
        while (end < hits.size() && hits[end].distance - hits[begin].distance <= tol) ++end;
        // Within [begin, end): drop a hit whose face shares a vertex with a kept, lower-index face.
        std::vector<const Hit*> group;
        for (std::size_t i = begin; i < end; ++i) group.push_back(&hits[i]);
        std::sort(group.begin(), group.end(), [](const Hit* a, const Hit* b) { return a->face < b->face; });
        std::vector<const Hit*> kept;
        for (const Hit* h : group) {
            const bool duplicate = std::any_of(kept.begin(), kept.end(),
                                               [&](const Hit* k) { return impl_->shareVertex(k->face, h->face); });
            if (!duplicate) kept.push_back(h);
        }
        std::sort(kept.begin(), kept.end(), [](const Hit* a, const Hit* b) { return a->distance < b->distance; });
        for (const Hit* h : kept) merged.push_back(*h);
        begin = end;
    }
    return merged;
}

std::vector<Hit> RayScene::intersect(std::span<const Ray> rays) const {
    std::vector<Hit> hits(rays.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rays.size(), 256),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t i = r.begin(); i != r.end(); ++i) hits[i] = intersect(rays[i]);
                      });
    return hits;
}

ClosestPoint RayScene::closestPoint(const Vec3& point) const {
    PointQueryState state{&impl_->positions, &impl_->faces, point, 0.0, ClosestPoint{}};
    // Float slack: a few ulps of the coordinates' magnitude (query and vertices are both rounded to float).
    state.pad = 4.0 * std::numeric_limits<float>::epsilon() * std::max(impl_->magnitude, point.cwiseAbs().maxCoeff());
    RTCPointQuery query;
    query.x = static_cast<float>(point.x());
    query.y = static_cast<float>(point.y());
    query.z = static_cast<float>(point.z());
    query.time = 0.0f;
    query.radius = std::numeric_limits<float>::infinity();
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    rtcPointQuery(impl_->scene, &query, &context, closestPointCallback, &state);
    return state.best;
}

std::vector<ClosestPoint> RayScene::closestPoints(std::span<const Vec3> points) const {
    std::vector<ClosestPoint> result(points.size());
    // Queries in Morton (Z-curve) order of their position: neighbours in the order touch the same BVH nodes
    // and faces, which stay in cache. Measured on a 330 k-face mesh: ~6 us per query in a spatially
    // coherent order against ~15 us in random order. Each answer is still closestPoint()'s own.
    const std::vector<std::uint32_t> order = mortonOrder(points);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 256),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t k = r.begin(); k != r.end(); ++k) {
                              const std::size_t i = order[k];
                              result[i] = closestPoint(points[i]);
                          }
                      });
    return result;
}

bool RayScene::isInside(const Vec3& point) const {
    std::size_t crossings = 0;
    for (const auto& d : kParityDirections) {
        Ray ray;
        ray.origin = point;
        ray.direction = Vec3(d[0], d[1], d[2]).normalized();
        const std::vector<Hit> hits = intersectAll(ray);
        crossings = hits.size();
        const bool ambiguous = std::any_of(hits.begin(), hits.end(), [](const Hit& h) {
            const double w = 1.0 - h.barycentric.x() - h.barycentric.y();
            return std::min({h.barycentric.x(), h.barycentric.y(), w}) < kNearEdge;
        });
        if (!ambiguous) break;
    }
    return crossings % 2 == 1;
}

}  // namespace likeness::raycast
