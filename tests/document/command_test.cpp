// Every command kind: do -> undo gives the saved form byte-identical to before, redo the same as after do;
// a failing command throws Error and leaves the document byte-identical; merging, clean state, autosave and
// the reuse of the Reconstructor.
#include <fstream>
#include <functional>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "document/case_commands.h"
#include "document/command_stack.h"
#include "document/document_fixtures.h"
#include "document/dowel_commands.h"
#include "document/sculpt_commands.h"
#include "forensic/assets_directory.h"
#include "mesh/mesh_reader.h"
#include "project/project_file.h"

using namespace likeness;
using namespace likeness::document;
using namespace likeness::project;
using namespace likeness::document::test;

namespace {

using Make = std::function<std::unique_ptr<Command>(const Document&)>;

struct Kind {
    std::string what;
    Make setup;  // run (and kept) first, or empty
    Make command;
};

// A point near the skull beside dowel `index` (snapped by the commands).
Vec3 besideDowel(const Document& doc, std::size_t index, const Vec3& by) {
    return doc.project().dowels[index].position + by;
}

// The artist's own depth tables: Rhine's American Caucasian tables as a "lab-population", with the
// male normal nasion set to 9.87 mm (to tell the tables apart).
std::string writeUserTables(const TempFolder& tmp, const std::string& population = "lab-population") {
    std::ifstream in(forensic::assetsDirectory() + "/tissue-depth/b1_rhine_american_caucasian.csv");
    REQUIRE(in);
    std::string out, line;
    std::getline(in, line);
    out += line + "\n";
    while (std::getline(in, line)) {
        std::size_t at = line.find(",american-caucasian,");
        REQUIRE(at != std::string::npos);
        line.replace(at, std::string(",american-caucasian,").size(), "," + population + ",");
        if (line.find(",male,normal,") != std::string::npos && line.find(",nasion,") != std::string::npos) {
            const std::size_t mean = line.find(",Nasion,") + std::string(",Nasion,").size();
            line.replace(mean, line.find(',', mean) - mean, "9.87");
        }
        out += line + "\n";
    }
    const std::string path = tmp.file(population + ".csv");
    writeText(path, out);
    return path;
}

std::vector<Kind> commandKinds(const CaseFiles& files, const TempFolder& tmp) {
    // A second skull (the same mesh in cm) and template, and a ground truth, for the file commands.
    const std::string skullCm = tmp.file("skull-cm.ply");
    mesh::TriangleMesh skull = mesh::readMesh(files.skull);
    for (Vec3& p : skull.positions) p /= 10.0;
    mesh::writeMesh(skullCm, skull);
    const std::string template2 = tmp.file("template2.json");
    fs::copy_file(files.templateHead, template2);

    const std::string facePath = tmp.file("face.glb");

    std::vector<Kind> k;
    k.push_back({"place a new landmark", [](const Document&) { return removeDowel(2); },
                 [](const Document& doc) { return placeDowel("nasion", besideDowel(doc, 2, Vec3(0, 1, 0))); }});
    k.push_back({"re-place a landmark", {}, [](const Document& doc) {
                     return placeDowel("glabella", besideDowel(doc, 1, Vec3(0, 0, 2)));
                 }});
    k.push_back(
        {"move a dowel", {}, [](const Document& doc) { return moveDowel(5, besideDowel(doc, 5, Vec3(1, 1, 0))); }});
    k.push_back({"turn a dowel", {}, [](const Document&) { return setDowelDirection(6, Vec3(0.2, 0.1, 1)); }});
    k.push_back({"turn a dowel by angles", {}, [](const Document& doc) {
                     return setDowelDirection(7, dowelDirectionFromAngles(doc, 7, 15, 90));
                 }});
    k.push_back({"reset a dowel to the skull normal",
                 [](const Document&) { return setDowelDirection(6, Vec3(0, 0, 1)); },
                 [](const Document&) { return resetDowelDirection(6); }});
    k.push_back({"type a depth", {}, [](const Document&) { return setDowelDepth(8, 7.25); }});
    k.push_back({"depth back to the table", [](const Document&) { return setDowelDepth(8, 3.0); },
                 [](const Document&) { return setDowelDepth(8, std::nullopt); }});
    k.push_back({"add an extra dowel", {}, [](const Document& doc) {
                     return addExtraDowel(besideDowel(doc, 12, Vec3(0, 3, 0)), 6.0);
                 }});
    k.push_back({"remove a dowel", {}, [](const Document&) { return removeDowel(20); }});
    k.push_back({"assign a data set", {}, [](const Document&) { return assignDataSet({3, 4}, "nose"); }});
    k.push_back({"replace the plan", {}, [](const Document&) {
                     PlanSpec plan;
                     plan.steps = {{0, 0.5}, {1, 0.9}, {2, 1.0}};
                     plan.dataSetLevels["nose"] = {2};
                     return setPlan(plan);
                 }});
    k.push_back({"tangent fitting off", {}, [](const Document&) { return setTangentFitting(false); }});
    k.push_back({"choose the cylinder method", {}, [](const Document& doc) {
                     PlanSpec plan = doc.project().plan;
                     plan.method = methods::Method::Cylinder;
                     return setPlan(plan);
                 }});
    k.push_back({"draw a cylinder outline", {}, [](const Document& doc) {
                     return addCylinderOutline({doc.project().dowels[0].position, doc.project().dowels[10].position,
                                                doc.project().dowels[11].position});
                 }});
    k.push_back({"remove a cylinder outline",
                 [](const Document& doc) {
                     return addCylinderOutline({doc.project().dowels[0].position, doc.project().dowels[10].position,
                                                doc.project().dowels[11].position});
                 },
                 [](const Document&) { return removeCylinderOutline(0); }});
    k.push_back({"choose tables", {}, [](const Document&) {
                     VariantSet v;
                     v.variants = {{"thin", "rhine:american-black:female:emaciated"},
                                   {"heavy", "rhine:american-black:female:obese"}};
                     v.active = "heavy";
                     return setVariants(v);
                 }});
    k.push_back({"switch the variant", {}, [](const Document&) { return setActiveVariant("obese"); }});
    const std::string userTables = writeUserTables(tmp);
    k.push_back({"add own depth tables", {}, [=](const Document&) { return addDepthTableFile(userTables); }});
    k.push_back({"remove own depth tables", [=](const Document&) { return addDepthTableFile(userTables); },
                 [=](const Document&) { return removeDepthTableFile(userTables); }});
    k.push_back({"sculpt one control point", {}, [](const Document&) {
                     return moveControlPoints(2, {32, 29}, Vec3(0, 0, 2), 0);
                 }});
    k.push_back({"sculpt with a soft selection", {}, [](const Document&) {
                     return moveControlPoints(1, {16, 14}, Vec3(1, 2, 0), 30);
                 }});
    k.push_back({"sculpt level 0", {}, [](const Document&) {
                     return moveControlPoints(0, {8, 7}, Vec3(0, 0, 3), 50);
                 }});
    k.push_back({"refine a region", {}, [](const Document&) {
                     return refineRegion(2, {{32, 30}, {33, 30}, {32, 31}});
                 }});
    k.push_back({"load a skull", {}, [=](const Document&) {
                     return loadSkull({MeshSource{skullCm, 10.0}, std::nullopt});
                 }});
    k.push_back({"orient the skull", {}, [](const Document&) { return orientSkull(Vec3(0, 0, 1), Vec3(0, 1, 0.2)); }});
    k.push_back({"choose a template", {}, [=](const Document&) { return setTemplate(template2); }});
    k.push_back({"choose a catalogue", {}, [](const Document&) { return setLandmarkSet("helmer"); }});
    k.push_back({"load a ground truth", {}, [=](const Document&) {
                     return setGroundTruth(MeshSource{files.skull, 1.0});
                 }});
    k.push_back({"export settings", {}, [=](const Document&) {
                     ExportSettings e;
                     e.mesh = facePath;
                     e.turntableAngles = 24;
                     return setExportSettings(e);
                 }});
    k.push_back({"next step", {}, [](const Document&) { return setStep(4); }});
    return k;
}

}  // namespace

