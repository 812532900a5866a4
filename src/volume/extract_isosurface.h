#pragma once
// Isosurface extraction by marching tetrahedra: a watertight, consistently oriented triangle mesh
// of the level set {value = isoValue} of a Volume, in world coordinates (mm).
//
// The "inside" is {value >= isoValue}; triangles run counter-clockwise seen from outside, so face
// normals point toward lower values (out of bone, out of the head) and signedVolume() of a closed
// result is the inside volume. The mesh is a closed 2-manifold wherever the inside stays clear of
// the grid border; where it touches the border the surface is open there (or capped with
// closeBorders). NaN voxels count as outside.

#include "mesh/triangle_mesh.h"
#include "volume/volume.h"
#include "volume/voxel_mask.h"

namespace likeness::volume {

struct IsosurfaceOptions {
    double isoValue = 0.0;      // level, in the volume's value units
    bool closeBorders = false;  // treat everything beyond the grid as outside, capping the surface there
    bool normals = false;       // also fill TriangleMesh::normals (area-weighted face normals)
    // When set (same dims as the volume): the inside is exactly the mask. Voxels in the mask count as
    // at least isoValue + maskMargin (filled holes), voxels outside it as at most isoValue - maskMargin
    // (a dropped table or sheet); elsewhere the CT values keep the surface sub-voxel accurate.
    const VoxelMask* mask = nullptr;
    float maskMargin = 1.0f;
};

// Cost: one pass over all voxels (multithreaded over z-slabs), plus O(output) work; closeBorders and
// mask work plane by plane, without a copy of the volume.
// Each cube is split into six tetrahedra around its (0,0,0)-(1,1,1) diagonal, identically in every
// cube, so neighbouring cells agree on shared faces and no ambiguous cases arise; each crossed grid
// edge yields one vertex, shared by every triangle using it.
mesh::TriangleMesh extractIsosurface(const Volume& volume, const IsosurfaceOptions& options = {});

}  // namespace likeness::volume
