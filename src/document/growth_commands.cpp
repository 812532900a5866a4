#include "document/growth_commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <unordered_map>

#include "core/error.h"
#include "growth/growth_landmark_file.h"
#include "growth/growth_weights_file.h"
#include "mesh/mesh_writer.h"
#include "project/project_file.h"

namespace likeness::document {
namespace {

namespace fs = std::filesystem;

const project::GrowthPart& growthOf(const Document& document) {
    if (!document.project().growth) throw Error("the Growth workspace is not started (open it in the Growth tab)");
    return *document.project().growth;
}

std::size_t landmarkIndex(const project::GrowthPart& g, const std::string& name) {
    for (std::size_t i = 0; i < g.landmarks.landmarks.size(); ++i)
        if (g.landmarks.landmarks[i].name == name) return i;
    throw Error("no growth landmark '" + name + "'");
}

growth::SparseWeights& layerOf(project::GrowthPart& g, const std::string& landmark, WeightLayer layer) {
    growth::LandmarkWeights* w = g.layers.weights.find(landmark);
    if (!w) throw Error("no weight layers for growth landmark '" + landmark + "'");
    return layer == WeightLayer::Expansion ? w->expansion : w->shift;
}

// The layer pair for a landmark set: sized to the mesh, one pair per landmark (empty where the weights had
// none), in the landmarks' order.
growth::GrowthWeights alignedWeights(const growth::GrowthWeights& weights,
                                     const std::vector<growth::GrowthLandmark>& landmarks, std::size_t vertexCount) {
    growth::GrowthWeights out;
    out.vertexCount = vertexCount;
    out.noGrowth = weights.noGrowth;
    for (const growth::GrowthLandmark& l : landmarks) {
        if (const growth::LandmarkWeights* w = weights.find(l.name)) {
            out.layers.push_back(*w);
            out.layers.back().vertex = l.vertex;
        } else {
            out.addLayers(l.name, l.vertex);
        }
    }
    return out;
}

// A member of the growth part replaced by a computed value (like ReplaceCommand for Project members).
template <typename T>
class GrowthFieldCommand final : public Command {
  public:
    GrowthFieldCommand(std::string name, T project::GrowthPart::*field,
                       std::function<T(const Document&, const project::GrowthPart&)> compute, std::string mergeKey = {})
        : name_(std::move(name)), field_(field), compute_(std::move(compute)), mergeKey_(std::move(mergeKey)) {}

    std::string name() const override { return name_; }
    void redo(Document& document) override {
        if (!after_) {
            const project::GrowthPart& g = growthOf(document);
            T next = compute_(document, g);  // throws before anything changes
            before_ = g.*field_;
            after_ = std::move(next);
            compute_ = nullptr;
        }
        document.edit().growth.value().*field_ = *after_;
    }
    void undo(Document& document) override { document.edit().growth.value().*field_ = *before_; }
    bool merge(const Command& next) override {
        const auto* other = dynamic_cast<const GrowthFieldCommand<T>*>(&next);
        if (!other || mergeKey_.empty() || other->mergeKey_ != mergeKey_ || other->field_ != field_) return false;
        after_ = other->after_;
        return true;
    }

  private:
    std::string name_;
    T project::GrowthPart::*field_;
    std::function<T(const Document&, const project::GrowthPart&)> compute_;
    std::string mergeKey_;
    std::optional<T> before_, after_;
};

// The whole project before and after a change of several parts at once (the grown skull: skull, dowels and
// growth part together).
class ProjectCommand final : public Command {
  public:
    ProjectCommand(std::string name, std::function<project::Project(const Document&)> compute)
        : name_(std::move(name)), compute_(std::move(compute)) {}
    std::string name() const override { return name_; }
    void redo(Document& document) override {
        if (!after_) {
            project::Project next = compute_(document);
            before_ = document.project();
            after_ = std::move(next);
            compute_ = nullptr;
        }
        document.edit() = *after_;
    }
    void undo(Document& document) override { document.edit() = *before_; }

  private:
    std::string name_;
    std::function<project::Project(const Document&)> compute_;
    std::optional<project::Project> before_, after_;
};

// Weight edits on one layer, kept as (vertex, before, after) so that undo and redo restore them exactly;
// the dabs of one stroke merge into one command.
class StrokeCommand final : public Command {
  public:
    using Apply = std::function<std::vector<growth::WeightChange>(const Document&, growth::SparseWeights&)>;
    StrokeCommand(std::string name, std::string landmark, WeightLayer layer, Apply apply, std::uint64_t stroke)
        : name_(std::move(name)),
          landmark_(std::move(landmark)),
          layer_(layer),
          apply_(std::move(apply)),
          stroke_(stroke) {}

