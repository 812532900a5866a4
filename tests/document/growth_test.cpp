// The Growth workspace's document side: the growth part round-trips in the project file with its landmark
// and weight files (also with no landmark yet, and back through undo and redo to a save that named those
// files), a brush stroke is one undo step that undo reverts exactly, the grown skull equals the
// growth module's own result, and "use the grown skull" is undone back to the original skull.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "document/document_fixtures.h"
#include "document/growth_colours.h"
#include "document/growth_commands.h"
#include "growth/growth_model.h"
#include "mesh/mesh_reader.h"
#include "project/project_file.h"
#include "raycast/raycast_fixtures.h"

using namespace likeness;
using namespace likeness::document;
using namespace likeness::project;
using namespace likeness::document::test;

namespace {

// A project whose skull is an outward icosphere of radius 50 mm (642 vertices) saved in `folder`.
Project sphereProject(const TempFolder& folder) {
    mesh::writeMesh(folder.file("sphere.ply"), likeness::testing::icosphere(3, 50.0));
    Project p;
    p.skull = SkullSource{MeshSource{folder.file("sphere.ply"), 1.0}, std::nullopt};
    return p;
}

// Every weight of every layer, for exact comparisons.
std::vector<float> allWeights(const growth::GrowthWeights& w) {
    std::vector<float> out;
    for (const growth::LandmarkWeights& l : w.layers)
        for (int v = 0; v < static_cast<int>(w.vertexCount); ++v) {
            out.push_back(l.expansion.get(v));
            out.push_back(l.shift.get(v));
        }
    return out;
}

// The vertex of `mesh` nearest to `p`.
int vertexNear(const mesh::TriangleMesh& mesh, const Vec3& p) {
    int best = 0;
    for (std::size_t v = 1; v < mesh.vertexCount(); ++v)
        if ((mesh.positions[v] - p).squaredNorm() < (mesh.positions[best] - p).squaredNorm())
            best = static_cast<int>(v);
    return best;
}

}  // namespace

TEST_CASE("the growth part saves with the project and loads back to the same bytes", "[studio][growth]") {
    TempFolder tmp("growth_roundtrip");
    Document document(sphereProject(tmp));
    CommandStack stack(document);
    stack.execute(startGrowth(std::nullopt, {}, {}, GrowthAges{6.0, 12.0}));
    const int top = vertexNear(document.growthSkull().mesh(), Vec3(0, 0, 50));
    stack.execute(addGrowthLandmark("vertex", top));
    stack.execute(setLandmarkPosition("vertex", 12.0, Vec3(0.25, 1.0 / 3.0, 57.5)));
    growth::AutoWeightOptions o;
    o.radiusMm = 45;
    o.expansionShare = 0.25;
    stack.execute(automaticGrowthWeights(o));
    const std::string path = tmp.file("case.likeness.json");
    document.save(path);

    const std::string project = readText(path);
    CHECK(project.find("\"landmarks\": \"case.growth-landmarks.json\"") != std::string::npos);
    CHECK(project.find("\"weights\": \"case.growth-weights.json\"") != std::string::npos);
    const std::string landmarks = readText(tmp.file("case.growth-landmarks.json"));
    const std::string weights = readText(tmp.file("case.growth-weights.json"));

    Document reopened = Document::open(path);
    REQUIRE(reopened.project().growth);
    const GrowthPart& g = *reopened.project().growth;
    CHECK(g.ages == GrowthAges{6.0, 12.0});
    REQUIRE(g.landmarks.landmarks.size() == 1);
    CHECK(g.landmarks.landmarks[0].keyframes.back().position == Vec3(0.25, 1.0 / 3.0, 57.5));
    CHECK(allWeights(g.layers.weights) == allWeights(document.project().growth->layers.weights));
    reopened.save(path);
    CHECK(readText(path) == project);
    CHECK(readText(tmp.file("case.growth-landmarks.json")) == landmarks);
    CHECK(readText(tmp.file("case.growth-weights.json")) == weights);

    // Imported landmarks are copied into the project's own file: saving never writes over the imported one.
    const std::string imported = tmp.file("imported.json");
    writeText(imported, landmarks);
    Document other(sphereProject(tmp));
    CommandStack otherStack(other);
    otherStack.execute(startGrowth(std::nullopt, imported));
    REQUIRE(other.project().growth->landmarks.landmarks.size() == 1);
    other.save(tmp.file("other.likeness.json"));
    CHECK(readText(imported) == landmarks);
    CHECK(readText(tmp.file("other.growth-landmarks.json")).find("\"vertex\"") != std::string::npos);

    // A project without a growth part has no "growth" key (older projects read as before).
    Project plain = sphereProject(tmp);
    CHECK(projectText(plain, tmp.path().string()).find("\"growth\"") == std::string::npos);
}

