#include "document/document.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "core/error.h"
#include "core/json_file.h"
#include "core/stopwatch.h"
#include "document/sculpt.h"
#include "forensic/assets_directory.h"
#include "forensic/depth_lookup.h"
#include "forensic/dowel_file.h"
#include "forensic/dowel_placement.h"
#include "forensic/reference_network.h"
#include "growth/growth_model.h"
#include "mesh/mesh_reader.h"
#include "mesh/vertex_normals.h"
#include "project/project_case.h"
#include "project/project_file.h"
#include "reconstruction/load_case.h"
#include "reconstruction/make_method.h"
#include "reconstruction/template_library.h"
#include "spline/tessellate.h"

namespace likeness::document {
namespace {

namespace fs = std::filesystem;

// The last derived value built, with the inputs (as text) it was built from, and the last build that failed.
template <typename T>
struct Keyed {
    std::string key;
    std::unique_ptr<T> value;
    std::optional<std::string> failedKey;
    std::string error;

    // The value for `k`: the cached one, or build() -> unique_ptr<T>. A failed build (Error) keeps the previous
    // value; with `rememberFailure` its error is thrown again for the same inputs without building again (an
    // expensive set-up that fails, asked for every frame), otherwise the next call tries again (a file the user
    // may fix).
    template <typename Build>
    T& get(const std::string& k, Build build, bool rememberFailure = false) {
        if (value && key == k) return *value;
        if (failedKey == k) throw Error(error);
        try {
            std::unique_ptr<T> built = build();
            value = std::move(built);
            key = k;
            failedKey.reset();
            return *value;
        } catch (const Error& e) {
            if (rememberFailure) {
                failedKey = k;
                error = e.what();
            }
            throw;
        }
    }
};

// Growth files not named yet go next to the project file at `path`.
void nameGrowthFiles(project::Project& p, const std::string& path) {
    if (!p.growth) return;
    if (p.growth->landmarksFile.empty()) p.growth->landmarksFile = project::defaultGrowthFile(path, "landmarks");
    if (p.growth->weightsFile.empty()) p.growth->weightsFile = project::defaultGrowthFile(path, "weights");
}

std::string meshKey(const project::MeshSource& m) {
    return Json{m.path, m.scale}.dump();
}

// A dowel's geometry as key text: everything but its depth (depths only move the targets of a fit).
Json geometryKey(forensic::Dowel d) {
    d.depthMm.reset();
    return forensic::dowelToJson(d);
}

}  // namespace

struct Document::Cache {
    std::string assets;
    Keyed<forensic::SkullModel> skull;
    Keyed<methods::TemplateHead> head;
    Keyed<forensic::LandmarkCatalogue> catalogue;
    Keyed<forensic::TissueDepthLibrary> library;
    Keyed<mesh::TriangleMesh> truth;
    Keyed<std::vector<forensic::Dowel>> placed;
    std::map<std::string, reconstruction::DepthVariant> lookups;  // by variant, table, fill and the dowels' depths
    Keyed<methods::Reconstructor> reconstructor;
    std::string reconstructorShape;  // its key without the dowels' bases and directions
    bool previewed = false;          // it holds previewed moves (Document::setDragPreview)
    int builds = 0, fits = 0, generation = 0;
    spline::TessellationOptions tessellation;

    // The other methods' set-up (plan.method), keyed by method, skull, dowel geometry, catalogue and outlines.
    Keyed<methods::ReconstructionMethod> otherMethod;

    struct FaceEntry {
        std::string methodKey;  // other methods: the set-up the face was made with
        int generation = -1;
        std::vector<double> depths;
        bool sculpted = false;
        project::SculptEdits sculpt;
        Face face;
    };
    std::map<std::string, FaceEntry> faces;

