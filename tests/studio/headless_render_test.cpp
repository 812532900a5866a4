// The studio window rendered headless (hidden GLFW window under xvfb-run, llvmpipe): the sample project's
// render is not blank, the face covers a plausible share of it, and front and profile differ.
#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>

#include "forensic/dowel_file.h"
#include "forensic/rhine_placement.h"
#include "forensic/skull_model.h"
#include "mesh/mesh_reader.h"
#include "document/case_commands.h"
#include "document/dowel_commands.h"
#include "studio/studio_app.h"
#include "studio/studio_export.h"
#include "studio_app_fixtures.h"
#include "shared_data.h"

using namespace likeness;
using namespace likeness::studio;
using namespace likeness::document;
using namespace likeness::project;
using namespace likeness::studio::test;

namespace {

constexpr int kWidth = 1024, kHeight = 640;

RgbImage renderAt(StudioApp& app, render::StandardView view) {
    app.refreshView();
    app.lookFrom(view);
    HeadlessFrameOptions options;
    options.width = kWidth;
    options.height = kHeight;
    return renderStudioFrame(window(), app, options);
}

}  // namespace

TEST_CASE("the studio window renders the sample project headless", "[studio][render]") {
    const std::string sample = sampleFolderOrSkip();
    if (sample.empty()) return;
    window();
    // The project written and read back, as a user opens it.
    const fs::path folder = scratchFolder("render");
    const std::string path = (folder / "sample.likeness.json").string();
    documentFromCase(sampleCase(sample)).save(path);
    StudioApp app(Document::open(path), false);
    REQUIRE(app.document().project().steps.current == 3);

    const RgbImage front = renderAt(app, render::StandardView::Front);
    keep(front, "studio-front");
    CHECK(front.width == kWidth);
    CHECK(front.height == kHeight);
    // Not blank: the panels' text and widgets, the skull, the skin, the dowels.
    CHECK(colourCount(front) > 200);

    // The face's share: what changes when the face is hidden.
    app.viewOptions().showFace = false;
    const RgbImage noFace = renderAt(app, render::StandardView::Front);
    app.viewOptions().showFace = true;
    const double faceShare = differingShare(front, noFace);
    INFO("face covers " << faceShare * 100 << " % of the window");
    CHECK(faceShare > 0.05);
    CHECK(faceShare < 0.6);

    const RgbImage left = renderAt(app, render::StandardView::Left);
    keep(left, "studio-left");
    CHECK(differingShare(front, left) > 0.03);

    fs::remove_all(folder);
}

// The window after an undo differs only in the status line ("Undid ...") and the Redo button; its 3D view
// (the same renderer) must come back to the same pixels.
TEST_CASE("a render after an undo equals the render before the command", "[studio][render]") {
    const std::string sample = sampleFolderOrSkip();
    if (sample.empty()) return;
    window();
    StudioApp app(documentFromCase(sampleCase(sample)), false);
    const RgbImage before = renderAt(app, render::StandardView::ThreeQuarter);
    const RgbImage viewBefore = app.renderView(kWidth, kHeight);
    keep(before, "undo-before");
    const std::string savedBefore = app.document().savedForm();

    SECTION("a typed depth") { REQUIRE(app.execute(setDowelDepth(3, 14.0))); }
    SECTION("a moved dowel") {
        const Vec3 from = app.document().placedDowels()[5].position;
        REQUIRE(app.execute(moveDowel(5, from + Vec3(6.0, 0.0, 0.0))));  // sideways, along the bone
        CHECK((app.document().placedDowels()[5].position - from).norm() > 3.0);
    }
    const RgbImage changed = renderAt(app, render::StandardView::ThreeQuarter);
    keep(changed, "undo-changed");
    const double changedShare = differingShare(app.renderView(kWidth, kHeight), viewBefore);
    INFO("the command changed " << changedShare * 100 << " % of the 3D view");
    CHECK(changedShare > 0.0005);

    app.undo();
    REQUIRE(app.document().savedForm() == savedBefore);
    const RgbImage after = renderAt(app, render::StandardView::ThreeQuarter);
    keep(after, "undo-after");
    const RgbImage viewAfter = app.renderView(kWidth, kHeight);
    INFO("3D view: " << differingShare(viewBefore, viewAfter, 0) * 100 << " % of pixels differ");
    CHECK(differingShare(viewBefore, viewAfter, 0) == 0.0);
    INFO("window: " << differingShare(before, after, 0) * 100 << " % of pixels differ");
    CHECK(differingShare(before, after, 0) < 0.01);
}

