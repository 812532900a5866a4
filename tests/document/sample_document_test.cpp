// The sample case as a document (when tools/setup.sh has prepared it; skipped otherwise): it refits
// through all 32 tips, obese changes the face, and a nose-tip edit at the finest level survives variant
// switches and refits; a dowel drag refits through its tip and is one undo step; a previewed drag ends
// in the faces of a document that never previewed.

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "document/case_commands.h"
#include "document/command_stack.h"
#include "document/document_fixtures.h"
#include "document/dowel_commands.h"
#include "document/sculpt_commands.h"

using namespace likeness;
using namespace likeness::document;
using namespace likeness::project;
using namespace likeness::document::test;

namespace {

std::size_t dowelNamed(const Document& doc, const std::string& name) {
    for (std::size_t i = 0; i < doc.project().dowels.size(); ++i)
        if (doc.project().dowels[i].name == name) return i;
    FAIL("no dowel " << name);
    return 0;
}

// The nose tip's control point on the finest level: the most anterior editable point within 25 mm of the
// midpoint of the end-of-nasals and mid-philtrum tips.
ControlIndex noseTip(const Document& doc) {
    const Face& face = doc.activeFace();
    const Vec3 mid =
        0.5 * (face.fitted.tips[dowelNamed(doc, "end-of-nasals")] + face.fitted.tips[dowelNamed(doc, "mid-philtrum")]);
    const Vec3 front = doc.project().orientation->front;
    const int level = face.surface.levelCount() - 1;
    ControlIndex best{0, 0};
    double most = -1e9;
    for (const ControlIndex& ij : face.surface.activeControlPoints(level)) {
        const Vec3 p = face.surface.controlPoint(level, ij[0], ij[1]);
        if ((p - mid).norm() < 25.0 && p.dot(front) > most) {
            most = p.dot(front);
            best = ij;
        }
    }
    REQUIRE(most > -1e9);
    return best;
}

// The sculpted offset of `face` at a control point: the sculpted surface's local offset minus the fitted.
Vec3 sculptedOffset(const Face& face, int level, const ControlIndex& ij) {
    return face.surface.offset(level, ij[0], ij[1]) - face.fitted.surface.offset(level, ij[0], ij[1]);
}

double maxTip(const Face& face, std::size_t standard) {
    double worst = 0;
    for (std::size_t i = 0; i < standard; ++i) worst = std::max(worst, face.fitted.fit.residuals[i].distance);
    return worst;
}

}  // namespace