    std::string name() const override { return name_; }
    void redo(Document& document) override {
        growthOf(document);
        growth::SparseWeights& weights = layerOf(document.edit().growth.value(), landmark_, layer_);
        project::GrowthLayers& layers = document.edit().growth->layers;
        if (apply_) {
            const std::vector<growth::WeightChange> changes = apply_(document, weights);  // throws before changing
            for (const growth::WeightChange& c : changes) record(c);
            before_ = layers.revision;
            after_ = project::nextGrowthRevision();
            apply_ = nullptr;
        } else {
            for (const growth::WeightChange& c : changes_) weights.set(c.vertex, c.after);
        }
        layers.revision = after_;
    }
    void undo(Document& document) override {
        growth::SparseWeights& weights = layerOf(document.edit().growth.value(), landmark_, layer_);
        for (const growth::WeightChange& c : changes_) weights.set(c.vertex, c.before);
        weights.compact();
        document.edit().growth->layers.revision = before_;
    }
    bool merge(const Command& next) override {
        const auto* other = dynamic_cast<const StrokeCommand*>(&next);
        if (!other || stroke_ == 0 || other->stroke_ != stroke_ || other->landmark_ != landmark_ ||
            other->layer_ != layer_)
            return false;
        for (const growth::WeightChange& c : other->changes_) record(c);
        after_ = other->after_;
        return true;
    }

  private:
    // The first `before` of a vertex and its latest `after`.
    void record(const growth::WeightChange& c) {
        const auto [it, added] = index_.try_emplace(c.vertex, changes_.size());
        if (added)
            changes_.push_back(c);
        else
            changes_[it->second].after = c.after;
    }

    std::string name_, landmark_;
    WeightLayer layer_;
    Apply apply_;
    std::uint64_t stroke_ = 0;
    std::vector<growth::WeightChange> changes_;
    std::unordered_map<int, std::size_t> index_;
    std::uint64_t before_ = 0, after_ = 0;
};

void checkFinite(const Vec3& p, const std::string& what) {
    if (!p.allFinite()) throw Error(what + ": the position must be finite");
}

std::string ageText(double age) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", age);
    return text;
}

}  // namespace

const char* weightLayerName(WeightLayer layer) {
    return layer == WeightLayer::Expansion ? "expansion" : "shift";
}

std::unique_ptr<Command> startGrowth(const std::optional<project::MeshSource>& mesh, const std::string& landmarksFile,
                                     const std::string& weightsFile, const std::optional<project::GrowthAges>& ages) {
    return replacePart("Start the Growth workspace", &project::Project::growth, [=](const Document& document) {
        if (!mesh && !document.project().skull) throw Error("the Growth workspace needs a skull (step 1, Skull)");
        const mesh::TriangleMesh& m = mesh ? document.loadGrowthMesh(*mesh).mesh() : document.skull().mesh();
        project::GrowthPart g;
        g.mesh = mesh;
        if (document.project().growth) g.originalSkull = document.project().growth->originalSkull;
        growth::GrowthWeights weights;
        if (!landmarksFile.empty()) {
            g.landmarks = growth::readGrowthLandmarks(landmarksFile);
            growth::checkLandmarksOnMesh(g.landmarks, m, landmarksFile);
        }
        if (!weightsFile.empty()) {
            weights = growth::readGrowthWeights(weightsFile);
            if (weights.vertexCount != m.vertexCount())
                throw Error(weightsFile + ": weights for " + std::to_string(weights.vertexCount) +
                            " vertices, the mesh has " + std::to_string(m.vertexCount()));
        }
        g.layers.weights = alignedWeights(weights, g.landmarks.landmarks, m.vertexCount());
        g.layers.revision = project::nextGrowthRevision();
        if (ages) {
            g.ages = *ages;
        } else if (!g.landmarks.landmarks.empty()) {
            g.ages = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
            for (const growth::GrowthLandmark& l : g.landmarks.landmarks) {
                g.ages.from = std::min(g.ages.from, l.keyframes.front().age);
                g.ages.to = std::max(g.ages.to, l.keyframes.back().age);
            }
            if (g.ages.to <= g.ages.from) g.ages.to = g.ages.from + 6.0;
        }
        if (!std::isfinite(g.ages.from) || !std::isfinite(g.ages.to)) throw Error("growth ages must be finite");
        return std::optional<project::GrowthPart>(std::move(g));
    });
}