// A PNG file's bytes (the writer is deterministic: equal images, equal files).
std::string fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    REQUIRE(in);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The Export step writes its images one per frame; an edit made meanwhile does not reach them.
TEST_CASE("turntable and sheet written a frame at a time equal those written at once", "[studio][render]") {
    const std::string sample = sampleFolderOrSkip();
    if (sample.empty()) return;
    window();
    StudioApp app(documentFromCase(sampleCase(sample)), false);
    const fs::path folder = scratchFolder("export");
    const std::vector<std::string> once = writeTurntable(app, (folder / "once").string(), 3, 320, 200);
    const RgbImage sheetOnce = variantSheet(app, 160, 100);

    TurntableWriter turntable(app, (folder / "stepwise").string(), 3, 320, 200);
    SheetWriter sheet(app, 160, 100);
    turntable.writeNext(app);
    sheet.drawNext(app);
    REQUIRE(app.execute(setDowelDepth(3, 14.0)));  // the face changes between frames
    app.refreshView();
    while (!turntable.done()) turntable.writeNext(app);
    while (!sheet.done()) sheet.drawNext(app);
    CHECK(sheet.total() == 2 * static_cast<int>(app.document().project().variants.variants.size()));
    REQUIRE(turntable.paths().size() == once.size());
    for (std::size_t k = 0; k < once.size(); ++k) {
        INFO(turntable.paths()[k]);
        CHECK(fileBytes(turntable.paths()[k]) == fileBytes(once[k]));
    }
    CHECK(sheet.sheet().rgb == sheetOnce.rgb);
    // And after the edit, a new turntable shows the changed face.
    const std::vector<std::string> after = writeTurntable(app, (folder / "after").string(), 3, 320, 200);
    CHECK(fileBytes(after[0]) != fileBytes(once[0]));
    fs::remove_all(folder);
}

// Compare with a real true skin (the registered mean skull and skin): the distances and the heat map are
// computed on the background thread, then the view shows the skin painted red and blue.
TEST_CASE("Compare paints a real true skin with its distance to the face", "[studio][render][shared]") {
    const std::string sample = sampleFolderOrSkip();
    if (sample.empty()) return;
    const fs::path data = likeness::testing::sharedDataFile("mean-skull-skin");
    window();
    const fs::path folder = scratchFolder("compare");
    CaseFiles files;
    files.skull = (data / "skull.obj").string();
    files.dowels = (folder / "dowels.json").string();
    files.templateHead = sample + "/template.json";
    forensic::writeDowelFile(files.dowels, forensic::placeRhineDowels(forensic::SkullModel(mesh::readMesh(files.skull))));
    StudioApp app(documentFromCase(files), false);
    const RgbImage plain = renderAt(app, render::StandardView::Front);
    REQUIRE(app.execute(setGroundTruth(MeshSource{(data / "skin.obj").string(), 1.0})));
    app.document().edit().steps.current = 6;  // shown only
    app.invalidateView();
    app.refreshView();
    app.lookFrom(render::StandardView::Front);
    HeadlessFrameOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.frames = 3;  // the panel starts the comparison, the next frames show it
    const RgbImage painted = renderStudioFrame(window(), app, options);
    keep(painted, "studio-compare-real-truth");
    INFO(app.message());
    CHECK(app.message().find("Comparing") == std::string::npos);  // no failure of the comparison job
    // Saturated red (face outside the skin) or blue (inside) pixels: the heat map, not the skin colour.
    std::size_t heat = 0, plainHeat = 0;
    auto saturated = [](const RgbImage& im, std::size_t k) {
        const int r = im.rgb[k], g = im.rgb[k + 1], b = im.rgb[k + 2];
        return (r > 150 && g < 110 && b < 110) || (b > 150 && r < 110 && g < 140);
    };
    for (std::size_t k = 0; k < painted.rgb.size(); k += 3) {
        heat += saturated(painted, k);
        plainHeat += saturated(plain, k);
    }
    const double share = static_cast<double>(heat) / (kWidth * kHeight);
    INFO("heat-map pixels: " << share * 100 << " % (without the truth: " << 100.0 * plainHeat / (kWidth * kHeight) << " %)");
    CHECK(share > 0.01);
    CHECK(heat > 5 * plainHeat);
    fs::remove_all(folder);
}
