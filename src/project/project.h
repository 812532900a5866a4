#pragma once
// The case a studio project holds, as plain data: everything the artist chose, nothing derived. The
// Document keeps one of these, commands change it, and the project file (project_file.h) saves it. Units
// mm; paths are absolute in memory (the project file stores them relative to its own folder).

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/types.h"
#include "fitting/fit_plan.h"
#include "forensic/dowel.h"
#include "growth/growth_landmark_file.h"
#include "growth/growth_weights.h"
#include "methods/reconstruction_method.h"
#include "reconstruction/case_inputs.h"

namespace likeness::project {

// The guided steps of the studio (seed 001, 15.8): each unlocks when the previous one is complete.
inline constexpr int kStepCount = 7;
// "Skull", "Dowels", "Fit", "Sculpt", "Variants", "Compare", "Export" for steps 1..7.
const char* stepName(int step);

// A CT volume the skull was segmented from (the mesh is the segmentation's output).
struct CtSource {
    std::string volume;                   // DICOM folder or volume file
    double boneThreshold = 0.0;           // iso level of bone, in the volume's units (HU when calibrated)
    std::optional<double> skinThreshold;  // iso level of skin, when a skin was segmented too
    bool operator==(const CtSource&) const = default;
};

// A mesh file and the factor that brings its units to mm (10 for cm, 25.4 for inches).
struct MeshSource {
    std::string path;
    double scale = 1.0;
    bool operator==(const MeshSource&) const = default;
};

struct SkullSource {
    MeshSource mesh;
    std::optional<CtSource> ct;
    bool operator==(const SkullSource&) const = default;
};

// The skull's anatomical directions in skull coordinates (unit, orthogonal): where the face looks and
// where the crown is. Used for the standard views and the dowel angles; the fit does not depend on it.
struct SkullOrientation {
    Vec3 front = -Vec3::UnitY();
    Vec3 up = Vec3::UnitZ();
    bool operator==(const SkullOrientation&) const = default;
};

// One face per depth table: a label ("obese") and a table id ("rhine:american-caucasian:male:obese").
using VariantChoice = reconstruction::VariantChoice;

struct VariantSet {
    std::vector<VariantChoice> variants;
    std::string active;         // the name of the variant shown and sculpted; empty when there are none
    std::string fill = "none";  // forensic::FillPolicy name for depths a table lacks
    // The artist's own depth tables: CSV files in the columns of assets/tissue-depth (assets/README.md),
    // loaded after the shipped tables; their ids can be chosen like any other.
    std::vector<std::string> tableFiles;
    bool operator==(const VariantSet&) const = default;
};

// The fit plan by data-set name. Data set names are Dowel::set; "extra" names the generated extra dowels
// (and any dowel put in that set), which fit softly at the levels listed for it.
struct PlanSpec {
    std::vector<fitting::FitStep> steps;                    // empty: the template's default plan (methods::defaultPlan)
    std::map<std::string, std::vector<int>> dataSetLevels;  // set -> levels; a set not listed fits at every level
    bool tangents = true;      // fit the tangent plane at each tip, perpendicular to its dowel
    bool extraDowels = false;  // generate extra dowels between the standard ones (seed 000; see ReconstructionOptions)
    // The reconstruction method: the H-spline (seed 002, the template fitted through the tips: the plan above,
    // sculpting), template-free (seed 000, the catalogue's reference network projected onto the skull) or the
    // cylinder (seed 001, a cylinder projected onto the skull). The other two give a mesh per variant and have
    // no surface to sculpt. Saved by its name (methods::methodName).
    methods::Method method = methods::Method::HSpline;
    // The H-spline's statistical prior: "modes" (the template's identity modes fitted to the tips before the
    // exact fit) or "none"; how many modes (-1: all the template has). Saved as "prior" and "modes".
    std::string prior = "modes";
    int modeCount = -1;
    // The cylinder method's hole outlines the user drew on the skull (seed 001, section 15.2: temples and
    // cheeks where the rays miss or meet thin bone): each a closed polygon of at least 3 skull points (mm,
    // skull coordinates), filled from its rim like the holes (CylinderOptions::fillOutlines, in the cylinder
    // frame's (θ, h) when the face is made).
    std::vector<std::vector<Vec3>> cylinderOutlines;
    bool operator==(const PlanSpec&) const = default;
};

// Throws Error("<where>: ...") for a cylinder outline of fewer than 3 points or with a non-finite point.
void requireCylinderOutline(const std::vector<Vec3>& outline, const std::string& where);

// A control point of a level, by logical index (i, j).
using ControlIndex = std::array<int, 2>;
// A knot cell (cu, cv) of a level.
using CellIndex = std::array<int, 2>;

// Hand edits of the face, applied after every fit so they survive refits and variant switches (seed 002,
// Fig. 8). Refinement: level-L cells refined into level L+1. Offsets: level 0 as world-space displacements
// of its control points; level L >= 1 in the control point's local frame (du, dv, normal of level L-1),
// added to the fitted offset, so the detail rides along when coarser levels move.
struct SculptEdits {
    std::map<int, std::set<CellIndex>> refined;           // parent level -> cells
    std::map<int, std::map<ControlIndex, Vec3>> offsets;  // level -> point -> added offset, mm
    bool empty() const { return refined.empty() && offsets.empty(); }
    bool operator==(const SculptEdits&) const = default;
};

struct StepState {
    int current = 1;         // 1..kStepCount
    std::set<int> complete;  // steps the artist has finished
    bool operator==(const StepState&) const = default;
};

// The largest sculpt offset of one control point, mm: a head is about 200 mm across, so more is a mistake.
constexpr double kMaxSculptOffsetMm = 200.0;
// The largest render or sheet side, pixels (a 8192 x 8192 RGB image is 192 MB; the studio's --size agrees).
constexpr int kMaxImageSide = 8192;
// The most images in a turntable.
constexpr int kMaxTurntableAngles = 360;

struct ExportSettings {
    std::string mesh;         // output path; its extension picks glTF/GLB, OBJ, PLY or STL; empty: not chosen
    int turntableAngles = 8;  // images in a turntable
    int imageWidth = 1280;    // pixels of renders and sheets
    int imageHeight = 800;
    bool operator==(const ExportSettings&) const = default;
};

// The ages of the Growth workspace (years): the age of the mesh to grow and the age shown (the age slider).
// `to` below `from` grows backwards.
struct GrowthAges {
    double from = 6.0;
    double to = 12.0;
    bool operator==(const GrowthAges&) const = default;
};

// The weight layers being painted, with a revision that names their content: every edit gives them a new
// revision (never reused), and an undo restores the old pair, so derived state keyed by it stays valid.
struct GrowthLayers {
    growth::GrowthWeights weights;
    std::uint64_t revision = 0;
};

// The Growth workspace (seed 002, "Craniofacial Growth"): the skull to grow, its growth landmarks and their
// weight layers, the ages. The landmarks and weights live in their own files next to the project
// (likeness-growth-landmarks/1 and the likeness-growth-weights/1 sidecar) and are saved with it.
struct GrowthPart {
    std::optional<MeshSource> mesh;  // the skull to grow; empty: the project's skull
    std::string landmarksFile;       // empty until the first save (then <project>.growth-landmarks.json)
    std::string weightsFile;         // empty until the first save (then <project>.growth-weights.json)
    GrowthAges ages;
    // The project's skull before "use the grown skull for the reconstruction" replaced it; empty otherwise.
    std::optional<SkullSource> originalSkull;
    growth::GrowthLandmarkSet landmarks;  // vertices index the mesh to grow
    GrowthLayers layers;                  // one layer pair per landmark, in the landmarks' order
};

struct Project {
    std::optional<SkullSource> skull;
    std::optional<SkullOrientation> orientation;  // empty: not oriented yet
    std::string landmarkSet = "rhine";            // catalogue id (assets/landmarks/<id>.json)
    std::vector<forensic::Dowel> dowels;          // positions on the skull; standard dowels are named
    std::string templateHead;                     // a template name (ict, makehuman, cgal) or a likeness-template/1 file
    VariantSet variants;
    PlanSpec plan;
    SculptEdits sculpt;
    StepState steps;
    std::optional<MeshSource> truth;  // ground-truth skin for Compare
    ExportSettings exports;
    std::optional<GrowthPart> growth;  // the Growth workspace, once it was started
};

}  // namespace likeness::project
