// One case, one method interface, one report: the case read from the files (the CLI's route), a project made
// from them (`likeness project fit`'s route) and the studio's document give the same faces and the same
// likeness-reconstruction-report/2.
#include <catch2/catch.hpp>

#include "core/sha256.h"
#include "document/case_commands.h"
#include "document/document_fixtures.h"
#include "project/project_case.h"
#include "reconstruction/load_case.h"
#include "reconstruction/make_method.h"
#include "reconstruction/reconstruction_report.h"

using namespace likeness;
using namespace likeness::document;
using namespace likeness::document::test;

namespace {

const std::vector<std::string> kGroups{"emaciated", "normal", "obese"};

reconstruction::CaseInputs inputsOf(const project::CaseFiles& files, methods::Method method) {
    reconstruction::CaseInputs in;
    in.skull = files.skull;
    in.dowels = files.dowels;
    in.templateHead = files.templateHead;
    in.variants = reconstruction::variantChoices(files.table, kGroups);
    in.method = method;
    return in;
}

}  // namespace

TEST_CASE("A case from files: every method gives a face per variant and the report names each input's digest",
          "[case][report]") {
    TempFolder tmp("case-report");
    const project::CaseFiles files = writeSyntheticCase(tmp.path());
    for (const methods::Method method : methods::kMethods) {
        INFO(methods::methodName(method));
        const reconstruction::Case c = reconstruction::loadCase(inputsOf(files, method));
        REQUIRE(c.variants.size() == 3);
        CHECK(c.variants[0].name == "emaciated");
        const std::unique_ptr<methods::ReconstructionMethod> made = reconstruction::makeMethod(c);
        CHECK(made->method() == method);
        const std::vector<methods::MethodFace> faces = reconstruction::reconstructVariants(c, *made);
        REQUIRE(faces.size() == 3);
        for (const methods::MethodFace& f : faces) CHECK(f.mesh.faceCount() > 100);
        const Json report = reconstruction::reconstructionReport(c, *made, faces);
        CHECK(report.at("format") == "likeness-reconstruction-report/2");
        CHECK(report.at("method") == methods::methodName(method));
        CHECK(report.at("inputs").at("skull").at("sha256") == sha256File(files.skull));
        CHECK(report.at("inputs").at("dowels").at("sha256") == sha256File(files.dowels));
        CHECK(report.at("inputs").contains("template") == (method == methods::Method::HSpline));
        CHECK(report.at("inputs").contains("network") == (method == methods::Method::TemplateFree));
        REQUIRE(report.at("dowels").size() == c.dowels.dowels.size());
        REQUIRE(report.at("variants").size() == 3);
        const Json& first = report.at("dowels")[0].at("variants").at("normal");
        CHECK(first.at("depth_mm").get<double>() == c.variants[1].depths[0]);
        CHECK(first.at("source") == c.variants[1].tableId);
        // Residuals where the method fits a surface through the tips, and there within the fit's tolerance.
        CHECK(first.contains("residual_mm") == (method == methods::Method::HSpline));
        if (method == methods::Method::HSpline)
            for (const Json& d : report.at("dowels"))
                for (const auto& [name, v] : d.at("variants").items()) CHECK(v.at("residual_mm").get<double>() < 0.02);
    }
}

TEST_CASE("The studio's document, `likeness project fit` and the report agree on a project's faces", "[case][report]") {
    SyntheticSession s("case-document");
    for (const methods::Method method : methods::kMethods) {
        INFO(methods::methodName(method));
        project::PlanSpec plan = s.doc.project().plan;
        plan.method = method;
        s.stack.execute(setPlan(plan));
        // The document's faces, as the Export step reports them.
        const reconstruction::Case fromDocument = s.doc.reconstructionCase();
        std::vector<methods::MethodFace> documentFaces;
        for (const project::VariantChoice& v : s.doc.project().variants.variants)
            documentFaces.push_back(s.doc.methodFace(v.name));
        const Json documentReport = reconstruction::reconstructionReport(fromDocument, s.doc.method(), documentFaces);
        // The same project read from disk as `likeness project fit` reads it.
        const reconstruction::Case fromProject = project::loadProjectCase(s.doc.project(), "");
        const std::unique_ptr<methods::ReconstructionMethod> made = reconstruction::makeMethod(fromProject);
        const std::vector<methods::MethodFace> projectFaces = reconstruction::reconstructVariants(fromProject, *made);
        REQUIRE(projectFaces.size() == documentFaces.size());
        for (std::size_t k = 0; k < projectFaces.size(); ++k) {
            CHECK(maxDistance(projectFaces[k].mesh, documentFaces[k].mesh) == 0.0);
            CHECK(projectFaces[k].residualMm == documentFaces[k].residualMm);
        }
        const Json projectReport = reconstruction::reconstructionReport(fromProject, *made, projectFaces);
        REQUIRE(projectReport.at("dowels").size() == documentReport.at("dowels").size());
        for (std::size_t i = 0; i < projectReport.at("dowels").size(); ++i) {
            const Json &a = projectReport.at("dowels")[i], &b = documentReport.at("dowels")[i];
            CHECK(a.at("position") == b.at("position"));
            CHECK(a.at("variants") == b.at("variants"));
        }
        for (std::size_t k = 0; k < projectFaces.size(); ++k) {
            CHECK(projectReport.at("variants")[k].at("table") == documentReport.at("variants")[k].at("table"));
            CHECK(projectReport.at("variants")[k].at("faces") == documentReport.at("variants")[k].at("faces"));
        }
    }
}
