#pragma once
// Commands on the case as a whole: the skull (step 1) and its orientation, the template head and landmark
// catalogue, the fit plan (step 3), the depth tables and variants (step 5), the ground truth (step 6), the
// export settings (step 7) and the current step. Each validates what it is given (reads the file, resolves
// the table) and throws Error with the document unchanged when it cannot be used.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/command.h"

namespace likeness::document {

// ===== Skull =====
// Loads a skull mesh (any supported format; `scale` converts its units to mm), optionally recording the
// CT it was segmented from. Dowels keep their positions.
std::unique_ptr<Command> loadSkull(const project::SkullSource& source);
// Orients the skull: `front` (where the face looks) and `up` (towards the crown) in skull coordinates; up
// is made orthogonal to front. Error when either is zero or they are parallel.
std::unique_ptr<Command> orientSkull(const Vec3& front, const Vec3& up);
// The orientation the placed landmarks give (evaluation::FaceRegion's frame: anterior and up), or nullopt
// when the landmarks it needs are not all placed.
std::optional<project::SkullOrientation> orientationFromLandmarks(const Document& document);

// ===== Template and catalogue =====
std::unique_ptr<Command> setTemplate(const std::string& path);
// The landmark catalogue (rhine, manhein, helmer or a user catalogue in assets/landmarks/).
std::unique_ptr<Command> setLandmarkSet(const std::string& name);

// ===== Fit =====
// Replaces the fit plan. Error for a DF outside (0, 1] or a level the template lacks.
std::unique_ptr<Command> setPlan(const project::PlanSpec& plan);
// Tangent-plane fitting on or off.
// The cylinder method's hole outlines (PlanSpec::cylinderOutlines): `points` (at least 3, each on the
// skull within 5 mm, snapped onto it) become one closed outline; Error otherwise, or without a skull.
std::unique_ptr<Command> addCylinderOutline(const std::vector<Vec3>& points);
// Removes outline `index` (0-based); Error for an index the plan lacks.
std::unique_ptr<Command> removeCylinderOutline(std::size_t index);
std::unique_ptr<Command> setTangentFitting(bool on);

// ===== Variants =====
// Chooses the depth tables, one face each, and the active one. Error for an unknown table id (with the
// closest ids), an empty or repeated name, an active name not among them or an unknown fill policy.
std::unique_ptr<Command> setVariants(const project::VariantSet& variants);
// Switches the face shown and sculpted.
std::unique_ptr<Command> setActiveVariant(const std::string& name);
// Adds the artist's own depth-table CSV to the project (its tables become choosable). Error naming the
// file when it cannot be read, breaks the CSV format, or repeats an id already loaded.
std::unique_ptr<Command> addDepthTableFile(const std::string& path);
// Removes one; Error when a variant still uses a table of it.
std::unique_ptr<Command> removeDepthTableFile(const std::string& path);

// ===== Compare, export, steps =====
// The ground-truth skin (nullopt: none).
std::unique_ptr<Command> setGroundTruth(const std::optional<project::MeshSource>& truth);
std::unique_ptr<Command> setExportSettings(const project::ExportSettings& settings);
// Goes to `step` (1..7), first marking the current step complete when `completeCurrent`. Error when a
// step before `step` is not complete (steps unlock in order).
std::unique_ptr<Command> setStep(int step, bool completeCurrent = true);

}  // namespace likeness::document
