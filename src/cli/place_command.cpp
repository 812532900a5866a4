// `likeness place`: Rhine's 32 dowels placed automatically on a skull mesh (forensic/rhine_placement.h),
// written as a dowel file in the skull's own coordinates, with the rule that found each point.
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "core/error.h"
#include "forensic/dowel_file.h"
#include "forensic/rhine_placement.h"
#include "mesh/mesh_reader.h"

namespace likeness::cli {
namespace {

struct PlaceOptions {
    std::string skull;
    std::string out;
    std::string catalogue = "rhine";
    std::string frame = "x,y,z";
};

// "a,b,c": the skull axes (signed) that become the anatomical X (subject's left), Y (up), Z (anterior).
Mat3 parseFrame(const std::string& text) {
    Mat3 R = Mat3::Zero();
    int row = 0;
    std::size_t i = 0;
    while (i < text.size() && row < 3) {
        double sign = 1.0;
        if (text[i] == '-' || text[i] == '+') sign = text[i++] == '-' ? -1.0 : 1.0;
        if (i >= text.size() || text[i] < 'x' || text[i] > 'z')
            throw Error("--frame: expected three signed axes like \"x,-z,y\", got \"" + text + "\"");
        R(row++, text[i++] - 'x') = sign;
        if (i < text.size() && text[i] == ',') ++i;
    }
    if (row != 3 || i != text.size() || std::abs(std::abs(R.determinant()) - 1.0) > 1e-9)
        throw Error("--frame: expected three distinct signed axes like \"x,-z,y\", got \"" + text + "\"");
    if (R.determinant() < 0)
        throw Error("--frame \"" + text + "\" mirrors the skull; a rigid frame keeps the handedness");
    return R;
}

int runPlace(const PlaceOptions& o) {
    if (o.catalogue != "rhine") throw Error("--catalogue: only \"rhine\" is placed automatically");
    forensic::RhinePlacementOptions options;
    options.rotation = parseFrame(o.frame);
    const forensic::SkullModel skull(mesh::readMesh(o.skull));
    forensic::RhinePlacementReport report;
    const forensic::DowelSet set = forensic::placeRhineDowels(skull, options, &report);
    forensic::writeDowelFile(o.out, set);
    std::printf("mid-sagittal plane: normal (%.4f %.4f %.4f), offset %.2f mm, symmetry RMS %.2f mm\n",
                report.planeNormal.x(), report.planeNormal.y(), report.planeNormal.z(), report.planeOffset,
                report.symmetryRmsMm);
    for (std::size_t i = 0; i < set.dowels.size(); ++i) {
        const forensic::Dowel& d = set.dowels[i];
        std::printf("%-20s %8.2f %8.2f %8.2f  snap %.2f  %s\n", d.name.c_str(), d.position.x(), d.position.y(),
                    d.position.z(), report.snapDistanceMm[i], report.methods[i].c_str());
    }
    std::printf("wrote %zu dowels to %s\n", set.dowels.size(), o.out.c_str());
    return 0;
}

}  // namespace

void addPlaceCommand(CLI::App& app, Runner& run) {
    auto o = std::make_shared<PlaceOptions>();
    CLI::App* sub = app.add_subcommand("place", "Place a landmark catalogue's dowels on a skull automatically");
    sub->add_option("--skull", o->skull, "Skull mesh (OBJ, STL, PLY, OFF, glTF), mm")->required();
    sub->add_option("--out", o->out, "Dowel file to write (likeness-dowels/1, skull coordinates)")->required();
    sub->add_option("--catalogue", o->catalogue, "Landmark catalogue (rhine)")->capture_default_str();
    sub->add_option("--frame", o->frame, "Skull axes that become the subject's left, up and anterior, e.g. \"x,-z,y\"")
        ->capture_default_str();
    sub->callback([o, &run] { run = [o] { return runPlace(*o); }; });
}

}  // namespace likeness::cli
