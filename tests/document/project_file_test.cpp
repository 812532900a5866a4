// The project file: round trips, relative paths, atomic saves and errors that name the file and field.
#include <csignal>
#include <filesystem>
#include <functional>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "document/case_commands.h"
#include "document/command_stack.h"
#include "document/document_fixtures.h"
#include "document/dowel_commands.h"
#include "document/sculpt_commands.h"
#include "project/project_file.h"

using namespace likeness;
using namespace likeness::document;
using namespace likeness::project;
using namespace likeness::document::test;

namespace {

// "" when saving `p` to `path` throws an Error that names the path; otherwise what happened instead.
std::string failedSave(const std::string& path, const Project& p) {
    try {
        writeProject(path, p);
        return "the save did not throw";
    } catch (const Error& e) {
        return std::string(e.what()).find(path) != std::string::npos ? "" : "the error does not name the file";
    }
}

// Runs `attempt` in a child process as the unprivileged user nobody (65534) and returns its outcome ("" or
// a failure), so that a test run as root still meets a folder it may not write to.
std::string asUnprivilegedUser(const std::function<std::string()>& attempt) {
    const pid_t child = ::fork();
    if (child == 0) {
        if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(2);
        ::_exit(attempt().empty() ? 0 : 1);
    }
    int status = 0;
    if (child < 0 || ::waitpid(child, &status, 0) != child || !WIFEXITED(status)) return "the child did not finish";
    if (WEXITSTATUS(status) == 2) return "could not become the unprivileged user";
    return WEXITSTATUS(status) == 0 ? "" : "as an unprivileged user the save did not fail naming the file";
}

// A project with every part filled in by hand (no files need to exist to save and load it).
Project everyPart(const fs::path& folder) {
    Project p;
    p.skull = SkullSource{MeshSource{(folder / "case" / "skull.ply").string(), 10.0},
                          CtSource{(folder / "ct" / "head.nhdr").string(), 300.0, -400.0}};
    p.orientation = SkullOrientation{Vec3(0, -1, 0), Vec3(0, 0, 1)};
    p.landmarkSet = "rhine";
    forensic::Dowel a;
    a.name = "nasion";
    a.position = Vec3(120.3, 37.459, 126.0);
    forensic::Dowel b;
    b.position = Vec3(0.1, 1.0 / 3.0, -2.5e-7);
    b.direction = Vec3(0.6, 0.0, 0.8);
    b.hasDirection = true;
    b.depthMm = 4.25;
    b.uv = Vec2(0.5, 0.61);
    b.set = "nose";
    p.dowels = {a, b};
    p.templateHead = (folder / "template.json").string();
    p.variants.variants = {{"normal", "rhine:american-caucasian:male:normal"},
                           {"obese", "rhine:american-caucasian:male:obese"}};
    p.variants.active = "obese";
    p.variants.fill = "nearest-build";
    p.variants.tableFiles = {(folder / "tables" / "lab.csv").string()};
    p.plan.steps = {{0, 0.5}, {1, 0.8}, {2, 1.0}};
    p.plan.dataSetLevels["nose"] = {2};
    p.plan.tangents = false;
    p.plan.method = methods::Method::TemplateFree;
    p.plan.cylinderOutlines = {{Vec3(1, 2, 3), Vec3(4, 5, 6.5), Vec3(-7, 8, 9)}};
    p.sculpt.refined[2] = {{10, 20}, {11, 20}};
    p.sculpt.offsets[0][{3, 4}] = Vec3(0.1, -0.2, 0.3);
    p.sculpt.offsets[3][{40, 52}] = Vec3(0, 0, 1.0 / 7.0);
    p.steps.current = 4;
    p.steps.complete = {1, 2, 3};
    p.truth = MeshSource{"/elsewhere/truth/skin.ply", 1.0};
    p.exports.mesh = (folder / "out" / "face.glb").string();
    p.exports.turntableAngles = 12;
    return p;
}

std::string loadError(const std::string& path) {
    try {
        readProject(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST_CASE("A project saves and loads back to the same bytes, paths relative to its folder", "[studio][project]") {
    TempFolder tmp("roundtrip");
    const Project p = everyPart(tmp.path());
    const std::string path = tmp.file("case.likeness.json");
    writeProject(path, p);
    const std::string text = readText(path);
    CHECK(text.find("\"format\": \"likeness-project/1\"") != std::string::npos);
    CHECK(text.find("\"mesh\": \"case/skull.ply\"") != std::string::npos);
    CHECK(text.find("\"template\": \"template.json\"") != std::string::npos);
    CHECK(text.find("\"volume\": \"ct/head.nhdr\"") != std::string::npos);

    const Project q = readProject(path);
    CHECK(q.skull->mesh.path == p.skull->mesh.path);  // absolute again in memory
    CHECK(q.truth->path == "/elsewhere/truth/skin.ply");
    CHECK(q.dowels[1].position == p.dowels[1].position);
    CHECK(q.sculpt == p.sculpt);
    CHECK(q.plan == p.plan);
    CHECK(q.variants == p.variants);
    CHECK(q.steps == p.steps);
    CHECK(q.exports == p.exports);
    writeProject(tmp.file("again.likeness.json"), q);
    CHECK(readText(tmp.file("again.likeness.json")) == text);

    // Moved with its files, the project still finds them.
    fs::create_directories(tmp.path() / "moved");
    fs::copy_file(path, tmp.path() / "moved" / "case.likeness.json");
    const Project moved = readProject((tmp.path() / "moved" / "case.likeness.json").string());
    CHECK(moved.skull->mesh.path == (tmp.path() / "moved" / "case" / "skull.ply").string());
}

TEST_CASE("A document of a case round-trips through its project file", "[studio][project]") {
    SyntheticSession session("docroundtrip");
    Document& doc = session.doc;
    CommandStack& stack = session.stack;
    stack.execute(setDowelDepth(3, 6.5));
    stack.execute(setDowelDirection(4, Vec3(0.1, 0.2, 0.9)));
    stack.execute(assignDataSet({5, 6}, "nose"));
    stack.execute(moveControlPoints(2, {32, 29}, Vec3(0.5, -0.25, 1.0), 8.0));
    const std::string path = session.tmp.file("p.likeness.json");
    stack.save(path);
    CHECK_FALSE(stack.dirty());
    const Document back = Document::open(path);
    CHECK(back.savedForm() == doc.savedForm());
    CHECK(back.savedForm() == readText(path));
    // The reopened document refits to the same face.
    const Face& a = doc.activeFace();
    const Face& b = back.activeFace();
    REQUIRE(a.mesh.vertexCount() == b.mesh.vertexCount());
    double worst = 0;
    for (std::size_t k = 0; k < a.mesh.vertexCount(); ++k)
        worst = std::max(worst, (a.mesh.positions[k] - b.mesh.positions[k]).norm());
    CHECK(worst < 1e-9);
}

TEST_CASE("A failed save leaves the previous project file intact and throws", "[studio][project]") {
    TempFolder tmp("atomic");
    const Project p = everyPart(tmp.path());
    const std::string path = tmp.file("case.likeness.json");
    writeProject(path, p);
    const std::string before = readText(path);
    Project changed = p;
    changed.steps.current = 5;

    SECTION("the project file's name is taken by a folder") {
        const std::string dir = tmp.file("folder.likeness.json");
        fs::create_directories(fs::path(dir) / "inside");
        CHECK_THROWS_AS(writeProject(dir, changed), Error);
        CHECK(fs::is_directory(dir));
        CHECK(fs::exists(fs::path(dir) / "inside"));
    }
    SECTION("the disk takes only part of the bytes") {
        // A file-size limit below the project's size makes the write fail part-way, as a full disk would.
        struct rlimit old {};
        REQUIRE(::getrlimit(RLIMIT_FSIZE, &old) == 0);
        const auto handler = std::signal(SIGXFSZ, SIG_IGN);
        struct rlimit small = old;
        small.rlim_cur = 64;
        REQUIRE(::setrlimit(RLIMIT_FSIZE, &small) == 0);
        bool threw = false;
        try {
            writeProject(path, changed);
        } catch (const Error& e) {
            threw = true;
            CHECK_THAT(e.what(), Catch::Contains(path) && Catch::Contains("previous file is unchanged"));
        }
        ::setrlimit(RLIMIT_FSIZE, &old);
        std::signal(SIGXFSZ, handler);
        CHECK(threw);
        CHECK(readText(path) == before);
    }
    SECTION("the folder is not writable") {
        fs::permissions(tmp.path(), fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                        fs::perm_options::remove);
        // Root writes through permissions: then the save is tried by an unprivileged user (a child process).
        const std::string outcome = ::geteuid() == 0 ? asUnprivilegedUser([&] { return failedSave(path, changed); })
                                                     : failedSave(path, changed);
        fs::permissions(tmp.path(), fs::perms::owner_write, fs::perm_options::add);
        CHECK(outcome == "");
        CHECK(readText(path) == before);
    }
    SECTION("a document's save through the stack stays dirty when it fails") {
        Document doc(p);
        CommandStack stack(doc);
        stack.execute(setStep(4, false));
        const std::string dir = tmp.file("taken.likeness.json");
        fs::create_directories(fs::path(dir) / "x");
        CHECK_THROWS_AS(stack.save(dir), Error);
        CHECK(stack.dirty());
        CHECK(readText(path) == before);
    }
    // No temporary files are left behind.
    for (const auto& entry : fs::directory_iterator(tmp.path()))
        CHECK(entry.path().filename().string().find(".tmp-") == std::string::npos);
}

TEST_CASE("Corrupt project files give errors naming the file and the field", "[studio][project]") {
    TempFolder tmp("corrupt");
    const std::string good = tmp.file("good.likeness.json");
    writeProject(good, everyPart(tmp.path()));
    const std::string text = readText(good);
    const std::string path = tmp.file("bad.likeness.json");
    auto errorFor = [&](const std::string& from, const std::string& to) {
        std::string t = text;
        const auto at = t.find(from);
        REQUIRE(at != std::string::npos);
        t.replace(at, from.size(), to);
        writeText(path, t);
        return loadError(path);
    };
    using Catch::Contains;

    writeText(path, "{\"format\": \"likeness-project/1\", \"units\": ");
    CHECK_THAT(loadError(path), Contains(path) && Contains("not valid JSON"));
    writeText(path, "[1, 2]");
    CHECK_THAT(loadError(path), Contains(path));
    CHECK_THAT(loadError(tmp.file("missing.likeness.json")), Contains("missing.likeness.json"));
    CHECK_THAT(errorFor("likeness-project/1", "likeness-dowels/1"), Contains(path) && Contains("format"));
    CHECK_THAT(errorFor("\"units\": \"mm\"", "\"units\": \"cm\""), Contains(path) && Contains("units"));
    CHECK_THAT(errorFor("\"template\":", "\"template_head\":"), Contains(path) && Contains("template: missing field"));
    CHECK_THAT(errorFor("\"scale\": 10.0", "\"scale\": \"ten\""), Contains(path) && Contains("skull.scale"));
    CHECK_THAT(errorFor("\"scale\": 10.0", "\"scale\": -1"),
               Contains(path) && Contains("skull.scale: must be positive"));
    CHECK_THAT(errorFor("\"df\": 0.8", "\"df\": 1.5"),
               Contains(path) && Contains("plan.steps[1].df: must lie in (0, 1]"));
    CHECK_THAT(errorFor("\"current\": 4", "\"current\": 9"), Contains(path) && Contains("steps.current"));
    CHECK_THAT(errorFor("\"current\": 4", "\"current\": 4.5"), Contains(path) && Contains("steps.current"));
    CHECK_THAT(errorFor("\"active\": \"obese\"", "\"active\": \"robust\""),
               Contains(path) && Contains("variants.active") && Contains("robust"));
    CHECK_THAT(errorFor("\"fill\": \"nearest-build\"", "\"fill\": \"closest\""),
               Contains(path) && Contains("variants.fill"));
    CHECK_THAT(errorFor("\"method\": \"template-free\"", "\"method\": \"clay\""),
               Contains(path) && Contains("plan.method") && Contains("clay"));
    CHECK_THAT(errorFor("\"cylinder_outlines\": [", "\"cylinder_outlines\": [[[0, 0, 0], [1, 1, 1]], "),
               Contains(path) && Contains("plan.cylinder_outlines[0]") && Contains("at least 3 points"));
    CHECK_THAT(errorFor("\"cylinder_outlines\": [", "\"cylinder_outlines\": [[[0, 0], [1, 1, 1], [2, 2, 2]], "),
               Contains(path) && Contains("plan.cylinder_outlines[0][0]") && Contains("expected [x, y, z]"));
    CHECK_THAT(errorFor("\"table_files\": [", "\"table_files\": [3, "),
               Contains(path) && Contains("variants.table_files[0]: expected a file name"));
    CHECK_THAT(errorFor("\"table_files\": [", "\"table_files\": \"a.csv\", \"x\": ["),
               Contains(path) && Contains("variants.table_files: expected an array"));
    CHECK_THAT(errorFor("\"name\": \"nasion\"", "\"name\": 7"),
               Contains(path) && Contains("dowels[0]") && Contains("name"));
    CHECK_THAT(errorFor("\"depth_mm\": 4.25", "\"depth_mm\": -4.25"),
               Contains(path) && Contains("dowels[1]") && Contains("depth_mm"));
    CHECK_THAT(errorFor("\"turntable_angles\": 12", "\"turntable_angles\": 0"),
               Contains(path) && Contains("export.turntable_angles"));
    CHECK_THAT(errorFor("\"turntable_angles\": 12", "\"turntable_angles\": 100000"),
               Contains(path) && Contains("export.turntable_angles: must be 1 to 360"));
    CHECK_THAT(errorFor("\"image_size\": [\n   1280", "\"image_size\": [\n   100000"),
               Contains(path) && Contains("export.image_size: each side must be 16 to 8192 pixels"));
    // Levels past the finest a surface may have: each would hold 4 times the points of the one before.
    CHECK_THAT(errorFor("\"level\": 2", "\"level\": 13"),
               Contains(path) && Contains("plan.steps[2].level: must be 0 to 7"));
    CHECK_THAT(errorFor("\"refined\": [", "\"refined\": [{\"cells\": [[0, 0]], \"level\": 9}, "),
               Contains(path) && Contains("sculpt.refined[0].level: must be 0 to 7"));
    CHECK_THAT(errorFor("\"up\": [\n   0.0,\n   0.0,\n   1.0", "\"up\": [\n   0.0,\n   0.0,\n   2.0"),
               Contains(path) && Contains("orientation.up"));
}
