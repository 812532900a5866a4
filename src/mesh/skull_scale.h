#pragma once
// Plausibility of a skull's size in mm, and the factor that brings a skull stored in other units
// (cm, m, inches, or arbitrary) to mm.

#include "mesh/triangle_mesh.h"

namespace likeness::mesh {

// Every axis of the bounding box lies in [60, 300] mm: true for adult and juvenile skulls, with
// or without the mandible, and false for one in cm, m or inches.
bool plausibleSkullSize(const AxisBox& box);

// The factor (file units -> mm) that maps the largest bounding-box axis to ~200 mm (adult skull
// with mandible: vertex-menton or glabella-opisthocranion, 185-215 mm). A standard unit (1 mm,
// 10 cm, 25.4 in, 1000 m) is returned when it puts the largest axis within 150-250 mm; otherwise
// the exact factor 200 / largest axis. Returns 1 for an empty or flat mesh.
double suggestSkullScale(const TriangleMesh& mesh);

}  // namespace likeness::mesh