std::unique_ptr<Command> addGrowthLandmark(const std::string& name, int vertex) {
    return replacePart("Add growth landmark " + name, &project::Project::growth, [=](const Document& document) {
        project::GrowthPart g = growthOf(document);
        if (name.empty()) throw Error("a growth landmark needs a name");
        if (g.landmarks.find(name)) throw Error("there is a growth landmark '" + name + "' already");
        const mesh::TriangleMesh& m = document.growthSkull().mesh();
        if (vertex < 0 || static_cast<std::size_t>(vertex) >= m.vertexCount())
            throw Error("growth landmark '" + name + "': vertex " + std::to_string(vertex) + " is not on the mesh (" +
                        std::to_string(m.vertexCount()) + " vertices)");
        growth::GrowthLandmark l;
        l.name = name;
        l.vertex = vertex;
        l.keyframes.push_back({g.ages.from, m.positions[static_cast<std::size_t>(vertex)]});
        g.landmarks.landmarks.push_back(l);
        if (g.layers.weights.vertexCount == 0) g.layers.weights.vertexCount = m.vertexCount();
        g.layers.weights.addLayers(name, vertex);
        g.layers.revision = project::nextGrowthRevision();
        return std::optional<project::GrowthPart>(std::move(g));
    });
}

std::unique_ptr<Command> renameGrowthLandmark(const std::string& name, const std::string& newName) {
    return replacePart("Rename growth landmark " + name, &project::Project::growth, [=](const Document& document) {
        project::GrowthPart g = growthOf(document);
        const std::size_t i = landmarkIndex(g, name);
        if (newName.empty()) throw Error("a growth landmark needs a name");
        if (newName != name && g.landmarks.find(newName))
            throw Error("there is a growth landmark '" + newName + "' already");
        g.landmarks.landmarks[i].name = newName;
        if (growth::LandmarkWeights* w = g.layers.weights.find(name)) w->landmark = newName;
        g.layers.revision = project::nextGrowthRevision();
        return std::optional<project::GrowthPart>(std::move(g));
    });
}

std::unique_ptr<Command> removeGrowthLandmark(const std::string& name) {
    return replacePart("Remove growth landmark " + name, &project::Project::growth, [=](const Document& document) {
        project::GrowthPart g = growthOf(document);
        g.landmarks.landmarks.erase(g.landmarks.landmarks.begin() +
                                    static_cast<std::ptrdiff_t>(landmarkIndex(g, name)));
        std::erase_if(g.layers.weights.layers, [&](const growth::LandmarkWeights& w) { return w.landmark == name; });
        g.layers.revision = project::nextGrowthRevision();
        return std::optional<project::GrowthPart>(std::move(g));
    });
}

std::unique_ptr<Command> setLandmarkPosition(const std::string& name, double age, const Vec3& position,
                                             std::uint64_t drag) {
    const std::string key = drag ? "landmark:" + name + ":" + ageText(age) + ":" + std::to_string(drag) : "";
    return std::make_unique<GrowthFieldCommand<growth::GrowthLandmarkSet>>(
        "Move " + name + " at " + ageText(age) + " years", &project::GrowthPart::landmarks,
        [=](const Document&, const project::GrowthPart& g) {
            checkFinite(position, "growth landmark '" + name + "'");
            if (!std::isfinite(age)) throw Error("growth landmark '" + name + "': the age must be finite");
            growth::GrowthLandmarkSet set = g.landmarks;
            std::vector<growth::Keyframe>& keys = set.landmarks[landmarkIndex(g, name)].keyframes;
            const auto at = std::find_if(keys.begin(), keys.end(),
                                         [&](const growth::Keyframe& k) { return std::abs(k.age - age) < 1e-9; });
            if (at != keys.end())
                at->position = position;
            else
                keys.insert(std::upper_bound(keys.begin(), keys.end(), age,
                                             [](double x, const growth::Keyframe& k) { return x < k.age; }),
                            growth::Keyframe{age, position});
            return set;
        },
        key);
}

std::unique_ptr<Command> paintWeights(const std::string& landmark, WeightLayer layer, const growth::BrushDab& dab,
                                      std::uint64_t stroke) {
    return std::make_unique<StrokeCommand>(
        std::string("Paint ") + weightLayerName(layer) + " of " + landmark, landmark, layer,
        [dab](const Document& document, growth::SparseWeights& weights) {
            if (!(dab.radiusMm > 0) || !(dab.strength >= 0 && dab.strength <= 1) || !dab.center.allFinite())
                throw Error("brush: the radius must be positive and the strength within 0..1");
            return document.weightBrush().apply(weights, dab);
        },
        stroke);
}

