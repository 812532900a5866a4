#pragma once
// Scalp dowels over the cranial vault. The standard catalogues stop at the brow and the ear, so the
// template alone decides the vault, and a skull rounder or longer than the generic head pokes through
// it. Samples of the aligned head above the brow–ear line are cast inward onto the skull; each hit
// becomes a dowel along the skull's stable normal whose depth is the scalp thickness where the head
// lies closer to the bone than that (or inside it), and the head's own distance where it is farther
// out, so the dowel only lifts the scalp off the bone and otherwise holds the template's shape.

#include <vector>

#include "forensic/dowel.h"
#include "forensic/skull_model.h"
#include "spline/hierarchical_surface.h"

namespace likeness::methods {

struct VaultDowelOptions {
    double scalpMm = 5.5;       // soft tissue over the vault (scalp, adult), mm
    double spacingMm = 18.0;    // distance between samples on the head
    double clearanceMm = 15.0;  // no vault dowel within this of a standard or extra dowel's tip
    double searchOutMm = 30.0;  // the skull is searched from this far outside the head ...
    double searchInMm = 40.0;   // ... to this far inside it, along the head's normal
    double maxTurnDeg = 50.0;   // a hit whose skull normal turns more than this from the head's is dropped
    double normalRadiusMm = 6.0;
};

struct VaultDowelReport {
    int candidates = 0;     // head samples in the vault region away from other dowels
    int droppedNoBone = 0;  // no skull along the search line (missing bone, the foramen magnum)
    int droppedTurned = 0;  // skull found, but facing away from the head
};

// `head`: the aligned template. `vaultFromV`: the head parameter v where the vault begins (the brow–ear
// line); `avoid`: tips of the dowels already fitted. Returns dowels with set "vault", their depth set
// as described above and their (u,v) the sample's.
std::vector<forensic::Dowel> generateVaultDowels(const forensic::SkullModel& skull,
                                                 const spline::HierarchicalSurface& head, double vaultFromV,
                                                 const std::vector<Vec3>& avoid, const VaultDowelOptions& options,
                                                 VaultDowelReport* report = nullptr);

// The brow–ear line for a set of dowel parameters: the highest v of the dowels standing a quarter turn
// or more around the head from the face's centre (the ear-level landmarks). Falls back to the highest v
// of all when no dowel stands that far round. `uvs` must not be empty.
double vaultStartV(const std::vector<Vec2>& uvs);

}  // namespace likeness::methods