TEST_CASE("The sample document", "[studio][sample]") {
    const std::string sample = sampleDirectory();
    if (sample.empty()) {
        SUCCEED("the sample case is not prepared (tools/setup.sh; LIKENESS_SAMPLE_DIR)");
        return;
    }
    Document doc = documentFromCase(sampleCase(sample));
    CommandStack stack(doc);

    SECTION("refits through its tips, switches variants and keeps a sculpted nose tip") {
        REQUIRE(doc.project().dowels.size() == 32);
        REQUIRE(doc.project().orientation);
        for (const VariantChoice& v : doc.project().variants.variants) {
            INFO(v.name);
            CHECK(maxTip(doc.face(v.name), 32) < 0.05);
        }
        CHECK(doc.project().variants.active == "normal");

        // A raised nose tip on the finest level, 3 mm along the face's front, with a 6 mm soft selection.
        const int finest = doc.activeFace().surface.levelCount() - 1;
        const ControlIndex tip = noseTip(doc);
        const mesh::TriangleMesh plain = doc.activeFace().mesh;
        stack.execute(moveControlPoints(finest, tip, 3.0 * doc.project().orientation->front, 6.0));
        const Vec3 edit = doc.project().sculpt.offsets.at(finest).at(tip);
        CHECK(edit.norm() == Approx(3.0).epsilon(1e-9));
        CHECK((sculptedOffset(doc.activeFace(), finest, tip) - edit).norm() < 1e-9);
        const Vec3 raisedOnNormal = doc.activeFace().surface.controlPoint(finest, tip[0], tip[1]);

        // Obese: a different face, the same sculpted offset.
        stack.execute(setActiveVariant("obese"));
        const Face& obese = doc.activeFace();
        CHECK(maxTip(obese, 32) < 0.05);
        double change = 0;
        for (std::size_t k = 0; k < plain.vertexCount(); ++k)
            change = std::max(change, (obese.mesh.positions[k] - plain.positions[k]).norm());
        CHECK(change > 2.0);
        CHECK((sculptedOffset(obese, finest, tip) - edit).norm() < 1e-9);
        const Vec3 raisedObese = obese.surface.controlPoint(finest, tip[0], tip[1]);
        CHECK((raisedObese - obese.fitted.surface.controlPoint(finest, tip[0], tip[1])).norm() > 2.0);
        CHECK((raisedObese - raisedOnNormal).norm() > 0.5);

        // A refit after a moved dowel (a new Reconstructor) keeps it too.
        const int builds = doc.reconstructorBuilds();
        const std::size_t chin = dowelNamed(doc, "mental-eminence");
        stack.execute(moveDowel(chin, doc.project().dowels[chin].position + Vec3(1.5, 0, -1.0)));
        const Face& refit = doc.activeFace();
        CHECK(doc.reconstructorBuilds() == builds + 1);
        CHECK(maxTip(refit, 32) < 0.05);
        CHECK((sculptedOffset(refit, finest, tip) - edit).norm() < 1e-9);

        // And a saved project reloads identically.
        TempFolder tmp("sample");
        stack.save(tmp.file("sample.likeness.json"));
        CHECK(Document::open(tmp.file("sample.likeness.json")).savedForm() == doc.savedForm());
    }

    SECTION("a dowel drag: each move refits through the tip, and the drag is one undo step") {
        // Its time is measured by the studio's benchmark (likeness-studio --bench-frames), not here.
        doc.activeFace();
        const std::size_t i = dowelNamed(doc, "zygomatic-arch-l");
        const Vec3 start = doc.project().dowels[i].position;
        for (int k = 1; k <= 4; ++k) {
            stack.execute(moveDowel(i, start + Vec3(0.25 * k, 0, 0.15 * k), 42));
            const Face& face = doc.activeFace();
            CHECK(face.fitted.fit.residuals[i].distance < 0.05);
            CHECK(face.fitted.fit.converged);
        }
        CHECK(stack.size() == 1);  // one drag, one undo step
        // A depth typed by hand: the same Reconstructor, a refit only.
        const int builds = doc.reconstructorBuilds();
        stack.execute(setDowelDepth(i, 9.5));
        const Face& typed = doc.activeFace();
        CHECK(doc.reconstructorBuilds() == builds);
        CHECK(typed.fitted.fit.residuals[i].distance < 0.05);
        CHECK(stack.size() == 2);
    }

    SECTION("a previewed drag refits with the cached set-up and ends as if there had been no preview") {
        doc.activeFace();
        const int builds = doc.reconstructorBuilds();
        const std::size_t i = dowelNamed(doc, "zygomatic-arch-l");
        const Vec3 start = doc.project().dowels[i].position;
        doc.setDragPreview(true);
        for (int k = 1; k <= 3; ++k) {
            stack.execute(moveDowel(i, start + Vec3(0.4 * k, 0, 0.3 * k), 7));
            const Face& face = doc.activeFace();
            CHECK(doc.reconstructorBuilds() == builds);  // the cached set-up
            CHECK(doc.previewed());
            // The moved tip is met: the moved dowel's own target moved with it.
            const forensic::Dowel& moved = doc.placedDowels()[i];
            const Vec3 tip = moved.position + doc.depths(doc.project().variants.active)[i] * moved.direction;
            CHECK((face.fitted.tips[i] - tip).norm() < 1e-9);
            CHECK(face.fitted.fit.residuals[i].distance < 0.05);
        }
        doc.setDragPreview(false);
        const mesh::TriangleMesh released = doc.activeFace().mesh;
        CHECK(doc.reconstructorBuilds() == builds + 1);
        CHECK_FALSE(doc.previewed());
        CHECK(stack.size() == 1);

        // A document opened on the same project, never previewed, gives the same face to the bit.
        TempFolder tmp("preview");
        stack.save(tmp.file("moved.likeness.json"));
        const Document fresh = Document::open(tmp.file("moved.likeness.json"));
        const mesh::TriangleMesh& expected = fresh.activeFace().mesh;
        REQUIRE(expected.vertexCount() == released.vertexCount());
        CHECK(maxDistance(expected, released) == 0.0);

        // Undone, the face is the one before the drag.
        stack.undo();
        const Document original = documentFromCase(sampleCase(sample));
        CHECK(maxDistance(original.activeFace().mesh, doc.activeFace().mesh) == 0.0);
    }

    SECTION("the other methods give a face per variant through the same case, and the H-spline comes back") {
        const mesh::TriangleMesh hsplineFace = doc.activeFace().mesh;
        for (const methods::Method method : {methods::Method::TemplateFree, methods::Method::Cylinder}) {
            INFO(methods::methodName(method));
            PlanSpec plan = doc.project().plan;
            plan.method = method;
            stack.execute(setPlan(plan));
            const Face& normal = doc.face("normal");
            CHECK(normal.mesh.faceCount() > 1000);
            CHECK(normal.fitted.tips.size() == 32);
            const mesh::TriangleMesh normalMesh = normal.mesh;
            const Face& obese = doc.face("obese");
            REQUIRE(obese.mesh.vertexCount() == normalMesh.vertexCount());
            CHECK(maxDistance(obese.mesh, normalMesh) > 2.0);  // the obese depths move the skin out
            // No control points to sculpt.
            CHECK_THROWS_WITH(stack.execute(moveControlPoints(1, {8, 8}, Vec3(0, 0, 1), 0)),
                              Catch::Contains("choose the H-spline method"));
            // The project keeps the method.
            TempFolder tmp("method");
            stack.save(tmp.file("method.likeness.json"));
            CHECK(Document::open(tmp.file("method.likeness.json")).project().plan.method == method);
        }
        stack.undo();
        stack.undo();
        CHECK(doc.project().plan.method == methods::Method::HSpline);
        const mesh::TriangleMesh& back = doc.activeFace().mesh;
        REQUIRE(back.vertexCount() == hsplineFace.vertexCount());
        CHECK(maxDistance(back, hsplineFace) == 0.0);
    }

    SECTION("the automatic placement places every landmark, the tilt corrects it, and one undo restores the case") {
        const std::string before = doc.savedForm();
        forensic::RhinePlacementReport report;
        const forensic::DowelSet placed = automaticDowels(doc, 0.0, &report);
        REQUIRE(placed.dowels.size() == 32);
        stack.execute(placeAutomatically(placed));
        REQUIRE(doc.project().dowels.size() == 32);  // re-placed, none added
        for (const forensic::Dowel& d : placed.dowels) {
            const forensic::Dowel& now = doc.project().dowels[dowelNamed(doc, d.name)];
            CHECK((now.position - d.position).norm() < 1e-6);  // on the bone already
            CHECK(!now.hasDirection);                          // the skull normal again
        }
        CHECK(maxTip(doc.activeFace(), 32) < 0.05);  // the face follows the new dowels
        // The user's tilt turns the frame the landmarks are found in: the vertical rules land elsewhere.
        forensic::RhinePlacementReport tilted;
        const forensic::DowelSet other = automaticDowels(doc, 8.0, &tilted);
        const Mat3 turn = tilted.frame.rotation * report.frame.rotation.transpose();
        CHECK(std::abs(Eigen::AngleAxisd(turn).angle() - 8.0 * M_PI / 180.0) < 1e-6);
        double shift = 0;
        for (std::size_t i = 0; i < other.dowels.size(); ++i)
            shift = std::max(shift, (other.dowels[i].position - placed.dowels[i].position).norm());
        CHECK(shift > 1.0);
        stack.undo();
        CHECK(doc.savedForm() == before);
        // Another catalogue is not placed automatically; the document stays as it was.
        stack.execute(setLandmarkSet("helmer"));
        CHECK_THROWS_WITH(automaticDowels(doc, 0.0), Catch::Contains("only the Rhine catalogue"));
        forensic::DowelSet wrong = placed;
        CHECK_THROWS_WITH(stack.execute(placeAutomatically(wrong)), Catch::Contains("helmer"));
    }

    SECTION("a cylinder outline fills the grid inside it from its rim; it is saved, undone and checked") {
        PlanSpec plan = doc.project().plan;
        plan.method = methods::Method::Cylinder;
        stack.execute(setPlan(plan));
        const Face plain = doc.face("normal");
        REQUIRE(plain.outlineFilled == 0);
        // A triangle over the forehead, through three dowels.
        const std::vector<Vec3> outline = {
            doc.project().dowels[dowelNamed(doc, "supraglabella")].position,
            doc.project().dowels[dowelNamed(doc, "frontal-eminence-l")].position + Vec3(0, 0, 30),
            doc.project().dowels[dowelNamed(doc, "frontal-eminence-r")].position + Vec3(0, 0, 30)};
        CHECK_THROWS_WITH(stack.execute(addCylinderOutline(outline)), Catch::Contains("from the skull"));
        const std::vector<Vec3> onBone = {doc.project().dowels[dowelNamed(doc, "supraglabella")].position,
                                          doc.project().dowels[dowelNamed(doc, "frontal-eminence-l")].position,
                                          doc.project().dowels[dowelNamed(doc, "frontal-eminence-r")].position};
        stack.execute(addCylinderOutline(onBone));
        const Face& filled = doc.face("normal");
        CHECK(filled.outlineFilled > 5);
        REQUIRE(filled.mesh.vertexCount() == plain.mesh.vertexCount());
        CHECK(maxDistance(filled.mesh, plain.mesh) > 0.0);
        TempFolder tmp("outline");
        stack.save(tmp.file("outline.likeness.json"));
        CHECK(Document::open(tmp.file("outline.likeness.json")).project().plan.cylinderOutlines.size() == 1);
        stack.undo();
        CHECK(maxDistance(doc.face("normal").mesh, plain.mesh) == 0.0);
        CHECK_THROWS_WITH(stack.execute(removeCylinderOutline(0)), Catch::Contains("no cylinder outline 1"));
        CHECK_THROWS_WITH(stack.execute(addCylinderOutline({onBone[0], onBone[1]})),
                          Catch::Contains("at least 3 points"));
    }
}
