#pragma once
// The studio's document: the case being reconstructed (a Project, plain data that commands change and the
// project file saves) and everything derived from it — the loaded skull and template, the placed dowels,
// the Reconstructor and a face per variant — cached and rebuilt lazily when its inputs change. Holds no GL
// and no ImGui: panels read it and emit commands.
//
// Reuse: the derived state is keyed by the inputs it was built from, so a depth change (a hand depth, a
// new table, a variant switch) refits with the cached Reconstructor, while a moved or turned dowel, a new
// plan or a new skull or template rebuilds it; sculpt edits only re-apply and re-tessellate. An undo
// restores the inputs and therefore reaches the same state.

#include <memory>
#include <string>
#include <vector>

#include "forensic/dowel.h"
#include "forensic/landmark_catalogue.h"
#include "forensic/skull_model.h"
#include "forensic/tissue_depth_library.h"
#include "growth/interpenetration.h"
#include "growth/weight_brush.h"
#include "mesh/triangle_mesh.h"
#include "methods/reconstructor.h"
#include "methods/template_head.h"
#include "project/project.h"
#include "raycast/ray_scene.h"
#include "reconstruction/case.h"
#include "spline/hierarchical_surface.h"

namespace likeness::document {

// One variant's face: the fit for its depths, then the sculpt edits applied.
struct Face {
    std::string variant;
    methods::Variant fitted;              // depths, tips (standard then extra), fitted surface and mesh, fit result
    spline::HierarchicalSurface surface;  // the fitted surface with the sculpt edits
    mesh::TriangleMesh mesh;              // `surface` tessellated, (u,v) per vertex
    double sculptMs = 0;                  // applying the edits and tessellating
    // The cylinder method's grid: the vertices whose rays missed the skull (filled from neighbours) and those
    // inside the user's outlines (filled the same way); -1 for the other methods.
    int holesFilled = -1, outlineFilled = -1;
    Json figures = Json::object();  // the other methods' own figures of the face (methods::MethodFace::figures)
};

// The skull of the Growth workspace grown from GrowthAges::from to ::to (seed 002 eq. 1-3).
struct GrownSkull {
    mesh::TriangleMesh mesh;   // the mesh to grow with the grown positions (same vertices and faces)
    std::vector<Vec3> deltas;  // Δl per growth landmark (mm), from its keyframes; zero with one keyframe
    double growMs = 0;         // growing (normals, equation 3)
};

class Document {
  public:
    // An empty project. Assets (catalogues, depth tables) come from forensic::assetsDirectory().
    Document();
    explicit Document(project::Project project, std::string path = {});
    ~Document();
    Document(Document&&) noexcept;
    Document& operator=(Document&&) noexcept;

    // Reads a project file (readProject); the document's path becomes `path`.
    static Document open(const std::string& path);
    // Saves atomically to `path`, which becomes the document's path. Throws Error; the old file is then intact.
    void save(const std::string& path);
    // The text save() writes to path() (relative to the current folder when there is no path yet), growth
    // files not named yet named as save() names them: the form undo, redo and round trips are compared in.
    std::string savedForm() const;
    const std::string& path() const { return path_; }

    const project::Project& project() const { return project_; }
    // The project for commands to change (panels change it only through commands).
    project::Project& edit() { return project_; }