TEST_CASE("a Growth workspace with no landmarks yet saves and reopens", "[studio][growth]") {
    TempFolder tmp("growth_empty");
    Document document(sphereProject(tmp));
    CommandStack stack(document);
    stack.execute(startGrowth(std::nullopt));
    const std::string path = tmp.file("empty.likeness.json");
    stack.save(path);
    const Document reopened = Document::open(path);
    REQUIRE(reopened.project().growth);
    CHECK(reopened.project().growth->landmarks.landmarks.empty());
    CHECK(reopened.savedForm() == document.savedForm());
    // The landmark files `likeness grow` takes still need landmarks.
    CHECK_THROWS_WITH(growth::readGrowthLandmarks(tmp.file("empty.growth-landmarks.json")),
                      Catch::Contains("'landmarks' must be a non-empty array"));
}

TEST_CASE("undo and redo back to a save give the saved bytes when the save named the growth files",
          "[studio][growth]") {
    TempFolder tmp("growth_names");
    Document document(sphereProject(tmp));
    CommandStack stack(document);
    stack.execute(startGrowth(std::nullopt));
    const std::string path = tmp.file("named.likeness.json");
    stack.save(path);  // names the growth files next to the project
    const std::string saved = readText(path);
    CHECK(document.savedForm() == saved);
    stack.undo();
    stack.redo();  // the growth part as the command made it, before the save named its files
    CHECK_FALSE(stack.dirty());
    CHECK(document.savedForm() == saved);
    stack.save(path);
    CHECK(readText(path) == saved);
}

TEST_CASE("a brush stroke is one undo step and undo restores the weights exactly", "[studio][growth]") {
    TempFolder tmp("growth_brush");
    Document document(sphereProject(tmp));
    CommandStack stack(document);
    stack.execute(startGrowth(std::nullopt));
    const mesh::TriangleMesh& m = document.growthSkull().mesh();
    stack.execute(addGrowthLandmark("a", vertexNear(m, Vec3(50, 0, 0))));
    growth::AutoWeightOptions o;
    o.radiusMm = 40;
    stack.execute(automaticGrowthWeights(o));
    const std::vector<float> before = allWeights(document.project().growth->layers.weights);
    const std::uint64_t revision = document.project().growth->layers.revision;
    const std::string saved = document.savedForm();
    const std::size_t steps = stack.size();

    // Three dabs of one stroke along the equator, then one of another stroke.
    for (int k = 0; k < 3; ++k) {
        growth::BrushDab dab;
        dab.center = Vec3(50 * std::cos(0.2 * k), 50 * std::sin(0.2 * k), 0);
        dab.radiusMm = 15;
        dab.strength = 0.6;
        dab.mode = k == 2 ? growth::BrushMode::Subtract : growth::BrushMode::Add;
        stack.execute(paintWeights("a", WeightLayer::Expansion, dab, 7));
    }
    CHECK(stack.size() == steps + 1);
    const std::vector<float> painted = allWeights(document.project().growth->layers.weights);
    CHECK(painted != before);
    CHECK(document.project().growth->layers.revision != revision);

    stack.undo();
    CHECK(allWeights(document.project().growth->layers.weights) == before);
    CHECK(document.project().growth->layers.revision == revision);
    CHECK(document.savedForm() == saved);
    stack.redo();
    CHECK(allWeights(document.project().growth->layers.weights) == painted);

    // A flood is one step too, and an unknown landmark changes nothing.
    stack.execute(floodWeights("a", WeightLayer::Shift, 0.5f));
    CHECK(stack.size() == steps + 2);
    CHECK(document.project().growth->layers.weights.find("a")->shift.nonZeroCount() == m.vertexCount());
    stack.undo();
    CHECK(allWeights(document.project().growth->layers.weights) == painted);
    CHECK_THROWS_AS(stack.execute(paintWeights("nobody", WeightLayer::Shift, {})), Error);
    CHECK(allWeights(document.project().growth->layers.weights) == painted);
}

