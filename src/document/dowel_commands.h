#pragma once
// Commands of step 2, Dowels: placing catalogue landmarks, dragging and turning dowels, their depths,
// extra dowels and data sets. Dowels are addressed by their index in Project::dowels. Every point given
// is snapped to the closest point of the skull; a point farther than 5 mm from it misses the skull (Error).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/command.h"
#include "forensic/dowel.h"
#include "forensic/rhine_placement.h"

namespace likeness::document {

// Places landmark `name` of the project's catalogue at `skullPoint` (re-placing it when it stands
// already: its direction returns to the skull normal, its depth and set stay). New dowels keep
// catalogue order. Throws Error for a name the catalogue lacks.
std::unique_ptr<Command> placeDowel(const std::string& name, const Vec3& skullPoint);

// Moves dowel `index` to `skullPoint`. Successive moves of one dowel with the same non-zero `drag` id
// (one mouse drag) merge into one undo step.
std::unique_ptr<Command> moveDowel(std::size_t index, const Vec3& skullPoint, std::uint64_t drag = 0);

// Turns dowel `index` to `direction` (normalised; Error for a zero or non-finite vector). Merges like
// moveDowel for a gizmo drag.
std::unique_ptr<Command> setDowelDirection(std::size_t index, const Vec3& direction, std::uint64_t drag = 0);
// Returns dowel `index` to the stable skull normal at its base.
std::unique_ptr<Command> resetDowelDirection(std::size_t index);

// The direction `tiltDeg` away from the skull normal at dowel `index`'s base, turned `azimuthDeg` about
// that normal from the skull's up (Project::orientation, else +Z) projected onto the tangent plane.
Vec3 dowelDirectionFromAngles(const Document& document, std::size_t index, double tiltDeg, double azimuthDeg);
// The inverse: (tilt, azimuth) in degrees of dowel `index`'s current direction.
std::array<double, 2> dowelAngles(const Document& document, std::size_t index);

// A depth typed by hand (mm, >= 0), or, with nullopt, the chosen table's value again (Error for an
// unnamed dowel, which has no table row).
std::unique_ptr<Command> setDowelDepth(std::size_t index, std::optional<double> depthMm);

// An unnamed dowel at `skullPoint` with a depth by hand, in data set "standard"; direction: the skull
// normal unless given.
std::unique_ptr<Command> addExtraDowel(const Vec3& skullPoint, double depthMm,
                                       std::optional<Vec3> direction = std::nullopt);
std::unique_ptr<Command> removeDowel(std::size_t index);

// The automatic placement of Rhine's landmarks on the document's skull (forensic::placeRhineDowels), in the
// frame of the project's orientation (else the skull file's axes), oriented to the Frankfurt horizontal
// found on the skull and then tilted by `frankfurtTiltDeg` (the user's correction). Seconds on a CT skull:
// run it off the UI thread. Throws Error for another catalogue or a rule that finds no bone.
forensic::DowelSet automaticDowels(const Document& document, double frankfurtTiltDeg,
                                   forensic::RhinePlacementReport* report = nullptr);

// The catalogue's dowels where the automatic placement put them (`placed`, from forensic::placeRhineDowels on
// this document's skull, computed off the UI thread): each named dowel of `placed` is placed (re-placed when
// it stands already: its direction returns to the skull normal, its typed depth and data set stay); other
// dowels are kept. Error for a catalogue other than the placement's, or a name the catalogue lacks.
std::unique_ptr<Command> placeAutomatically(const forensic::DowelSet& placed);

// Puts dowels into data set `set` (non-empty); fit plans bind data sets to levels ("extra": the soft set
// of the generated extra dowels).
std::unique_ptr<Command> assignDataSet(const std::vector<std::size_t>& indices, const std::string& set);

}  // namespace likeness::document
