// The studio window rendered headless (hidden GLFW window under xvfb-run, llvmpipe): the sample project's
// render is not blank, the face covers a plausible share of it, and front and profile differ.
#include <catch2/catch.hpp>

#include "studio/studio_app.h"
#include "studio_app_fixtures.h"

using namespace likeness;
using namespace likeness::studio;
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

// TODO(issue 5): a render after an undo must equal the render before the command; on the sample project it
// still differs in a third of the 3D view, so that check is not here until the cause is found.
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