    // ===== Derived state (each throws Error naming what is missing or broken) =====
    const forensic::SkullModel& skull() const;
    const methods::TemplateHead& templateHead() const;
    const forensic::LandmarkCatalogue& catalogue() const;
    const forensic::TissueDepthLibrary& depthLibrary() const;
    // The ground-truth skin (Compare), in mm.
    const mesh::TriangleMesh& truthMesh() const;
    // The project's dowels snapped to the skull, every direction resolved (the stable skull normal where
    // the dowel has none of its own).
    const std::vector<forensic::Dowel>& placedDowels() const;
    // One depth per dowel for `variant` (its table, or the dowel's own depth), mm.
    std::vector<double> depths(const std::string& variant) const;
    // The same with where each depth came from and the fills the table needed.
    const reconstruction::DepthVariant& depthVariant(const std::string& variant) const;
    // The reconstruction set-up for the current dowels, plan, skull and template; aligned with the first
    // variant's depths when it is built.
    methods::Reconstructor& reconstructor() const;
    // The face of `variant` (one of project().variants): fitted on demand, then kept until its inputs change.
    // With plan.method "template-free" or "cylinder" the face is that method's mesh (fitted.mesh and mesh;
    // no surface, no fit residuals, no sculpt edits).
    const Face& face(const std::string& variant) const;
    const Face& activeFace() const;

    // ===== The case and its method (the reconstruction report, reconstruction/reconstruction_report.h) =====
    // The project as a case: the skull, the placed dowels, a depth set per variant, the method and its options
    // (the H-spline's from the plan). The skull and template are the document's (valid while it holds them).
    reconstruction::Case reconstructionCase() const;
    // The project's method, set up (the Reconstructor for the H-spline).
    methods::ReconstructionMethod& method() const;
    // The face of `variant` as the method interface gives it, with the sculpt edits applied to the mesh.
    methods::MethodFace methodFace(const std::string& variant) const;

    // ===== Growth (Project::growth; each throws Error when the Growth workspace was not started) =====
    // The skull to grow (GrowthPart::mesh, else the project's skull), with its ray scene for picking.
    const forensic::SkullModel& growthSkull() const;
    // The Krayola brush over growthSkull()'s vertices.
    const growth::WeightBrush& weightBrush() const;
    // growthSkull() grown by the landmarks and weights from the from-age to the to-age; cached until
    // the mesh, the landmarks, the layers' revision or the ages change. Milliseconds for 10^5 vertices.
    const GrownSkull& grownSkull() const;
    // A ray scene of grownSkull() (picking on the grown mesh), built on demand.
    const raycast::RayScene& grownScene() const;
    // What growing added in interpenetration (growth::checkInterpenetration): slow (about a second for
    // 10^5 faces), for a background job; cached like grownSkull().
    const growth::InterpenetrationReport& growthInterpenetration() const;
    // Whether growthInterpenetration() is computed for the grown skull as it is now.
    bool interpenetrationCurrent() const;

    // Reads and caches a skull, template or truth before a command records it, so a bad file fails the
    // command (Error) with the project unchanged.
    void loadSkull(const project::SkullSource& source) const;
    void loadTemplate(const std::string& path) const;
    void loadTruth(const project::MeshSource& source) const;
    // The same for the mesh of the Growth workspace; returns it.
    const forensic::SkullModel& loadGrowthMesh(const project::MeshSource& source) const;

    // How often the Reconstructor was built and faces were fitted (to check reuse).
    int reconstructorBuilds() const;
    int fits() const;

    // While the user drags a dowel (the mouse button held), moved and turned dowels refit with the cached
    // set-up (methods::Reconstructor::previewMove), at the cost of a new depth set instead of a new
    // set-up. Once the preview is off, the next reconstructor() builds the set-up for the dowels as they
    // are, so the faces equal those of a document that never previewed.
    void setDragPreview(bool on) { dragPreview_ = on; }
    bool dragPreview() const { return dragPreview_; }
    // Whether the cached set-up holds previewed moves (a rebuild is due once the preview is off).
    bool previewed() const;

  private:
    // The face of plan.method template-free or cylinder.
    const Face& otherMethodFace(const std::string& variant) const;
    // The case those methods are made from: the skull, the placed dowels, one variant of `depths`.
    reconstruction::Case methodCase(const std::vector<double>& depths) const;
    bool dragPreview_ = false;
    struct Cache;
    std::string grownKey() const;
    project::Project project_;
    std::string path_;
    std::unique_ptr<Cache> cache_;
};

}  // namespace likeness::document