    // Growth
    Keyed<forensic::SkullModel> growthSkull;  // when GrowthPart::mesh names its own mesh
    const mesh::TriangleMesh* brushMesh = nullptr;
    std::unique_ptr<growth::WeightBrush> brush;
    // The age slider's fast path: the mesh's normals and the compiled weights, kept while only ages or
    // keyframes change (growth::Grower is one parallel pass over the vertices then).
    std::string growerKey;
    const mesh::TriangleMesh* growerMesh = nullptr;
    std::vector<Vec3> normals;
    std::unique_ptr<growth::Grower> grower;
    Keyed<GrownSkull> grown;
    Keyed<raycast::RayScene> grownScene;
    Keyed<growth::InterpenetrationReport> interpenetration;
};

Document::Document() : Document(project::Project{}) {}

Document::Document(project::Project project, std::string path)
    : project_(std::move(project)), path_(std::move(path)), cache_(std::make_unique<Cache>()) {
    if (!path_.empty()) path_ = fs::absolute(path_).lexically_normal().string();
}

Document::~Document() = default;
Document::Document(Document&&) noexcept = default;
Document& Document::operator=(Document&&) noexcept = default;

Document Document::open(const std::string& path) {
    return Document(project::readProject(path), path);
}

void Document::save(const std::string& path) {
    project::Project saved = project_;
    nameGrowthFiles(saved, path);
    project::writeProject(path, saved);
    project_ = std::move(saved);
    path_ = fs::absolute(path).lexically_normal().string();
}

std::string Document::savedForm() const {
    if (path_.empty()) return project::projectText(project_, fs::current_path().string());
    const auto& g = project_.growth;
    if (!g || (!g->landmarksFile.empty() && !g->weightsFile.empty()))
        return project::projectText(project_, project::projectFolder(path_));
    // Its growth files named as save() names them (an undo or redo may bring back a growth part from before
    // the save that named them).
    project::Project saved = project_;
    nameGrowthFiles(saved, path_);
    return project::projectText(saved, project::projectFolder(path_));
}

void Document::loadSkull(const project::SkullSource& source) const {
    cache_->skull.get(meshKey(source.mesh), [&] {
        mesh::ReadOptions options;
        options.scale = source.mesh.scale;
        options.expectSkull = true;
        return std::make_unique<forensic::SkullModel>(mesh::readMesh(source.mesh.path, options));
    });
}

const forensic::SkullModel& Document::skull() const {
    if (!project_.skull) throw Error("no skull loaded (step 1, Skull)");
    loadSkull(*project_.skull);
    return *cache_->skull.value;
}

void Document::loadTemplate(const std::string& path) const {
    cache_->head.get(path, [&] {
        return std::make_unique<methods::TemplateHead>(methods::readTemplate(reconstruction::resolveTemplate(path)));
    });
}

const methods::TemplateHead& Document::templateHead() const {
    if (project_.templateHead.empty()) throw Error("no template head chosen");
    loadTemplate(project_.templateHead);
    return *cache_->head.value;
}

const forensic::LandmarkCatalogue& Document::catalogue() const {
    return cache_->catalogue.get(project_.landmarkSet, [&] {
        if (cache_->assets.empty()) cache_->assets = forensic::assetsDirectory();
        return std::make_unique<forensic::LandmarkCatalogue>(
            forensic::loadLandmarkCatalogue(cache_->assets, project_.landmarkSet));
    });
}

const forensic::TissueDepthLibrary& Document::depthLibrary() const {
    const std::vector<std::string>& files = project_.variants.tableFiles;
    return cache_->library.get(Json(files).dump(), [&] {
        return std::make_unique<forensic::TissueDepthLibrary>(reconstruction::depthLibrary(files));
    });
}

void Document::loadTruth(const project::MeshSource& source) const {
    cache_->truth.get(meshKey(source), [&] {
        mesh::ReadOptions options;
        options.scale = source.scale;
        return std::make_unique<mesh::TriangleMesh>(mesh::readMesh(source.path, options));
    });
}

const mesh::TriangleMesh& Document::truthMesh() const {
    if (!project_.truth) throw Error("no ground-truth skin loaded (step 6, Compare)");
    loadTruth(*project_.truth);
    return *cache_->truth.value;
}

const forensic::SkullModel& Document::loadGrowthMesh(const project::MeshSource& source) const {
    if (project_.skull && project_.skull->mesh == source) return skull();
    return cache_->growthSkull.get(meshKey(source), [&] {
        mesh::ReadOptions options;
        options.scale = source.scale;
        options.expectSkull = true;
        return std::make_unique<forensic::SkullModel>(mesh::readMesh(source.path, options));
    });
}

const forensic::SkullModel& Document::growthSkull() const {
    if (!project_.growth) throw Error("the Growth workspace has no skull yet (start it in the Growth tab)");
    const std::optional<project::MeshSource>& own = project_.growth->mesh;
    return own ? loadGrowthMesh(*own) : skull();
}

const growth::WeightBrush& Document::weightBrush() const {
    const mesh::TriangleMesh& m = growthSkull().mesh();
    if (!cache_->brush || cache_->brushMesh != &m) {
        cache_->brush = std::make_unique<growth::WeightBrush>(m);
        cache_->brushMesh = &m;
    }
    return *cache_->brush;
}

std::string Document::grownKey() const {
    const project::GrowthPart& g = *project_.growth;
    Json key =
        Json::array({g.mesh ? meshKey(*g.mesh) : meshKey(project_.skull ? project_.skull->mesh : project::MeshSource{}),
                     g.layers.revision, g.ages.from, g.ages.to, growth::interpolationName(g.landmarks.interpolation)});
    for (const growth::GrowthLandmark& l : g.landmarks.landmarks) {
        Json keys = Json::array();
        for (const growth::Keyframe& k : l.keyframes) keys.push_back({k.age, vec3ToJson(k.position)});
        key.push_back({l.name, l.vertex, keys});
    }
    return key.dump();
}

const GrownSkull& Document::grownSkull() const {
    const forensic::SkullModel& model = growthSkull();
    const project::GrowthPart& g = *project_.growth;
    return cache_->grown.get(grownKey(), [&] {
        Stopwatch clock;
        auto grown = std::make_unique<GrownSkull>();
        for (const growth::GrowthLandmark& l : g.landmarks.landmarks)
            grown->deltas.push_back(growth::growthVector(l, g.ages.from, g.ages.to, g.landmarks.interpolation));
        if (g.layers.weights.vertexCount == model.mesh().vertexCount()) {
            // Equation 3 as growth::growMesh computes it, with the normals and the compiled weights reused.
            const std::string compiled =
                Json::array({g.layers.revision, g.mesh ? meshKey(*g.mesh) : meshKey(project_.skull->mesh)}).dump();
            if (!cache_->grower || cache_->growerMesh != &model.mesh() || cache_->growerKey != compiled) {
                mesh::TriangleMesh withNormals;
                withNormals.positions = model.mesh().positions;
                withNormals.faces = model.mesh().faces;
                mesh::computeAngleWeightedNormals(withNormals);
                cache_->grower.reset();
                cache_->normals = std::move(withNormals.normals);
                cache_->grower =
                    std::make_unique<growth::Grower>(model.mesh().positions, cache_->normals, g.layers.weights);
                cache_->growerMesh = &model.mesh();
                cache_->growerKey = compiled;
            }
            std::vector<growth::LandmarkGrowth> perLayer;
            for (const growth::LandmarkWeights& layer : g.layers.weights.layers) {
                std::size_t k = 0;
                while (k < g.landmarks.landmarks.size() && g.landmarks.landmarks[k].name != layer.landmark) ++k;
                if (k == g.landmarks.landmarks.size())
                    throw Error("weights layer '" + layer.landmark + "' has no growth landmark of that name");
                const auto v = static_cast<std::size_t>(g.landmarks.landmarks[k].vertex);
                perLayer.push_back(growth::landmarkGrowth(grown->deltas[k], cache_->normals.at(v)));
            }
            grown->mesh = model.mesh();
            cache_->grower->grow(perLayer, grown->mesh.positions);
            if (!grown->mesh.normals.empty()) mesh::computeAngleWeightedNormals(grown->mesh);
        } else if (g.layers.weights.vertexCount == 0) {
            grown->mesh = model.mesh();  // nothing painted yet: nothing moves
        } else {
            throw Error("growth weights for " + std::to_string(g.layers.weights.vertexCount) +
                        " vertices, the skull to grow has " + std::to_string(model.mesh().vertexCount()));
        }
        grown->growMs = clock.elapsedMs();
        return grown;
    });
}

const raycast::RayScene& Document::grownScene() const {
    const GrownSkull& grown = grownSkull();
    return cache_->grownScene.get(grownKey(), [&] { return std::make_unique<raycast::RayScene>(grown.mesh); });
}

const growth::InterpenetrationReport& Document::growthInterpenetration() const {
    const GrownSkull& grown = grownSkull();
    return cache_->interpenetration.get(grownKey(), [&] {
        return std::make_unique<growth::InterpenetrationReport>(
            growth::checkInterpenetration(growthSkull().mesh(), grown.mesh));
    });
}

bool Document::interpenetrationCurrent() const {
    return project_.growth && cache_->interpenetration.value && cache_->interpenetration.key == grownKey();
}

const std::vector<forensic::Dowel>& Document::placedDowels() const {
    const forensic::SkullModel& model = skull();
    Json key = Json::array({meshKey(project_.skull->mesh)});
    for (const forensic::Dowel& d : project_.dowels) key.push_back(geometryKey(d));
    std::vector<forensic::Dowel>& placed = cache_->placed.get(
        key.dump(),
        [&] {
            forensic::DowelSet set{project_.landmarkSet, project_.dowels};
            forensic::PlacementOptions options;
            options.context = "project";
            forensic::placeDowels(model, set, options);
            return std::make_unique<std::vector<forensic::Dowel>>(std::move(set.dowels));
        },
        true);
    for (std::size_t i = 0; i < placed.size(); ++i) placed[i].depthMm = project_.dowels[i].depthMm;  // not in the key
    return placed;
}

const reconstruction::DepthVariant& Document::depthVariant(const std::string& variant) const {
    const project::VariantChoice* choice = nullptr;
    for (const project::VariantChoice& v : project_.variants.variants)
        if (v.name == variant) choice = &v;
    if (!choice) throw Error("no variant '" + variant + "' (choose depth tables in step 5, Variants)");
    Json key = Json::array(
        {choice->name, choice->table, project_.variants.fill, project_.landmarkSet, project_.variants.tableFiles});
    for (const forensic::Dowel& d : project_.dowels) key.push_back({d.name, d.depthMm ? Json(*d.depthMm) : Json()});
    auto it = cache_->lookups.find(key.dump());
    if (it == cache_->lookups.end()) {
        forensic::DepthLookupOptions options;
        options.fill = forensic::parseFillPolicy(project_.variants.fill);
        options.catalogue = &catalogue();
        it = cache_->lookups
                 .emplace(key.dump(),
                          reconstruction::depthVariant(depthLibrary(), *choice, project_.dowels, options, "project"))
                 .first;
    }
    return it->second;
}

std::vector<double> Document::depths(const std::string& variant) const {
    return depthVariant(variant).depths;
}

methods::Reconstructor& Document::reconstructor() const {
    const std::vector<forensic::Dowel>& placed = placedDowels();
    const methods::TemplateHead& head = templateHead();
    Json key = Json::array({meshKey(project_.skull->mesh), project_.templateHead});
    Json shapeKey = key;
    for (const forensic::Dowel& d : placed) {
        key.push_back(geometryKey(d));
        forensic::Dowel shape = d;  // what a drag leaves alone
        shape.position = Vec3::Zero();
        shape.direction = Vec3::UnitZ();
        shapeKey.push_back(geometryKey(shape));
    }
    key.push_back(project::planToJson(project_.plan));
    shapeKey.push_back(project::planToJson(project_.plan));
    const std::string k = key.dump(), shape = shapeKey.dump();
    Keyed<methods::Reconstructor>& cached = cache_->reconstructor;
    if (dragPreview_ && cached.value && cached.key != k && cache_->reconstructorShape == shape) {
        // Only bases and directions changed, during a drag: move them in the cached set-up.
        methods::Reconstructor& r = *cached.value;
        for (std::size_t i = 0; i < placed.size(); ++i) {
            const forensic::Dowel& was = r.standardDowels()[i];
            if (was.position != placed[i].position || was.direction != placed[i].direction) r.previewMove(i, placed[i]);
        }
        cached.key = k;
        cache_->previewed = true;
        ++cache_->generation;
        return r;
    }
    if (!dragPreview_ && cache_->previewed) {
        cached.key.clear();  // built for other dowels than the key says: build it again
        cache_->previewed = false;
    }
    return cached.get(
        k,
        [&] {
            if (project_.variants.variants.empty()) throw Error("no depth tables chosen (step 5, Variants)");
            if (placed.empty()) throw Error("no dowels placed (step 2, Dowels)");
            const std::vector<double> first = depths(project_.variants.variants.front().name);

            const methods::ReconstructionOptions options =
                reconstruction::withPrior(project::hsplineOptions(project_.plan, head.surface.levelCount(), placed),
                                          head, project_.plan.prior, project_.plan.modeCount);
            cache_->tessellation = options.tessellation;
            auto r = std::make_unique<methods::Reconstructor>(head.surface, reconstruction::landmarkParameters(head),
                                                              skull(), placed, first, options);
            ++cache_->builds;
            ++cache_->generation;
            cache_->reconstructorShape = shape;
            return r;
        },
        true);
}

bool Document::previewed() const {
    return cache_->previewed;
}

reconstruction::Case Document::methodCase(const std::vector<double>& depths) const {
    reconstruction::Case c;
    c.skullPath = project_.skull->mesh.path;
    c.skull = std::shared_ptr<const forensic::SkullModel>(std::shared_ptr<void>(), &skull());  // not owned
    c.projectPath = path_;
    c.dowels = forensic::DowelSet{project_.landmarkSet, placedDowels()};
    for (std::size_t i = 0; i < c.dowels.dowels.size(); ++i)
        c.snapMm.push_back((c.dowels.dowels[i].position - project_.dowels[i].position).norm());
    c.variants.push_back({});
    c.variants[0].depths = depths;
    c.fillPolicy = project_.variants.fill;
    c.tableFiles = project_.variants.tableFiles;
    c.method = project_.plan.method;
    if (c.method == methods::Method::TemplateFree) {
        if (cache_->assets.empty()) cache_->assets = forensic::assetsDirectory();
        c.networkPath = forensic::referenceNetworkFile(cache_->assets, project_.landmarkSet);
    }
    c.cylinderOutlines = project_.plan.cylinderOutlines;
    return c;
}

reconstruction::Case Document::reconstructionCase() const {
    if (project_.variants.variants.empty()) throw Error("no depth tables chosen (step 5, Variants)");
    reconstruction::Case c = methodCase({});
    c.variants.clear();
    for (const project::VariantChoice& v : project_.variants.variants) c.variants.push_back(depthVariant(v.name));
    if (c.method == methods::Method::HSpline) {
        const methods::TemplateHead& head = templateHead();
        c.templatePath = reconstruction::resolveTemplate(project_.templateHead);
        c.templateHead = std::shared_ptr<const methods::TemplateHead>(std::shared_ptr<void>(), &head);  // not owned
        c.hspline = project::hsplineOptions(project_.plan, head.surface.levelCount(), c.dowels.dowels);
        c.prior = project_.plan.prior;
        c.modeCount = project_.plan.modeCount;
    }
    return c;
}

methods::ReconstructionMethod& Document::method() const {
    if (project_.plan.method == methods::Method::HSpline) return reconstructor();
    if (project_.variants.variants.empty()) throw Error("no depth tables chosen (step 5, Variants)");
    face(project_.variants.variants.front().name);  // sets the method up
    return *cache_->otherMethod.value;
}

methods::MethodFace Document::methodFace(const std::string& variant) const {
    const Face& f = face(variant);
    methods::MethodFace m;
    m.depths = f.fitted.depths;
    m.tips = f.fitted.tips;
    m.mesh = f.mesh;
    m.ms = f.fitted.fitMs + f.fitted.tessellateMs;
    if (project_.plan.method != methods::Method::HSpline) {
        m.figures = f.figures;
        return m;
    }
    for (std::size_t i = 0; i < project_.dowels.size(); ++i) {
        m.residualMm.push_back(f.fitted.fit.residuals[i].distance);
        m.normalAngleDeg.push_back(f.fitted.fit.residuals[i].normalAngleDeg);
    }
    m.figures = {{"converged", f.fitted.fit.converged},
                 {"iterations", f.fitted.fit.iterations},
                 {"fit_ms", f.fitted.fitMs},
                 {"tessellate_ms", f.fitted.tessellateMs},
                 {"sculpt_ms", f.sculptMs},
                 {"sculpted", !project_.sculpt.empty()}};
    return m;
}

const Face& Document::otherMethodFace(const std::string& variant) const {
    const std::vector<forensic::Dowel>& placed = placedDowels();
    if (placed.empty()) throw Error("no dowels placed (step 2, Dowels)");
    Json key =
        Json::array({methods::methodName(project_.plan.method), meshKey(project_.skull->mesh), project_.landmarkSet});
    for (const forensic::Dowel& d : placed) key.push_back(geometryKey(d));
    if (project_.plan.method == methods::Method::Cylinder)
        for (const auto& outline : project_.plan.cylinderOutlines) {
            Json points = Json::array();
            for (const Vec3& q : outline) points.push_back(vec3ToJson(q));
            key.push_back(std::move(points));
        }
    const std::string k = key.dump();
    const std::vector<double> d = depths(variant);
    Cache::FaceEntry& entry = cache_->faces[variant];
    if (entry.methodKey != k || entry.depths != d) {
        entry.methodKey.clear();
        Face face;
        face.variant = variant;
        face.fitted.depths = d;
        Stopwatch clock;
        methods::ReconstructionMethod& method = cache_->otherMethod.get(
            k, [&] { return reconstruction::makeMethod(methodCase(d)); }, true);
        methods::MethodFace made = method.face(d);
        if (project_.plan.method == methods::Method::Cylinder) {
            const Json setup = method.setupReport();
            face.holesFilled = setup.at("holes_filled").get<int>();
            face.outlineFilled = setup.at("outline_filled").get<int>();
        }
        face.figures = made.figures;
        face.fitted.tips = std::move(made.tips);
        face.fitted.mesh = std::move(made.mesh);
        face.fitted.fitMs = clock.elapsedMs();
        face.mesh = face.fitted.mesh;
        entry.face = std::move(face);
        entry.depths = d;
        entry.methodKey = k;
        entry.generation = -1;  // an H-spline face is made again when the method returns
        ++cache_->fits;
    }
    return entry.face;
}

const Face& Document::face(const std::string& variant) const {
    if (project_.plan.method != methods::Method::HSpline) return otherMethodFace(variant);
    methods::Reconstructor& recon = reconstructor();
    const std::vector<double> d = depths(variant);
    Cache::FaceEntry& entry = cache_->faces[variant];
    if (entry.generation != cache_->generation || entry.depths != d || !entry.methodKey.empty()) {
        entry.methodKey.clear();
        entry.generation = -1;
        entry.face.variant = variant;
        entry.face.fitted = recon.reconstruct(d);
        entry.generation = cache_->generation;
        entry.depths = d;
        entry.sculpted = false;
        ++cache_->fits;
    }
    if (!entry.sculpted || entry.sculpt != project_.sculpt) {
        Stopwatch clock;
        entry.sculpted = false;
        entry.face.surface = entry.face.fitted.surface;
        applySculpt(entry.face.surface, project_.sculpt);
        if (project_.sculpt.empty())
            entry.face.mesh = entry.face.fitted.mesh;
        else
            spline::tessellate(entry.face.surface.flattened(), cache_->tessellation, entry.face.mesh);
        entry.face.sculptMs = clock.elapsedMs();
        entry.sculpt = project_.sculpt;
        entry.sculpted = true;
    }
    return entry.face;
}

const Face& Document::activeFace() const {
    if (project_.variants.active.empty()) throw Error("no variant chosen (step 5, Variants)");
    return face(project_.variants.active);
}

int Document::reconstructorBuilds() const {
    return cache_->builds;
}

int Document::fits() const {
    return cache_->fits;
}

}  // namespace likeness::document
