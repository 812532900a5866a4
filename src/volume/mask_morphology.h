#pragma once
// Binary morphology on voxel masks: with a cuboid structuring element given in mm (half-widths
// round(radius / spacing) voxels per axis, so anisotropic CT voxels get the same physical size; cheap),
// or with an exact Euclidean ball; and hole filling. Beyond the grid counts as outside.

#include "volume/voxel_mask.h"

namespace likeness::volume {

// Half-widths in voxels of a cuboid of half-size `radiusMm` on a grid of `spacing` (mm); at most 254.
Vec3i cuboidHalfWidths(const Vec3& spacing, double radiusMm);

// Keeps the voxels whose whole cuboid neighbourhood (half-widths `w`) is inside. Three separable
// passes, O(#voxels) each, multithreaded.
VoxelMask erodeMask(const VoxelMask& mask, const Vec3i& w);

// Sets every voxel whose cuboid neighbourhood (half-widths `w`) holds an inside voxel.
VoxelMask dilateMask(const VoxelMask& mask, const Vec3i& w);

// Exact Euclidean versions with a ball of `radiusMm` on a grid of `spacing` (mm), from the squared
// distance transform (Felzenszwalb & Huttenlocher 2012, separable lower envelopes of parabolas):
// erosion keeps voxels farther than the radius from every outside voxel (and the grid border),
// dilation sets voxels within the radius of an inside voxel. O(#voxels), one float per voxel.
VoxelMask erodeBall(const VoxelMask& mask, const Vec3& spacing, double radiusMm);
VoxelMask dilateBall(const VoxelMask& mask, const Vec3& spacing, double radiusMm);

// Fills every cavity: outside voxels not 6-connected to the grid border become inside. Returns the
// number of voxels filled. O(#voxels).
std::size_t fillHoles(VoxelMask& mask);

// The same in each k-slice alone (4-connected to the slice border): closes airways, sinuses and
// the mouth where they open to the outside only through other slices. Returns the voxels filled.
std::size_t fillSliceHoles(VoxelMask& mask);

}  // namespace likeness::volume