std::unique_ptr<Command> floodWeights(const std::string& landmark, WeightLayer layer, float value) {
    return std::make_unique<StrokeCommand>(
        std::string("Flood ") + weightLayerName(layer) + " of " + landmark, landmark, layer,
        [=](const Document& document, growth::SparseWeights& weights) {
            if (!std::isfinite(value)) throw Error("flood: the weight must be finite");
            const growth::GrowthWeights& all = growthOf(document).layers.weights;
            std::vector<growth::WeightChange> changes;
            for (int v = 0; v < static_cast<int>(weights.vertexCount()); ++v) {
                const float before = weights.get(v);
                if (all.masked(v) || before == value) continue;
                changes.push_back({v, before, value});
                weights.set(v, value);
            }
            weights.compact();
            return changes;
        },
        0);
}

std::unique_ptr<Command> automaticGrowthWeights(const growth::AutoWeightOptions& options) {
    return std::make_unique<GrowthFieldCommand<project::GrowthLayers>>(
        "Automatic weights", &project::GrowthPart::layers, [=](const Document& document, const project::GrowthPart& g) {
            if (!(options.radiusMm > 0)) throw Error("automatic weights: the radius must be positive");
            project::GrowthLayers layers;
            layers.weights = growth::automaticWeights(document.growthSkull().mesh(), g.landmarks.landmarks, options);
            layers.weights.noGrowth = g.layers.weights.noGrowth;
            layers.revision = project::nextGrowthRevision();
            return layers;
        });
}

std::unique_ptr<Command> setGrowthAges(const project::GrowthAges& ages, std::uint64_t drag) {
    return std::make_unique<GrowthFieldCommand<project::GrowthAges>>(
        "Age " + ageText(ages.from) + " to " + ageText(ages.to) + " years", &project::GrowthPart::ages,
        [=](const Document&, const project::GrowthPart&) {
            for (double age : {ages.from, ages.to})
                if (!growth::plausibleAge(age))
                    throw Error("growth ages must be " + growth::ageRangeText());
            return ages;
        },
        drag ? "ages:" + std::to_string(drag) : "");
}

std::unique_ptr<Command> useGrownSkull() {
    return std::make_unique<ProjectCommand>("Use the grown skull for the reconstruction", [](const Document& document) {
        const project::GrowthPart& g = growthOf(document);
        const forensic::SkullModel& initial = document.growthSkull();
        const GrownSkull& grown = document.grownSkull();
        project::Project p = document.project();
        const project::MeshSource grownFrom = g.mesh ? *g.mesh : p.skull.value().mesh;

        const fs::path folder =
            document.path().empty() ? fs::temp_directory_path() : fs::path(document.path()).parent_path();
        const std::string file = (folder / (fs::path(grownFrom.path).stem().string() + ".grown-" +
                                            ageText(g.ages.from) + "-" + ageText(g.ages.to) + "y.ply"))
                                     .string();
        mesh::writeMesh(file, grown.mesh);

        // Dowels on the skull that grew ride along: each base moves with its closest point of it.
        const bool dowelsOnIt = p.skull && p.skull->mesh == grownFrom;
        for (forensic::Dowel& d : p.dowels) {
            if (!dowelsOnIt) break;
            const raycast::ClosestPoint c = initial.scene().closestPoint(d.position);
            if (c.face < 0) continue;
            const Vec3i& f = initial.mesh().faces[static_cast<std::size_t>(c.face)];
            const double u = c.barycentric.x(), v = c.barycentric.y();
            const auto at = [&](int k) { return grown.mesh.positions[static_cast<std::size_t>(f[k])]; };
            d.position += (1 - u - v) * at(0) + u * at(1) + v * at(2) - c.point;
            if (!d.position.allFinite())
                throw Error("use the grown skull: dowel '" + d.name + "' would move to a non-finite position");
        }
        if (!p.growth->originalSkull && p.skull) p.growth->originalSkull = p.skull;
        p.growth->mesh = grownFrom;
        p.skull = project::SkullSource{project::MeshSource{file, 1.0}, std::nullopt};
        return p;
    });
}

int nearestVertex(const mesh::TriangleMesh& mesh, const raycast::Hit& hit) {
    if (!hit.hit || hit.face < 0 || static_cast<std::size_t>(hit.face) >= mesh.faceCount()) return -1;
    const Vec3i& f = mesh.faces[static_cast<std::size_t>(hit.face)];
    int best = f[0];
    for (int k = 1; k < 3; ++k)
        if ((mesh.positions[static_cast<std::size_t>(f[k])] - hit.point).squaredNorm() <
            (mesh.positions[static_cast<std::size_t>(best)] - hit.point).squaredNorm())
            best = f[k];
    return best;
}

}  // namespace likeness::document
