#include <catch2/catch.hpp>

#include "forensic/forensic_fixtures.h"
#include "mesh/mesh_reader.h"
#include "methods/template_head.h"

using namespace likeness;
using namespace likeness::forensic;
using namespace likeness::methods;

// The default template: the CGAL sample head with the landmarks of assets/templates.
TEST_CASE("the default template fits the CGAL head and carries every landmark", "[forensic][template][data]") {
    const std::string head = likeness::testing::cgalHead();
    if (head.empty()) {
        WARN("LIKENESS_CGAL_HEAD not set: skipped");
        SUCCEED("skipped");
        return;
    }
    const mesh::TriangleMesh m = mesh::readMesh(head);
    CHECK(m.vertexCount() == 1487);
    CHECK(m.faceCount() == 2918);
    const SkinLandmarks s = readSkinLandmarks(std::string(LIKENESS_ASSETS_DIR) + "/templates/cgal-head-landmarks.json");
    CHECK(s.landmarks.size() >= requiredSkinLandmarks().size());
    TemplateBuildOptions o;
    o.sourceMesh = "head.off";
    const TemplateBuild b = buildTemplate(m, s, o);
    CHECK(b.head.landmarks.size() == s.landmarks.size());
    CHECK(coveredCatalogues(b.head).front() == "rhine");
    const HeadFitReport& r = b.report;
    INFO(formatHeadFitReport(r));
    CHECK(r.meshToSurfaceFace.rms <= 0.5);
    CHECK(r.surfaceToMeshFace.rms <= 0.5);
    CHECK(r.meshToSurfaceFace.samples > 1000);
    CHECK(r.meshToSurface.rms <= 1.0);
    for (const TemplateLandmark& l : b.head.landmarks) {
        INFO(l.name << " at (" << l.uv.x() << ", " << l.uv.y() << ")");
        CHECK(l.distance <= 1.0);
        // Subject's left (+X) landmarks lie at u > 0.5 (u = 0.25 is the subject's right), midline ones at 0.5.
        if (l.name.ends_with("-l")) CHECK(l.uv.x() > 0.5);
        if (l.name.ends_with("-r")) CHECK(l.uv.x() < 0.5);
    }
    // The head is an adult's: vertex to menton about 228 mm, breadth about 155 mm at scale 17 mm per unit.
    CHECK(b.head.transform.scale == 17.0);
}