TEST_CASE("Every command kind undoes to the same bytes and redoes to the same bytes", "[studio][commands]") {
    TempFolder tmp("kinds");
    const CaseFiles files = writeSyntheticCase(tmp.path());
    for (const Kind& kind : commandKinds(files, tmp)) {
        INFO(kind.what);
        Document doc = documentFromCase(files);
        CommandStack stack(doc);
        if (kind.setup) stack.execute(kind.setup(doc));
        const std::string before = doc.savedForm();
        stack.execute(kind.command(doc));
        const std::string after = doc.savedForm();
        CHECK(after != before);
        CHECK_FALSE(stack.undoName().empty());
        stack.undo();
        CHECK(doc.savedForm() == before);
        stack.redo();
        CHECK(doc.savedForm() == after);
        stack.undo();
        CHECK(doc.savedForm() == before);
    }
}

TEST_CASE("A face after an undo equals the face before the command", "[studio][commands]") {
    SyntheticSession session("undoface");
    Document& doc = session.doc;
    CommandStack& stack = session.stack;
    const mesh::TriangleMesh before = doc.activeFace().mesh;
    stack.execute(moveDowel(9, doc.project().dowels[9].position + Vec3(2, 0, 1)));
    CHECK(maxDistance(doc.activeFace().mesh, before) > 0.1);
    stack.undo();
    CHECK(maxDistance(doc.activeFace().mesh, before) < 1e-9);
    stack.execute(moveControlPoints(2, {32, 29}, Vec3(0, 0, 3), 10));
    CHECK(maxDistance(doc.activeFace().mesh, before) > 1.0);
    stack.undo();
    CHECK(maxDistance(doc.activeFace().mesh, before) < 1e-9);
}

