#pragma once
// The panels of the seven steps (one file each, <step>_panel.cpp) and what they need of the application:
// each reads the document and emits commands through StudioApp::execute; the 3D view's left mouse button
// belongs to the active step (placing and dragging dowels, selecting and dragging control points).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "evaluation/evaluation.h"
#include "forensic/rhine_placement.h"
#include "studio/studio_app.h"

namespace likeness::studio {

class TurntableWriter;
class SheetWriter;

// What the panels remember between frames (text being typed, the selection, cached figures).
struct StudioApp::PanelState {
    // Skull
    std::string meshPath, ctPath;
    int unitIndex = 0;  // mm, cm, m, inch
    float boneThreshold = 300, previewThreshold = 300;
    std::shared_ptr<const mesh::TriangleMesh> ctPreview;
    std::string segmentedMesh;  // written by the segmentation job, loaded when it ends
    float front[3] = {0, 0, 1}, up[3] = {0, 1, 0};
    // Dowels
    std::string landmark;              // the catalogue entry the next click places
    std::optional<std::size_t> dowel;  // the selected dowel
    bool addExtra = false;             // the next click adds an extra dowel
    float extraDepth = 5, depth = 5, tilt = 0, azimuth = 0;
    std::string dataSet = "standard";
    // The automatic placement: the user's Frankfurt tilt, and the job's result until it is applied.
    struct AutoPlacement {
        forensic::DowelSet dowels;
        forensic::RhinePlacementReport report;
        double tilt = 0;        // the Frankfurt tilt it was made with
        std::string skullKey;   // StepPanels::skullKey of the project it was made for
        bool ready = false, applied = false;
    };
    float frankfurtTilt = 0;
    // Fit: the cylinder outline being drawn (skull points), while drawing is on.
    bool drawingOutline = false;
    std::vector<Vec3> outline;
    std::shared_ptr<AutoPlacement> autoPlacement;
    // Sculpt
    int level = 1;
    float radius = 0;
    std::optional<int> point;  // index into the level's control net
    Vec2 lastPixel = Vec2::Zero();
    // Variants
    bool sideBySide = false;
    std::string other, newName, newTable;
    std::string tableFile;  // the path typed for the artist's own depth-table CSV
    // Compare
    std::string truthPath;
    float truthScale = 1;
    // The comparison of the face with the true skin, computed on the background thread for the document
    // as saved in `compareKey` (its saved form): the `likeness eval` figures and the heat-mapped skin.
    struct Comparison {
        std::optional<evaluation::Evaluation> evaluation;
        bool faceRegion = false;  // over the face region of the dowels (as `likeness eval`), else everything
        std::shared_ptr<const mesh::TriangleMesh> heatMap;
    };
    std::shared_ptr<Comparison> comparison;
    std::string compareKey;
    std::uint64_t compareRevision = ~std::uint64_t(0);  // ViewMeshes::revision when compareKey was checked
    // Export
    std::string exportPath, reportPath, turntableFolder, sheetPath;
    std::shared_ptr<TurntableWriter> turntable;  // images being written, one per frame
    std::shared_ptr<SheetWriter> sheet;
    // Growth
    std::string growthMeshPath, growthLandmarksPath, growthWeightsPath;
    float growthMeshScale = 1;
    bool growthOwnMesh = false;        // grow another mesh than the project's skull
    int growthTool = 0;                // 0 Landmark Picker, 1 Krayola
    std::string growthLandmark;        // the active landmark
    std::string newLandmark;           // the name the next pick gets (empty: landmark-N)
    std::string renameTo, renameFor;   // the name being typed, for the landmark named renameFor
    float keyPosition[3] = {0, 0, 0};  // the active landmark at the age shown, as typed
    bool draggingTip = false;
    int growthLayer = 1;   // WeightLayer: 0 expansion, 1 shift
    int brushMode = 0;     // add, subtract, smooth, erase, flood
    int brushFalloff = 2;  // constant, linear, smooth
    float brushRadius = 12, brushStrength = 0.3f;
    GrowthColouring colouring = GrowthColouring::Influence;
    bool showInterpenetration = true;
    float autoRadius = 40, expansionShare = 0;
    int autoFalloff = 0;  // growth::Falloff
    bool linearPrecision = false;
    float ageFrom = 6, ageTo = 12;
};

class StepPanels {
  public:
    static std::unique_ptr<StudioApp::PanelState> makeState();
    // The panel of `step` (1..7).
    static void draw(StudioApp& app, int step);
    // The left mouse button over the 3D view at `pixel` (framebuffer pixels), for the active step.
    static void viewMouse(StudioApp& app, const Vec2& pixel);
    // The active face as the view shows it (with Compare: the truth painted with the heat map, and
    // `heatMap` set). Precondition: the face is fitted.
    static std::shared_ptr<const mesh::TriangleMesh> faceMesh(StudioApp& app, bool& heatMap);
    // The other variant's face beside the active one (side by side), or nullptr.
    static std::shared_ptr<const mesh::TriangleMesh> secondFace(StudioApp& app);
    // The Render button: the 3D view at the export size into the export folder.
    static void renderCurrentView(StudioApp& app);
    // A "Done" button that completes the step and goes to the next one; disabled with `why` when not ready.
    static void doneButton(StudioApp& app, int step, const std::string& why);

    // A separator with a title over a group of controls.
    static void section(const char* title);

    static void drawSkull(StudioApp& app);
    static void drawDowels(StudioApp& app);
    static void drawFit(StudioApp& app);
    static void drawSculpt(StudioApp& app);
    static void drawVariants(StudioApp& app);
    static void drawCompare(StudioApp& app);
    static void drawExport(StudioApp& app);
    static void drawGrowth(StudioApp& app);
    static void growthMouse(StudioApp& app, const Vec2& pixel);
    // The Growth workspace's meshes (initial, grown, their colours) for the view.
    static void growthMeshes(StudioApp& app, ViewMeshes& meshes);
    // Runs the interpenetration check of the grown skull on the background job.
    static void checkInterpenetration(StudioApp& app);
    // The standard-view buttons and the orthographic toggle.
    static void viewButtons(StudioApp& app);
    static void dowelsMouse(StudioApp& app, const Vec2& pixel);
    static void sculptMouse(StudioApp& app, const Vec2& pixel);
    static void fitMouse(StudioApp& app, const Vec2& pixel);
    // The skull and its orientation, as text: what a shown automatic placement belongs to.
    static std::string skullKey(const project::Project& p);
    // The cylinder outlines (the plan's and the one being drawn) over the view, in the foreground.
    static void drawOutlines(StudioApp& app);

    static StudioApp::PanelState& state(StudioApp& app) { return *app.panel_; }
    static BackgroundJob& job(StudioApp& app) { return app.job_; }
    static std::uint64_t nextDrag(StudioApp& app) { return ++app.dragId_; }
    static std::uint64_t drag(StudioApp& app) { return app.dragId_; }
    static void message(StudioApp& app, const std::string& text, bool error) { app.showMessage(text, error); }
    static const ViewMeshes& meshes(StudioApp& app) { return app.meshes_; }
    static bool faceShown(StudioApp& app) { return app.faceShown_; }
};

}  // namespace likeness::studio
