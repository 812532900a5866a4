#pragma once
// Shared by the studio tests: temporary folders, a synthetic case written to disk (so every test runs
// without the sample), and the sample case when tools/setup.sh has prepared it.

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "document/case_document.h"
#include "document/command_stack.h"
#include "forensic/dowel_file.h"
#include "forensic/skin_landmarks.h"
#include "mesh/mesh_writer.h"
#include "methods/template_head.h"
#include "spline/generic_head.h"
#include "spline/tessellate.h"

namespace likeness::document::test {

namespace fs = std::filesystem;

// A fresh folder under the temporary directory, removed with its contents at the end of the scope.
class TempFolder {
  public:
    explicit TempFolder(const std::string& name) {
        static std::atomic<int> counter{0};
        path_ = fs::temp_directory_path() /
                ("likeness_studio_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
    ~TempFolder() {
        std::error_code ec;
        fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }
    std::string file(const std::string& name) const { return (path_ / name).string(); }

  private:
    fs::path path_;
};

inline void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

inline std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// The synthetic template: the generic head, level 1 everywhere and level 2 over the face, with the 32
// Rhine landmarks on an 8 x 4 grid over the face (u 0.40..0.61, v 0.45..0.75).
inline methods::TemplateHead syntheticTemplate() {
    methods::TemplateHead head;
    head.surface = spline::makeGenericHead();
    head.surface.refineAll(0);
    std::vector<std::array<int, 2>> face;
    const spline::SurfaceDomain& d1 = head.surface.domain(1);
    for (int cv = 0; cv < d1.cellsV; ++cv)
        for (int cu = 0; cu < d1.cellsU; ++cu) {
            const double u = (cu + 0.5) / d1.cellsU, v = (cv + 0.5) / d1.cellsV;
            if (u > 0.3 && u < 0.7 && v > 0.3 && v < 0.9) face.push_back({cu, cv});
        }
    head.surface.refine(1, face);
    const auto& names = forensic::requiredSkinLandmarks();
    for (std::size_t k = 0; k < names.size(); ++k) {
        const Vec2 uv(0.40 + 0.03 * static_cast<double>(k % 8), 0.45 + 0.10 * static_cast<double>(k / 8));
        head.landmarks.push_back({names[k], uv, head.surface.evaluate(uv.x(), uv.y()).position, 0.0});
    }
    head.sourceMesh = "generic";
    return head;
}

// Writes a synthetic case into `folder`: template.json, skull.ply (the template head 10 mm inwards,
// tessellated) and dowels.json (the 32 Rhine dowels on the skull under the template's landmarks, no
// directions, no depths: the Rhine tables give them).
inline project::CaseFiles writeSyntheticCase(const fs::path& folder) {
    const methods::TemplateHead head = syntheticTemplate();
    project::CaseFiles files;
    files.templateHead = (folder / "template.json").string();
    files.skull = (folder / "skull.ply").string();
    files.dowels = (folder / "dowels.json").string();
    methods::writeTemplate(files.templateHead, head);

    spline::TessellationOptions tess;
    tess.samplesU = tess.samplesV = 96;
    mesh::TriangleMesh skull = spline::tessellate(head.surface, tess);
    for (std::size_t k = 0; k < skull.positions.size(); ++k) skull.positions[k] -= 10.0 * skull.normals[k];
    skull.computeVertexNormals();
    mesh::writeMesh(files.skull, skull);

    forensic::DowelSet dowels;
    dowels.landmarkSet = "rhine";
    for (const methods::TemplateLandmark& l : head.landmarks) {
        const spline::SurfacePoint p = head.surface.evaluate(l.uv.x(), l.uv.y());
        forensic::Dowel d;
        d.name = l.name;
        d.position = p.position - 10.0 * p.normal;
        dowels.dowels.push_back(d);
    }
    forensic::writeDowelFile(files.dowels, dowels);
    return files;
}

// A synthetic case on disk, opened as a document with its undo history: what most studio tests start from.
struct SyntheticSession {
    explicit SyntheticSession(const std::string& name)
        : tmp(name), files(writeSyntheticCase(tmp.path())), doc(documentFromCase(files)), stack(doc) {}
    TempFolder tmp;
    project::CaseFiles files;
    Document doc;
    CommandStack stack;
};

// The sample case's folder (LIKENESS_SAMPLE_DIR) when it holds skull.ply and template.json, else "".
inline std::string sampleDirectory() {
    const char* dir = std::getenv("LIKENESS_SAMPLE_DIR");
    if (!dir || !*dir) return {};
    const fs::path p(dir);
    return fs::exists(p / "skull.ply") && fs::exists(p / "template.json") ? p.string() : std::string();
}

// The largest distance between corresponding vertices of two meshes, mm (1e9 when their counts differ).
inline double maxDistance(const mesh::TriangleMesh& a, const mesh::TriangleMesh& b) {
    if (a.vertexCount() != b.vertexCount()) return 1e9;
    double worst = 0;
    for (std::size_t k = 0; k < a.vertexCount(); ++k) worst = std::max(worst, (a.positions[k] - b.positions[k]).norm());
    return worst;
}

}  // namespace likeness::document::test