TEST_CASE("A failing command throws Error and leaves the document byte-identical", "[studio][commands]") {
    SyntheticSession session("failing");
    Document& doc = session.doc;
    CommandStack& stack = session.stack;
    const TempFolder& tmp = session.tmp;
    const CaseFiles& files = session.files;
    stack.execute(setDowelDepth(0, 5.0));
    stack.execute(addExtraDowel(doc.project().dowels[12].position + Vec3(0, 2, 0), 6.0));
    const std::string bad = tmp.file("broken.ply");
    writeText(bad, "ply\nformat ascii 1.0\nelement vertex 3\n");
    const Vec3 far(1000, 1000, 1000);

    const std::vector<std::pair<std::string, Make>> failing = {
        {"misses the skull", [&](const Document&) { return placeDowel("nasion", far); }},
        {"not a landmark", [&](const Document& d) { return placeDowel("pronasale", d.project().dowels[0].position); }},
        {"misses the skull", [&](const Document&) { return moveDowel(3, far); }},
        {"no dowel 99", [&](const Document&) { return moveDowel(99, Vec3::Zero()); }},
        {"direction", [&](const Document&) { return setDowelDirection(3, Vec3::Zero()); }},
        {"depth", [&](const Document&) { return setDowelDepth(3, -2.0); }},
        {"misses the skull", [&](const Document&) { return addExtraDowel(far, 5.0); }},
        {"no landmark name",
         [&](const Document& d) { return setDowelDepth(d.project().dowels.size() - 1, std::nullopt); }},
        {"broken.ply",
         [&](const Document&) {
             return loadSkull({MeshSource{bad, 1.0}, std::nullopt});
         }},
        {"nothing.ply",
         [&](const Document&) {
             return loadSkull({MeshSource{tmp.file("nothing.ply"), 1.0}, std::nullopt});
         }},
        {"scale",
         [&](const Document&) {
             return loadSkull({MeshSource{files.skull, 0.0}, std::nullopt});
         }},
        {"parallel", [&](const Document&) { return orientSkull(Vec3(0, 1, 0), Vec3(0, 2, 0)); }},
        {"unknown table id 'rhine:american-caucasian:male:robust'",
         [&](const Document&) {
             VariantSet v;
             v.variants = {{"robust", "rhine:american-caucasian:male:robust"}};
             v.active = "robust";
             return setVariants(v);
         }},
        {"no variant 'robust'", [&](const Document&) { return setActiveVariant("robust"); }},
        {"no-tables.csv: no such file", [&](const Document&) { return addDepthTableFile(tmp.file("no-tables.csv")); }},
        {"broken-tables.csv",
         [&](const Document&) {
             writeText(tmp.file("broken-tables.csv"), "source,population\nRhine,somewhere,else\n");
             return addDepthTableFile(tmp.file("broken-tables.csv"));
         }},
        {"already loaded",  // the shipped tables again: every id repeats
         [&](const Document&) {
             const std::string copy = tmp.file("again.csv");
             fs::copy_file(forensic::assetsDirectory() + "/tissue-depth/b1_rhine_american_caucasian.csv", copy,
                           fs::copy_options::overwrite_existing);
             return addDepthTableFile(copy);
         }},
        {"not one of the project's tables",
         [&](const Document&) { return removeDepthTableFile(tmp.file("no-tables.csv")); }},
        {"(0, 1]",
         [&](const Document&) {
             PlanSpec p;
             p.steps = {{0, 1.5}};
             return setPlan(p);
         }},
        {"no level 7",
         [&](const Document&) {
             PlanSpec p;
             p.steps = {{7, 1.0}};
             return setPlan(p);
         }},
        {"locked", [&](const Document&) { return setStep(6); }},
        {"no step 9", [&](const Document&) { return setStep(9); }},
        {"missing.json", [&](const Document&) { return setTemplate(tmp.file("missing.json")); }},
        {"nosuch", [&](const Document&) { return setLandmarkSet("nosuch"); }},
        {"broken.ply",
         [&](const Document&) {
             return setGroundTruth(MeshSource{bad, 1.0});
         }},
        {".fbx",
         [&](const Document&) {
             ExportSettings e;
             e.mesh = tmp.file("face.fbx");
             return setExportSettings(e);
         }},
        {"level 9",
         [&](const Document&) {
             return moveControlPoints(9, {0, 0}, Vec3(1, 0, 0));
         }},
        {"not editable",
         [&](const Document&) {
             return moveControlPoints(2, {0, 2}, Vec3(1, 0, 0));
         }},
        {"outside level 2",
         [&](const Document&) {
             return refineRegion(2, {{500, 0}});
         }},
        {"no level 5",
         [&](const Document&) {
             return refineRegion(5, {{0, 0}});
         }},
    };
    doc.activeFace();
    const int builds = doc.reconstructorBuilds();
    for (const auto& [message, make] : failing) {
        INFO(message);
        const std::string before = doc.savedForm();
        const std::size_t size = stack.size();
        const std::string undo = stack.undoName();
        CHECK_THROWS_WITH(stack.execute(make(doc)), Catch::Contains(message));
        CHECK(doc.savedForm() == before);
        CHECK(stack.size() == size);
        CHECK(stack.undoName() == undo);
    }
    // The face is still the cached one: nothing the failures touched was an input.
    doc.activeFace();
    CHECK(doc.reconstructorBuilds() == builds);
}

