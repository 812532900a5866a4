#pragma once
// Commands of the Growth workspace (seed 002, "Craniofacial Growth"): starting it on a skull, the Landmark
// Picker (add, rename, remove a landmark at a vertex; its position at an age), Krayola (brush strokes and
// floods on a landmark's expansion or shift layer, automatic weights), the ages, and handing the grown skull
// to the reconstruction. Landmarks are addressed by name. Each throws Error with the document unchanged when
// the change cannot be made (no Growth workspace, an unknown landmark, a bad file).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "document/command.h"
#include "growth/automatic_weights.h"
#include "growth/weight_brush.h"
#include "raycast/hit.h"

namespace likeness::document {

// The two weight layers of a landmark (seed 002 eq. 1-3): E(v,l) and S(v,l).
enum class WeightLayer { Expansion, Shift };
// "expansion" / "shift".
const char* weightLayerName(WeightLayer layer);

// Starts the Growth workspace on `mesh` (nullopt: the project's skull), replacing what it held: the landmarks
// of `landmarksFile` and the weights of `weightsFile` when named (imported, checked against the mesh; the
// project saves its own copies next to it, never over these files), else none, and `ages` (default: the
// landmarks' first and last keyframe ages, else 6 and 12 years).
std::unique_ptr<Command> startGrowth(const std::optional<project::MeshSource>& mesh,
                                     const std::string& landmarksFile = {}, const std::string& weightsFile = {},
                                     const std::optional<project::GrowthAges>& ages = std::nullopt);

// ===== Landmark Picker =====
// A landmark `name` (non-empty, new) at `vertex` of the mesh to grow, with one keyframe (its vertex at the
// from-age) and empty layers.
std::unique_ptr<Command> addGrowthLandmark(const std::string& name, int vertex);
std::unique_ptr<Command> renameGrowthLandmark(const std::string& name, const std::string& newName);
// Removes the landmark and its layers.
std::unique_ptr<Command> removeGrowthLandmark(const std::string& name);
// The landmark's position (mm) at `age` (a keyframe, replaced when one is within 1e-9 years). Successive
// calls with the same non-zero `drag` id on the same landmark and age merge into one undo step.
std::unique_ptr<Command> setLandmarkPosition(const std::string& name, double age, const Vec3& position,
                                             std::uint64_t drag = 0);

// ===== Krayola =====
// One dab of the brush on `landmark`'s `layer`; successive dabs with the same non-zero `stroke` id on the
// same layer merge into one undo step (one stroke). Undo restores every weight exactly.
std::unique_ptr<Command> paintWeights(const std::string& landmark, WeightLayer layer, const growth::BrushDab& dab,
                                      std::uint64_t stroke = 0);
// Sets every vertex of the layer (masked ones left out) to `value`; 0 clears it.
std::unique_ptr<Command> floodWeights(const std::string& landmark, WeightLayer layer, float value);
// Replaces every layer by growth::automaticWeights for the landmarks (the no-growth mask is kept).
std::unique_ptr<Command> automaticGrowthWeights(const growth::AutoWeightOptions& options);

// ===== Ages and the reconstruction =====
// The ages (years, finite). Merges like setLandmarkPosition for the age slider.
std::unique_ptr<Command> setGrowthAges(const project::GrowthAges& ages, std::uint64_t drag = 0);
// Makes the grown skull the project's skull, so Skull, Dowels and Fit continue on it: writes it to
// <project folder>/<mesh name>.grown-<from>-<to>y.ply (the temporary folder for a project not saved yet),
// keeps the skull it replaces in GrowthPart::originalSkull and as the mesh to grow, and carries the dowels
// along with the growth (each base moves with its closest point of the mesh to grow).
std::unique_ptr<Command> useGrownSkull();

// The vertex of `hit`'s face nearest to its point (the Landmark Picker's click); -1 when nothing was hit.
int nearestVertex(const mesh::TriangleMesh& mesh, const raycast::Hit& hit);

}  // namespace likeness::document
