// The Growth workspace rendered headless (hidden GLFW window under xvfb-run, llvmpipe): on the sample skull
// with the demo growth landmarks and automatic weights, the render is not blank and the grown skull over the
// initial one differs from the initial skull alone.
#include <catch2/catch.hpp>

#include "document/growth_commands.h"
#include "forensic/assets_directory.h"
#include "studio/studio_app.h"
#include "studio_app_fixtures.h"

using namespace likeness;
using namespace likeness::studio;
using namespace likeness::document;
using namespace likeness::project;
using namespace likeness::studio::test;

TEST_CASE("the Growth workspace renders the grown skull over the initial one", "[studio][render][growth]") {
    const std::string sample = sampleFolderOrSkip();
    if (sample.empty()) return;
    window();
    StudioApp app(documentFromCase(sampleCase(sample)), false);
    const std::string landmarks = forensic::assetsDirectory() + "/cases/cgal-skull/growth-landmarks.json";
    REQUIRE(app.execute(startGrowth(std::nullopt, landmarks)));
    growth::AutoWeightOptions weights;
    weights.radiusMm = 60;
    REQUIRE(app.execute(automaticGrowthWeights(weights)));
    app.setGrowthWorkspace(true);

    HeadlessFrameOptions options;
    options.width = 1024;
    options.height = 640;
    app.refreshView();
    app.lookFrom(render::StandardView::ThreeQuarter);
    const RgbImage overlay = renderStudioFrame(window(), app, options);
    keep(overlay, "growth-overlay");
    CHECK(colourCount(overlay) > 200);

    app.viewOptions().growthGrown = false;
    app.invalidateView();
    const RgbImage initial = renderStudioFrame(window(), app, options);
    keep(initial, "growth-initial");
    const double share = differingShare(overlay, initial);
    INFO("the grown skull changes " << share * 100 << " % of the window");
    CHECK(share > 0.02);

    // Growing changes the picture: the same view at the from-age (nothing grown) differs from age 12.
    app.viewOptions().growthGrown = true;
    const GrowthAges ages = app.document().project().growth->ages;
    REQUIRE(app.execute(setGrowthAges({ages.from, ages.from})));
    const RgbImage ungrown = renderStudioFrame(window(), app, options);
    CHECK(differingShare(overlay, ungrown) > 0.01);
}
