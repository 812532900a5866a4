#pragma once
// Orthographic projections of an oriented skull onto the front, left, right and inferior planes (seed 000,
// section III.A): a depth image per view, the image coordinates of any skull point, and the back-projection
// of an image point onto the bone (the first hit of the view ray through it). The automatic landmark
// placement locates landmarks in these images; a manual placement read off them is back-projected the same
// way.

#include <optional>
#include <string>
#include <vector>

#include "core/anatomical_frame.h"
#include "core/png_file.h"
#include "core/types.h"
#include "forensic/skull_model.h"

namespace likeness::forensic {

// Where the viewer stands. Image coordinates (u, v), mm: u to the viewer's right, v up the image.
//   front  looking along −Z (posteriorly): u = x (the subject's left is on the right), v = y
//   left   looking along −X at the subject's left side: u = −z (the face on the image's left), v = y
//   right  looking along +X at the subject's right side: u = z, v = y
//   below  looking along +Y (up at the base): u = x, v = z (the face at the top)
enum class ProjectionView { Front, Left, Right, Below };

const char* projectionViewName(ProjectionView view);
// "front", "left", "right" or "below"; throws Error otherwise.
ProjectionView parseProjectionView(const std::string& name);

struct SkullProjectionOptions {
    double pixelMm = 0.5;   // image sampling
    double marginMm = 5.0;  // around the skull's extent in the image plane
};

class SkullProjection {
  public:
    // Casts one ray per pixel (Embree, in parallel): O(pixels · log F).
    SkullProjection(const SkullModel& skull, const AnatomicalFrame& frame, ProjectionView view,
                    const SkullProjectionOptions& options = {});

    ProjectionView view() const { return view_; }
    int width() const { return width_; }
    int height() const { return height_; }
    double pixelMm() const { return pixel_; }

    // Image coordinates of a skull point (skull coordinates in, mm out).
    Vec2 project(const Vec3& skullPoint) const;
    // Pixel (column from the left, row from the top; may be fractional) of image coordinates, and back.
    Vec2 pixelOf(const Vec2& uv) const;
    Vec2 uvOf(double column, double row) const;

    // Depth of the bone behind pixel (column, row): the distance from the image plane along the view,
    // NaN where the ray misses the skull or outside the image.
    double depth(int column, int row) const;
    // The bone seen at image point uv: the first hit of the view ray through it (an exact ray, not the
    // pixel's sample), in skull coordinates; nothing where the ray misses.
    std::optional<Vec3> backProject(const Vec2& uv) const;

    // The projection shaded by a head-on light and dimmed with depth (misses black; in the side views bone
    // beyond the mid-sagittal plane, the far side, tinted blue), a grid line every
    // `gridMm` (every 5th brighter and labelled in mm along the top and left edges) and
    // `marks` (image coordinates) as red crosses; for reading a manual placement off the image.
    RgbImage image(double gridMm = 10.0, const std::vector<Vec2>& marks = {}) const;
    // The section of the skull by the plane direction · q = `offsetMm` (local; 0 for a side view is the
    // mid-sagittal plane): bone light, the rest black, with the grid and marks of image(). One inside test
    // per pixel. Throws Error for an open skull mesh.
    RgbImage section(double offsetMm, double gridMm = 10.0, const std::vector<Vec2>& marks = {}) const;

  private:
    void overlay(RgbImage& im, double gridMm, const std::vector<Vec2>& marks) const;

    const SkullModel& skull_;
    AnatomicalFrame frame_;
    ProjectionView view_;
    Vec3 direction_, right_, up_;  // local frame: the view direction and the image axes
    double planeOffset_ = 0;       // the image plane: direction · q = planeOffset_ (in front of the skull)
    double pixel_ = 0.5;
    double u0_ = 0, v1_ = 0;       // image coordinates of the top-left pixel's centre
    int width_ = 0, height_ = 0;
    std::vector<float> depth_, shade_;  // per pixel: depth, |cos| of the hit face to the view
};

}  // namespace likeness::forensic
