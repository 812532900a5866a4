#pragma once
// The template head: the generic H-spline head every reconstruction starts from, with the default
// (u,v) of each catalogue landmark on it (Rhine's 32 always; Manhein's and Helmer's where its skin
// landmark file placed them).
//
// File "format": "likeness-template/1" (units mm, template frame: +Y up, +Z anterior, +X the subject's
// left, origin between the ears):
//   {"format", "units": "mm",
//    "source": {"mesh": "<file name>", "transform": {scale, rotation, translation}},  mesh -> template
//    "surface": {likeness-hspline/1; its levels[].refined_cells are the refinement regions},
//    "face_region": {"min_z", "min_y", "max_y"},          the box level 2+ were refined over
//    "landmarks": [{"name", "uv": [u,v], "skin": [x,y,z], "distance_mm"}],  distance = |S(uv) - skin|
//    "fit_report": {rays, fit_samples, unknowns, reparameterisations, time_ms,
//                   mesh_to_surface, mesh_to_surface_face, surface_to_mesh, surface_to_mesh_face},
//    "modes": {"file", "count", "unknowns": [per level], "source"}}   optional: the identity modes
// The modes file (head_modes.h) lies beside the template; its name is relative to the template's folder.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/json_file.h"
#include "forensic/skin_landmarks.h"
#include "mesh/triangle_mesh.h"
#include "methods/head_mesh_fit.h"
#include "methods/head_modes.h"
#include "spline/hierarchical_surface.h"

namespace likeness::methods {

inline constexpr const char* kTemplateFormat = "likeness-template/1";

struct TemplateLandmark {
    std::string name;
    Vec2 uv = Vec2::Zero();    // default parameter on the template surface
    Vec3 skin = Vec3::Zero();  // skin landmark position, template frame, mm
    double distance = 0.0;     // |S(uv) - skin|, mm
};

struct TemplateHead {
    spline::HierarchicalSurface surface;
    std::vector<TemplateLandmark> landmarks;  // forensic::skinLandmarkCatalogue() order
    std::string sourceMesh;
    forensic::HeadTransform transform;  // source mesh -> template frame
    FaceBox face;
    HeadFitReport report;
    // The identity modes on this surface (null: none), their file name and where they came from.
    std::shared_ptr<const HeadModes> modes;
    std::string modesFile;
    std::string modesSource;

    // The landmark called `name`, or nullptr.
    const TemplateLandmark* landmark(const std::string& name) const;
};

struct TemplateBuildOptions {
    HeadMeshFitOptions fit;
    std::string sourceMesh;  // recorded in the template (file name)
    // Faces with a vertex below the cut are left out of the fit: a mesh that runs down to the shoulders (the
    // ICT head) would give the neck's rays the shoulders and the slope of the back. The cut is the plane
    // y = cropBelowY - tan(cropTiltDeg) z (template frame, mm): at cropBelowY under the ears, rising towards
    // the back by the tilt. Vertices keep their indices (the modes are per vertex). NaN: the whole mesh.
    double cropBelowY = std::numeric_limits<double>::quiet_NaN();
    double cropTiltDeg = 0.0;
};

struct TemplateBuild {
    TemplateHead head;
    HeadFitReport report;
    mesh::TriangleMesh mesh;               // the source mesh in the template frame
    std::vector<HeadMeshSample> samples;  // the fit's parameterisation of it
};

// Fits the template to `mesh` (in its own frame; the landmarks' transform takes it to the template
// frame) and projects every skin landmark to its closest point on the fitted surface. Throws Error when
// a Rhine landmark is missing.
TemplateBuild buildTemplate(const mesh::TriangleMesh& mesh, const forensic::SkinLandmarks& landmarks,
                            const TemplateBuildOptions& options = {});

// The catalogues ("rhine", "manhein", "helmer") whose every landmark the template carries, in that order.
std::vector<std::string> coveredCatalogues(const TemplateHead& head);

Json templateToJson(const TemplateHead& head);
// Errors name `context`: wrong format, missing field, unknown landmark, missing Rhine landmark, (u,v) out
// of range. Landmarks come back in catalogue order.
TemplateHead templateFromJson(const Json& doc, const std::string& context);
// Saved atomically; the modes, if any, to their file beside it (named after the template when
// modesFile is empty), or to `modesPath` when given (a staged name; the template still names modesFile).
void writeTemplate(const std::string& path, const TemplateHead& head, const std::string& modesPath = {});
TemplateHead readTemplate(const std::string& path);

}  // namespace likeness::methods
