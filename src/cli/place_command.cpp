// `likeness place`: Rhine's 32 dowels placed automatically on a skull mesh (forensic/rhine_placement.h),
// written as a dowel file in the skull's own coordinates, with the rule that found each point.
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/frame_option.h"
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

int runPlace(const PlaceOptions& o) {
    if (o.catalogue != "rhine") throw Error("--catalogue: only \"rhine\" is placed automatically");
    forensic::RhinePlacementOptions options;
    options.rotation = parseFrameOption(o.frame);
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
