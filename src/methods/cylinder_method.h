#pragma once
// The cylinder-projection reconstruction of seed 001 (section 15.3): a cylinder mesh around the skull,
// denser over the eyes, mouth and chin than at the back; each vertex projected along the line towards the
// cylinder axis onto the skull; then moved by the inverse-square interpolation of the dowels of its side
// (midline and left, or midline and right). Rows below the skull make the neck; vertices whose rays miss
// the bone (the openings of section 15.2) or that lie inside a user outline take their skull point from
// their hit neighbours on the grid. Projection and hole filling depend on the dowel bases only, so a new
// depth set (a variant) only redoes the interpolation.

#include <string>
#include <vector>

#include "forensic/dowel.h"
#include "forensic/skull_model.h"
#include "mesh/triangle_mesh.h"
#include "methods/cylinder_frame.h"
#include "methods/reconstruction_method.h"

namespace likeness::methods {

// A height range of the cylinder (h in mm, CylinderFrame::height) where rows are dense.
struct HeightBand {
    double from = 0.0, to = 0.0;
};

// Which frame the dowel directions are interpolated in.
enum class CylinderDirectionFrame {
    // Each direction as components along the projection line, around and up the axis at its own base, so a
    // dowel standing straight out of the skull asks the same of every vertex (the default).
    Cylindrical,
    // The directions as they are, in skull coordinates (the thesis's literal sum).
    Skull,
};

struct CylinderOptions {
    // Columns: the face sector |θ| <= frontHalfAngleDeg is dense, the back coarse; θ = 0 and θ = π are columns.
    double frontHalfAngleDeg = 75.0;
    double denseColumnDeg = 1.5;
    double coarseColumnDeg = 6.0;
    // Rows (mm along the axis): dense inside the bands around the eyes, mouth and chin, coarse elsewhere;
    // the rows between two band edges are spread evenly.
    double denseRowMm = 1.5;
    double coarseRowMm = 4.0;
    // Bands from the dowels (CylinderMethod::faceBands) plus the listed ones.
    bool bandsFromDowels = true;
    double bandMarginMm = 6.0;
    std::vector<HeightBand> denseBands;
    // Neck rows below the skull's lowest point, tapering to a circle of neckRadiusMm round the axis.
    double neckLengthMm = 40.0;
    double neckRowMm = 8.0;
    double neckRadiusMm = 55.0;
    // The top: side rows stop capDepthMm below the skull's highest point; above, capRings rings and a
    // pole on a hemisphere whose vertices project towards the axis point at that height.
    double capDepthMm = 50.0;
    int capRings = 12;
    double radiusMarginMm = 15.0;  // cylinder radius beyond the skull's farthest point from the axis
    // Dowels without a -l/-r name are midline within this distance of the mid-sagittal plane (mm).
    double midlineToleranceMm = 3.0;
    CylinderDirectionFrame directionFrame = CylinderDirectionFrame::Cylindrical;
    // Holes: vertices whose rays miss are filled from their grid neighbours (a discrete harmonic fill of
    // the distance from the projection target). Regions the user outlines, as polygons of (θ radians,
    // h mm) points, are filled the same way even where their rays meet bone.
    bool fillHoles = true;
    std::vector<std::vector<Vec2>> fillOutlines;
};

struct CylinderReport {
    int columns = 0;
    int rows = 0;  // side rows, neck rows included
    int neckRows = 0;
    int capRings = 0;
    double radiusMm = 0.0;
    int headVertices = 0;   // vertices projected onto the skull (not the neck)
    int hits = 0;           // of those, rays that met bone
    int holesFilled = 0;    // misses filled from neighbours
    int outlineFilled = 0;  // hits replaced because they lie inside a user outline
    int leftDowels = 0, rightDowels = 0, midlineDowels = 0;
    double projectMs = 0.0, fillMs = 0.0;
};

struct CylinderVariant {
    std::vector<double> depths;  // per dowel, mm
    std::vector<Vec3> tips;      // per dowel
    mesh::TriangleMesh mesh;     // the skin, mm, with vertex normals; (u,v) = (θ/2π + 1/2, grid row / rows)
    double interpolateMs = 0.0;
};

class CylinderMethod : public ReconstructionMethod {
  public:
    // `dowels`: placed on `skull` (positions and unit directions; depths come with each variant). Builds
    // the grid, casts every ray and fills the holes. Throws Error when no ray meets the skull, when a side
    // of the head has no contributing dowel, or for an outline with fewer than three points.
    CylinderMethod(const forensic::SkullModel& skull, const CylinderFrame& frame, std::vector<forensic::Dowel> dowels,
                   CylinderOptions options = {});

    // The skin for one depth set (one depth per dowel, mm, >= 0). Throws Error for a wrong count.
    CylinderVariant reconstruct(const std::vector<double>& depths) const;

    // ===== ReconstructionMethod =====
    Method method() const override { return Method::Cylinder; }
    MethodFace face(const std::vector<double>& depths) override;
    // The frame and report(): grid, rays that met bone, holes and outlines filled, the dowels per side.
    Json setupReport() const override;
    std::string setupSummary() const override;
    double setupMs() const override { return report_.projectMs + report_.fillMs; }
    std::string faceSummary(const MethodFace& face) const override;

    // Height bands around the eyes, mouth and chin: the heights of the dowels of each group (Rhine, Helmer
    // and Manhein names) widened by `marginMm`; a group without dowels gives no band.
    static std::vector<HeightBand> faceBands(const CylinderFrame& frame, const std::vector<forensic::Dowel>& dowels,
                                             double marginMm);

    const CylinderReport& report() const { return report_; }
    const CylinderFrame& frame() const { return frame_; }
    const std::vector<double>& columnAngles() const { return theta_; }  // radians, ascending in (-π, π]
    const std::vector<double>& rowHeights() const { return rowH_; }     // side rows, mm, ascending
    // The projected (or filled) skull point of every head vertex, in mesh vertex order after the neck rows.
    const std::vector<Vec3>& skullPoints() const { return bone_; }
    // Whether each head vertex's skull point was filled rather than hit.
    const std::vector<bool>& filled() const { return filled_; }

  private:
    // The frame (columns: along the projection line outward, around the axis, up the meridian) at `x`,
    // whose projection target is `target`; and the target the grid would give a point at x's height.
    Mat3 localFrame(const Vec3& x, const Vec3& target) const;
    Vec3 targetOf(const Vec3& x) const;

    CylinderFrame frame_;
    CylinderOptions options_;
    std::vector<forensic::Dowel> dowels_;
    std::vector<int> side_;  // per dowel: -1 right, 0 midline, +1 left
    std::vector<double> theta_, rowH_;
    int neckRows_ = 0;
    double radius_ = 0.0, capH_ = 0.0;
    std::vector<Vec3> cylinderPoint_, target_;  // per vertex of the whole grid
    std::vector<Vec3> bone_;                    // per head vertex
    std::vector<bool> filled_;
    CylinderReport report_;
};

}  // namespace likeness::methods
