#pragma once
// Fits a closed-crown H-spline head (u around the vertical axis, v from neck to crown) to a head mesh in
// the template frame (mm; +Y up, +Z anterior, +X the subject's left, origin between the ears), by least
// squares over a parameterisation of the mesh, with refined levels over the face.
//
// Parameterisation: sample (u,v) on a grid casts a ray whose outermost mesh hit is its target. For
// v <= neckShare the ray starts on the vertical axis at a height rising linearly from the mesh's lowest
// point to the centre and points coneDegrees below horizontal in the direction of u
// (headRingDirection); above, it starts at the centre and its elevation rises linearly from
// -coneDegrees to +90 deg at the crown. Samples that miss (neck opening, eye holes) have no target.
//
// Each level's fit minimises, over world displacements d of that level's unknowns,
//   (1/N) sum_i |S(u_i,v_i) + sum_k w_ik d_k - p_i|^2
//     + smoothness * (1/Q) sum_q (|h_u D_u(q)|^2 + |h_v D_v(q)|^2) + damping * mean diag * |d|^2,
// a data term, a membrane on a displacement field D (its partials per knot cell, h = cell size, at
// Q = 4 quadrature points per cell) and a tiny Tikhonov term; one sparse LDLT solve per level. D is
// the increment d itself at level 0 and the level's whole contribution (its current world offsets
// plus d) at finer levels, so detail fades smoothly where no data reach. Levels: 0, then `uniformLevels` everywhere,
// then `faceLevels` more over the face. Then the samples are re-parameterised by their closest point on the fitted
// surface (Newton, warm start) and every level refitted, `reparameterisations` times, so that the fit minimises true
// point-to-surface distances.

#include <string>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "spline/hierarchical_surface.h"

namespace likeness::methods {

// The face, for refinement and for the report, as a box in the template frame (mm).
struct FaceBox {
    double minZ = 50.0;    // anterior of the ears' coronal plane by at least this much
    double minY = -125.0;  // from below the chin (menton lies near -105 mm on the default template)
    double maxY = 65.0;    // to the hairline
    bool contains(const Vec3& p) const { return p.z() >= minZ && p.y() >= minY && p.y() <= maxY; }
};

struct HeadMeshFitOptions {
    int cellsU = 16;             // level-0 knot cells around
    int cellsV = 12;             // level-0 knot cells from neck to crown
    int samplesU = 256;          // ray grid around
    int samplesV = 192;          // ray grid rows from neck to crown
    Vec3 centre = Vec3::Zero();  // ray centre (on the vertical axis), template frame, mm
    double coneDegrees = 30.0;   // rays of the neck part point this far below horizontal
    double neckShare = 0.2;      // share of v whose rays start on the axis below the centre
    FaceBox face;
    int uniformLevels = 2;           // levels 1..uniformLevels are refined everywhere
    int faceLevels = 1;              // levels refined over the face beyond those
    double faceMargin = 15.0;        // mm: a cell is refined when its centre is within this of the face box
    double smoothness = 2e-4;        // weight of the membrane term (see above)
    double damping = 1e-9;           // Tikhonov term relative to the mean diagonal
    int reparameterisations = 4;     // closest-point re-parameterisations, each followed by a refit
    double meshSampleSpacing = 2.0;  // mm: spacing of the area samples used to measure mesh->surface
};

// Distances between the fitted surface and the mesh, mm.
struct FitDistances {
    int samples = 0;
    double rms = 0.0, mean = 0.0, max = 0.0;
};

struct HeadFitReport {
    FitDistances meshToSurface;      // area samples of the mesh -> closest point of the surface
    FitDistances meshToSurfaceFace;  // the same, samples inside the face region
    // Tessellation vertices of the surface -> closest point of the mesh, leaving out vertices whose
    // nearest mesh point lies on a boundary edge (over the neck opening or a hole).
    FitDistances surfaceToMesh;
    FitDistances surfaceToMeshFace;
    int rays = 0;               // rays cast
    int fitSamples = 0;         // rays that hit: the targets of the fit
    std::vector<int> unknowns;  // per level
    int reparameterisations = 0;
    double timeMs = 0.0;
};

// A fit sample: the mesh point a ray hit (face, Embree barycentrics) and its final (u,v) on the surface.
struct HeadMeshSample {
    Vec2 uv = Vec2::Zero();
    int face = -1;
    Vec2 barycentric = Vec2::Zero();  // point = (1-b.x-b.y) p0 + b.x p1 + b.y p2
};

struct HeadMeshFit {
    spline::HierarchicalSurface surface;
    HeadFitReport report;
    // The samples the fit ended on: the parameterisation that carries anything else defined on the
    // mesh's vertices (the identity modes) onto the surface.
    std::vector<HeadMeshSample> samples;
};

// Fits a head to `mesh` (already in the template frame, mm). Throws Error when fewer rays hit the mesh
// than there are level-0 unknowns (wrong frame or not a head).
HeadMeshFit fitHeadToMesh(const mesh::TriangleMesh& mesh, const HeadMeshFitOptions& options = {});

// A table of the report (whole head and face, both directions, rms / mean / max).
std::string formatHeadFitReport(const HeadFitReport& report);

}  // namespace likeness::methods