TEST_CASE("a landmark and a keyframe grow the weighted vertices as the growth module does", "[studio][growth]") {
    TempFolder tmp("growth_grow");
    Document document(sphereProject(tmp));
    CommandStack stack(document);
    stack.execute(startGrowth(std::nullopt, {}, {}, GrowthAges{6.0, 6.0}));
    const mesh::TriangleMesh m = document.growthSkull().mesh();
    const int top = vertexNear(m, Vec3(0, 0, 50));
    stack.execute(addGrowthLandmark("vertex", top));
    CHECK_THROWS_AS(stack.execute(addGrowthLandmark("vertex", 0)), Error);  // names are unique
    growth::AutoWeightOptions o;
    o.radiusMm = 40;
    stack.execute(automaticGrowthWeights(o));
    // One keyframe: nothing moves at any age.
    CHECK(document.grownSkull().mesh.positions == m.positions);

    const Vec3 delta(3.0, -1.0, 4.0);
    stack.execute(setLandmarkPosition("vertex", 12.0, m.positions[static_cast<std::size_t>(top)] + delta));
    stack.execute(setGrowthAges({6.0, 9.0}));  // half way: half the growth vector
    const GrownSkull& grown = document.grownSkull();
    REQUIRE(grown.deltas.size() == 1);
    CHECK((grown.deltas[0] - 0.5 * delta).norm() < 1e-12);

    const GrowthPart& g = *document.project().growth;
    const growth::GrowResult direct = growth::growMesh(m, g.landmarks.landmarks, grown.deltas, g.layers.weights);
    CHECK(grown.mesh.positions == direct.mesh.positions);
    // Shift only (the default share): every weighted vertex moves by Δl · S, the others stay.
    int moved = 0;
    const growth::SparseWeights& shift = g.layers.weights.find("vertex")->shift;
    for (int v = 0; v < static_cast<int>(m.vertexCount()); ++v) {
        const Vec3 d = grown.mesh.positions[static_cast<std::size_t>(v)] - m.positions[static_cast<std::size_t>(v)];
        CHECK((d - grown.deltas[0] * shift.get(v)).norm() < 1e-5);
        moved += d.norm() > 1e-9 ? 1 : 0;
    }
    CHECK(moved == static_cast<int>(shift.nonZeroCount()));
    CHECK(moved > 10);

    // The influence view colours the weighted vertices in the landmark's colour and leaves the rest grey.
    const std::vector<mesh::Rgb8> colours = influenceColours(g.layers.weights);
    CHECK(colours[static_cast<std::size_t>(top)] == landmarkColour(0));
    CHECK(colours[static_cast<std::size_t>(vertexNear(m, Vec3(0, 0, -50)))] == kUnweightedColour);
}

TEST_CASE("the grown skull goes to the reconstruction and undo restores the skull", "[studio][growth]") {
    TempFolder tmp("growth_use");
    Project p = sphereProject(tmp);
    forensic::Dowel d;
    d.name = "vertex";
    d.position = Vec3(0, 0, 50);
    p.dowels = {d};
    Document document(p);
    document.save(tmp.file("case.likeness.json"));
    CommandStack stack(document);
    stack.execute(startGrowth(std::nullopt, {}, {}, GrowthAges{6.0, 12.0}));
    const mesh::TriangleMesh m = document.growthSkull().mesh();
    const int top = vertexNear(m, Vec3(0, 0, 50));
    stack.execute(addGrowthLandmark("vertex", top));
    stack.execute(floodWeights("vertex", WeightLayer::Shift, 1.0f));  // every vertex shifts by Δl
    stack.execute(setLandmarkPosition("vertex", 12.0, m.positions[static_cast<std::size_t>(top)] + Vec3(0, 0, 10)));
    const std::optional<SkullSource> original = document.project().skull;
    const std::string saved = document.savedForm();

    stack.execute(useGrownSkull());
    const Project& now = document.project();
    REQUIRE(now.skull);
    CHECK(now.skull->mesh.path == tmp.file("sphere.grown-6-12y.ply"));
    CHECK(now.growth->originalSkull == original);
    CHECK(now.growth->mesh == original->mesh);  // growing goes on from the original skull
    CHECK((document.skull().mesh().positions[0] - (m.positions[0] + Vec3(0, 0, 10))).norm() < 1e-4);
    CHECK((now.dowels[0].position - Vec3(0, 0, 60)).norm() < 1e-4);  // the dowel rode along
    CHECK(document.growthSkull().mesh().positions == m.positions);

    stack.undo();
    CHECK(document.project().skull == original);
    CHECK(document.savedForm() == saved);
    CHECK(document.skull().mesh().positions == m.positions);
}
