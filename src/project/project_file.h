#pragma once
// The project file, "format": "likeness-project/1" (docs/formats.md), units mm:
//   {"format", "units": "mm",
//    "skull": {"mesh", "scale", "ct": {"volume", "bone_threshold", "skin_threshold"?}?} | null,
//    "orientation": {"front": [x,y,z], "up": [x,y,z]} | null,
//    "landmark_set", "dowels": [likeness-dowels/1 entries], "template",
//    "variants": {"tables": [{"name", "table"}], "active", "fill"},
//    "plan": {"steps": [{"level", "df"}], "data_sets": {"<set>": [levels]}, "tangents", "extra_dowels"},
//    "sculpt": {"refined": [{"level", "cells": [[cu,cv]]}], "offsets": [{"level", "points": [[i,j,x,y,z]]}]},
//    "steps": {"current", "complete": [..]}, "truth": {"mesh", "scale"} | null,
//    "export": {"mesh", "turntable_angles", "image_size": [w,h]},
//    "growth"?: {"mesh": {"mesh", "scale"} | null, "landmarks", "weights", "age": {"from", "to"},
//                "original_skull": <skull> | null}}
// The growth part is optional (written only when the Growth workspace was started); its landmarks
// (likeness-growth-landmarks/1) and weights (likeness-growth-weights/1) are files of their own, written
// before the project file and read with it.
// Paths are stored relative to the project file's folder (absolute ones are accepted on load). Doubles
// are written in shortest round-trip form, so load(save(p)) saves the same bytes.

#include <string>

#include "core/json_file.h"
#include "project/project.h"

namespace likeness::project {

inline constexpr const char* kProjectFormat = "likeness-project/1";

// `path` made absolute and normalised (against the current folder), as the project keeps paths in memory.
std::string absolutePath(const std::string& path);

// The folder a project file at `path` resolves its relative paths against (absolute, normalised).
std::string projectFolder(const std::string& path);

// The saved form, paths relative to `folder` (absolute, as projectFolder gives).
Json projectToJson(const Project& project, const std::string& folder);
// The "plan" part alone.
Json planToJson(const PlanSpec& plan);
// The exact text a save writes.
std::string projectText(const Project& project, const std::string& folder);
// Reads the saved form. Errors name `context` (the file) and the field: "<file>: dowels[3].position: ...".
Project projectFromJson(const Json& doc, const std::string& folder, const std::string& context);

// A fresh revision for GrowthLayers (never returned twice in a process).
std::uint64_t nextGrowthRevision();
// Saves the growth part's landmarks and weights to its files (atomically), naming `meshName` (the mesh
// they belong to) in them. Throws Error naming `context` when a file is not named.
void writeGrowthFiles(const GrowthPart& growth, const std::string& context, const std::string& meshName);
// Reads the growth part's landmarks (none is fine: a workspace without landmarks yet) and weights from its files
// (a weights file not written yet leaves the layers empty) and gives the layers a fresh revision. Throws Error
// naming the file.
void readGrowthFiles(GrowthPart& growth);
// Where a project at `projectPath` keeps its growth `kind` ("landmarks", "weights") by default:
// <folder>/<name>.growth-<kind>.json, the name without .likeness.json.
std::string defaultGrowthFile(const std::string& projectPath, const std::string& kind);

// Saves atomically (core/atomic_file.h): a failed write leaves the previous file intact and throws Error.
// The growth files are written first.
void writeProject(const std::string& path, const Project& project);
// Throws Error naming the file for unreadable files, bad JSON, a wrong format, missing or mistyped fields.
Project readProject(const std::string& path);

}  // namespace likeness::project
