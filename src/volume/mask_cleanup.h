#pragma once
// Cleanup of thresholded CT masks before surface extraction: keep the skull (its large components),
// drop the scanner table, head holders, wrapping sheets and streak fragments; make the skin one closed
// outer surface. Thin structures are told apart by thickness: an erosion of radius r (mm) removes
// everything thinner than about 2r (a cuboid for the bone test, an exact ball for the skin opening).

#include <cstddef>

#include "volume/voxel_mask.h"

namespace likeness::volume {

struct BoneCleanupOptions {
    // Half-size (mm) of the thickness test: a component's core is what survives erosion by it.
    // Table plates, sheets and head-holder shells have no or little core. 0 = use whole sizes. When the
    // radius spans two voxels or more on every axis, the test runs at half resolution (eight times less work).
    double coreRadius = 1.5;
    // Keep every component whose core is at least this share of the largest core (cranium,
    // mandible, vertebrae; not loose streak fragments or table plates).
    double minCoreShare = 0.02;
};

struct SkinCleanupOptions {
    // Radius (mm) of the Euclidean ball opening that cuts thin sheets, table plates and head holders
    // where they touch the head: the largest component of the eroded mask is the head's core.
    double openingRadius = 3.0;
    // Extra reach (mm) beyond the opening radius when growing the core back inside the original mask
    // (so the skin keeps its detail); a sheet touching the head keeps a stub about this long.
    double restoreMargin = 1.0;
    bool fillHoles = true;       // fill the cavities (airways, sinuses, streak holes) in 3D
    bool fillSliceHoles = true;  // and in each k-slice (axial for CT), where they open to the outside elsewhere
};

struct CleanupReport {
    std::size_t components = 0;  // 26-connected components of the thresholded mask
    std::size_t kept = 0;        // components (or cores) kept
    std::size_t voxelsBefore = 0, voxelsAfter = 0;
    std::size_t filled = 0;  // voxels added by hole filling
};

// Keeps the components of `mask` with a large enough core. `spacing` is the voxel size (mm).
CleanupReport cleanBoneMask(VoxelMask& mask, const Vec3& spacing, const BoneCleanupOptions& options = {});

// Keeps the head: opening, largest core, regrowth inside the original mask, hole filling.
CleanupReport cleanSkinMask(VoxelMask& mask, const Vec3& spacing, const SkinCleanupOptions& options = {});

}  // namespace likeness::volume
