#pragma once
// JSON form of a hierarchical surface, "format": "likeness-hspline/1" (units mm):
//   {"format", "units": "mm",
//    "domain": {"cells_u", "cells_v", "periodic_u", "closed_crown"},
//    "level0": [[x,y,z], ...]            level-0 unknowns: free control points in storage order,
//                                        then, with a closed crown, pole, ring centre, ring A, ring B,
//    "levels": [{"refined_cells": [[cu,cv], ...],   level-(L-1) cells refined into level L
//                "offsets": [[i, j, x, y, z], ...]}]} non-zero local offsets of level L >= 1
// Doubles are written in shortest round-trip form, so a save/load round trip is exact.

#include <string>

#include "core/json_file.h"
#include "spline/hierarchical_surface.h"

namespace likeness::spline {

inline constexpr const char* kSurfaceFormat = "likeness-hspline/1";

Json surfaceToJson(const HierarchicalSurface& surface);
// `context` (a file name) prefixes errors about missing or malformed fields.
HierarchicalSurface surfaceFromJson(const Json& doc, const std::string& context);

void saveSurface(const std::string& path, const HierarchicalSurface& surface);
HierarchicalSurface loadSurface(const std::string& path);

}  // namespace likeness::spline