TEST_CASE("Successive events of one drag merge into one undo step", "[studio][commands]") {
    SyntheticSession session("merge");
    Document& doc = session.doc;
    CommandStack& stack = session.stack;
    const std::string start = doc.savedForm();
    const Vec3 p = doc.project().dowels[10].position;
    for (int k = 1; k <= 5; ++k) stack.execute(moveDowel(10, p + Vec3(0.4 * k, 0, 0), 7));
    CHECK(stack.size() == 1);
    CHECK(stack.undoName() == "Move " + doc.project().dowels[10].name);
    const std::string dragged = doc.savedForm();
    // Another drag of the same dowel is a step of its own, and so is a move without a drag id.
    stack.execute(moveDowel(10, p + Vec3(0, 0.5, 0), 8));
    stack.execute(moveDowel(10, p + Vec3(0, 0.7, 0)));
    stack.execute(moveDowel(10, p + Vec3(0, 0.9, 0)));
    CHECK(stack.size() == 4);
    stack.undo();
    stack.undo();
    stack.undo();
    CHECK(doc.savedForm() == dragged);
    stack.undo();
    CHECK(doc.savedForm() == start);
    CHECK_FALSE(stack.canUndo());
    stack.redo();
    CHECK(doc.savedForm() == dragged);

    // Sculpt drags merge too, their offsets summing.
    for (int k = 0; k < 4; ++k) stack.execute(moveControlPoints(2, {32, 29}, Vec3(0, 0, 0.5), 6, 9));
    CHECK(stack.size() == 2);
    const Vec3 total = doc.project().sculpt.offsets.at(2).at({32, 29});
    stack.undo();
    stack.execute(moveControlPoints(2, {32, 29}, Vec3(0, 0, 2.0), 6));
    CHECK((doc.project().sculpt.offsets.at(2).at({32, 29}) - total).norm() < 1e-9);
}

