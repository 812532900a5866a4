// The whole sample reconstruction in the studio, scripted as an artist would do it: the 32 dowels placed
// from the case file, the fit, a nose-tip change at the finest level, the obese variant, the exports; then
// the saved project reloads identically.
#include <fstream>

#include <catch2/catch.hpp>

#include "core/json_file.h"
#include "forensic/assets_directory.h"
#include "studio/studio_app.h"
#include "studio/studio_script.h"
#include "studio_app_fixtures.h"

using namespace likeness;
using namespace likeness::studio;
using namespace likeness::studio::test;
using namespace likeness::document;
using namespace likeness::project;

TEST_CASE("the whole sample reconstruction runs as a studio script", "[studio][script]") {
    const std::string sample = sampleFolderOrSkip();
    if (sample.empty()) return;
    window();
    const fs::path folder = scratchFolder("script");
    const std::string dowels = forensic::assetsDirectory() + "/cases/cgal-skull/dowels.json";
    Json script = {
        {"format", "likeness-studio-script/1"},
        {"commands",
         Json::array({{{"op", "clear_dowels"}},
                      {{"op", "place_from_case"}, {"file", dowels}},
                      {{"op", "fit"}},
                      {{"op", "step"}, {"to", 4}},
                      {{"op", "sculpt"}, {"level", -1}, {"at", "nose-tip"}, {"offset_mm", 3.0}, {"radius", 6.0}},
                      {{"op", "step"}, {"to", 5}},
                      {{"op", "variant"}, {"name", "obese"}},
                      {{"op", "step"}, {"to", 6}},
                      {{"op", "step"}, {"to", 7}},
                      {{"op", "export"}, {"mesh", "face.glb"}, {"report", "report.json"}, {"sheet", "sheet.png"}},
                      {{"op", "save"}, {"path", "case.likeness.json"}}})}};
    const std::string scriptPath = (folder / "session.json").string();
    writeJsonFile(scriptPath, script);

    StudioApp app(documentFromCase(sampleCase(sample)), false);
    const Vec3 tipBefore = [&] {
        app.ensureFace(true);
        return noseTip(app.document());
    }();
    ScriptOptions options;
    options.verbose = false;
    runScript(window(), app, scriptPath, options);

    const Document& document = app.document();
    CHECK(document.project().dowels.size() == 32);
    CHECK(document.project().variants.active == "obese");
    CHECK(document.project().steps.current == 7);
    CHECK(!document.project().sculpt.empty());
    for (const char* file : {"face.glb", "report.json", "sheet.png", "case.likeness.json"})
        CHECK(fs::file_size(folder / file) > 100);
    // The sheet: a front and a profile per variant.
    const Json report = readJsonFile((folder / "report.json").string());
    CHECK(report.at("variants").size() == document.project().variants.variants.size());

    // The obese face with the sculpted nose stands farther forward at the nose tip than the fitted normal
    // face did (3 mm of sculpt plus the thicker tissue).
    const Vec3 front = document.project().orientation->front.normalized();
    const Vec3 tipAfter = noseTip(document);
    CHECK((tipAfter - tipBefore).dot(front) > 1.0);

    // The saved project reloads to the same saved form.
    const Document reopened = Document::open((folder / "case.likeness.json").string());
    CHECK(reopened.savedForm() == document.savedForm());
    CHECK(reopened.project().dowels.size() == 32);
    fs::remove_all(folder);
}

TEST_CASE("a bad script is an error naming the command, and the document is unchanged", "[studio][script]") {
    const std::string sample = sampleFolderOrSkip();
    if (sample.empty()) return;
    window();
    const fs::path folder = scratchFolder("bad-script");
    StudioApp app(documentFromCase(sampleCase(sample)), false);
    app.ensureFace(true);
    const std::string before = app.document().savedForm();
    const auto runOne = [&](const Json& commands) {
        const std::string scriptPath = (folder / "bad.json").string();
        writeJsonFile(scriptPath, {{"format", "likeness-studio-script/1"}, {"commands", commands}});
        runScript(window(), app, scriptPath, ScriptOptions{});
    };
    using Catch::Contains;
    CHECK_THROWS_WITH(runOne({{"op", "fit"}}), Contains("commands: expected a list of commands"));
    CHECK_THROWS_WITH(runOne(Json::array({{{"op", 7}}})), Contains("commands[0]: expected an object with an \"op\""));
    CHECK_THROWS_WITH(runOne(Json::array({"fit"})), Contains("commands[0]: expected an object"));
    CHECK_THROWS_WITH(runOne(Json::array({{{"op", "sculpt"}, {"level", 100}, {"at", "nose-tip"}}})),
                      Contains("level 100: the face has levels 0 to"));
    CHECK_THROWS_WITH(runOne(Json::array({{{"op", "save"}, {"path", "/nonexistent/p.likeness.json"}}})),
                      Contains("commands[0] (save)") && Contains("/nonexistent/p.likeness.json"));
    CHECK(!fs::exists("/nonexistent/p.likeness.json"));
    CHECK(app.document().savedForm() == before);
    fs::remove_all(folder);
}