TEST_CASE("The clean state follows saves, undo and redo", "[studio][commands]") {
    SyntheticSession session("clean");
    Document& doc = session.doc;
    CommandStack& stack = session.stack;
    CHECK_FALSE(stack.dirty());
    stack.execute(setDowelDepth(1, 4.0));
    CHECK(stack.dirty());
    stack.undo();
    CHECK_FALSE(stack.dirty());
    stack.redo();
    stack.save(session.tmp.file("p.likeness.json"));
    CHECK_FALSE(stack.dirty());
    stack.execute(setDowelDepth(2, 4.0));
    stack.undo();
    CHECK_FALSE(stack.dirty());
    stack.undo();
    CHECK(stack.dirty());
    // A new command after an undo loses the saved state for good.
    stack.execute(setDowelDepth(3, 4.0));
    CHECK(stack.dirty());
    stack.undo();
    CHECK(stack.dirty());
    // A drag merged into the saved step makes the document dirty.
    stack.save(session.tmp.file("p.likeness.json"));
    const Vec3 p = doc.project().dowels[10].position;
    stack.execute(moveDowel(10, p + Vec3(0.3, 0, 0), 3));
    stack.save(session.tmp.file("p.likeness.json"));
    stack.execute(moveDowel(10, p + Vec3(0.6, 0, 0), 3));
    CHECK(stack.dirty());
}

TEST_CASE("The project saves itself when the step changes", "[studio][commands]") {
    SyntheticSession session("autosave");
    Document& doc = session.doc;
    CommandStack& stack = session.stack;
    const std::string path = session.tmp.file("auto.likeness.json");
    CHECK_FALSE(stack.autosaveOnStepChange());  // no change, no path
    stack.execute(setStep(4));
    CHECK_FALSE(stack.autosaveOnStepChange());  // no path yet: nothing to save to
    stack.save(path);
    stack.execute(setDowelDepth(1, 4.5));
    CHECK_FALSE(stack.autosaveOnStepChange());  // same step
    CHECK(readProject(path).steps.current == 4);
    stack.execute(setStep(5));
    CHECK(stack.dirty());
    CHECK(stack.autosaveOnStepChange());
    CHECK_FALSE(stack.dirty());
    CHECK(readText(path) == doc.savedForm());
    CHECK(readProject(path).steps.complete.count(4) == 1);
    stack.undo();  // back to step 4: a change of step too
    CHECK(stack.autosaveOnStepChange());
    CHECK(readProject(path).steps.current == 4);
}

TEST_CASE("A depth change refits with the cached Reconstructor; a moved dowel rebuilds it", "[studio][commands]") {
    SyntheticSession session("reuse");
    Document& doc = session.doc;
    CommandStack& stack = session.stack;
    const Face& first = doc.activeFace();
    CHECK(doc.reconstructorBuilds() == 1);
    for (std::size_t i = 0; i < 32; ++i) CHECK(first.fitted.fit.residuals[i].distance < 0.05);

    stack.execute(setDowelDepth(4, 9.0));
    const Face& deeper = doc.activeFace();
    CHECK(doc.reconstructorBuilds() == 1);
    CHECK(doc.fits() == 2);
    CHECK((deeper.fitted.tips[4] - doc.placedDowels()[4].position).norm() == Approx(9.0).margin(1e-9));
    CHECK(deeper.fitted.fit.residuals[4].distance < 0.05);

    stack.execute(setActiveVariant("obese"));
    doc.activeFace();
    CHECK(doc.reconstructorBuilds() == 1);

    stack.execute(moveDowel(4, doc.project().dowels[4].position + Vec3(0, 0, 2)));
    const Face& moved = doc.activeFace();
    CHECK(doc.reconstructorBuilds() == 2);
    CHECK(moved.fitted.fit.residuals[4].distance < 0.05);

    // Sculpting re-applies edits without a refit.
    const int fits = doc.fits();
    stack.execute(moveControlPoints(2, {32, 29}, Vec3(0, 0, 1), 5));
    doc.activeFace();
    CHECK(doc.fits() == fits);
    CHECK(doc.reconstructorBuilds() == 2);
}

TEST_CASE("Data sets bind dowels to the levels of the plan", "[studio][commands]") {
    SyntheticSession session("datasets");
    Document& doc = session.doc;
    CommandStack& stack = session.stack;
    const std::vector<fitting::StepStatistics> all = doc.activeFace().fitted.fit.steps;
    REQUIRE(all.size() == 3);
    stack.execute(assignDataSet({3, 4, 5}, "nose"));
    PlanSpec plan = doc.project().plan;
    plan.dataSetLevels["nose"] = {2};
    stack.execute(setPlan(plan));
    const Face& face = doc.activeFace();
    const std::vector<fitting::StepStatistics>& bound = face.fitted.fit.steps;
    REQUIRE(bound.size() == 3);
    CHECK(bound[0].constraints == all[0].constraints - 3);  // the nose set is not fitted at level 0
    CHECK(bound[2].constraints == all[2].constraints);
    for (std::size_t i = 0; i < 32; ++i) CHECK(face.fitted.fit.residuals[i].distance < 0.05);
}

TEST_CASE("Dowel angles turn about the skull normal and read back", "[studio][commands]") {
    SyntheticSession session("angles");
    Document& doc = session.doc;
    CommandStack& stack = session.stack;
    const auto zero = dowelAngles(doc, 11);
    CHECK(zero[0] == Approx(0).margin(1e-6));
    stack.execute(setDowelDirection(11, dowelDirectionFromAngles(doc, 11, 20, -60)));
    const auto back = dowelAngles(doc, 11);
    CHECK(back[0] == Approx(20).margin(1e-6));
    CHECK(back[1] == Approx(-60).margin(1e-6));
    stack.execute(resetDowelDirection(11));
    CHECK(dowelAngles(doc, 11)[0] == Approx(0).margin(1e-6));
}

TEST_CASE("The artist's own depth tables: chosen like the shipped ones, saved with the project", "[studio][commands]") {
    SyntheticSession session("usertables");
    Document& doc = session.doc;
    CommandStack& stack = session.stack;
    const std::string file = writeUserTables(session.tmp);
    stack.execute(addDepthTableFile(file));
    REQUIRE(doc.project().variants.tableFiles == std::vector<std::string>{file});
    VariantSet v = doc.project().variants;
    v.variants.push_back({"lab", "rhine:lab-population:male:normal"});
    v.active = "lab";
    stack.execute(setVariants(v));

    // Its depths are the file's: the nasion changed, every other landmark as in the table it copies.
    std::size_t nasion = 0;
    while (doc.project().dowels[nasion].name != "nasion") ++nasion;
    const std::vector<double> lab = doc.depths("lab");
    VariantSet shipped = doc.project().variants;
    shipped.variants.push_back({"shipped", "rhine:american-caucasian:male:normal"});
    stack.execute(setVariants(shipped));
    const std::vector<double> theirs = doc.depths("shipped");
    for (std::size_t i = 0; i < lab.size(); ++i) {
        INFO(doc.project().dowels[i].name);
        if (i == nasion)
            CHECK(lab[i] == 9.87);
        else
            CHECK(lab[i] == theirs[i]);
    }
    CHECK(doc.face("lab").fitted.fit.converged);

    // Saved relative to the project, read back to the same bytes and the same depths.
    const std::string project = session.tmp.file("with-tables.likeness.json");
    stack.save(project);
    const Document reopened = Document::open(project);
    CHECK(reopened.savedForm() == doc.savedForm());
    CHECK(reopened.depths("lab") == lab);
    // A table a variant uses cannot be removed.
    CHECK_THROWS_WITH(stack.execute(removeDepthTableFile(file)), Catch::Contains("variant 'lab' uses"));
    // A file that has gone from the disk can: nothing loads from it.
    const std::string gone = writeUserTables(session.tmp, "gone-population");
    stack.execute(addDepthTableFile(gone));
    fs::remove(gone);
    REQUIRE_NOTHROW(stack.execute(removeDepthTableFile(gone)));
    CHECK(doc.project().variants.tableFiles == std::vector<std::string>{file});
    CHECK(doc.depths("lab") == lab);
}
