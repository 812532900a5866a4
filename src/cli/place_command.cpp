// `likeness place`: Rhine's 32 dowels placed automatically on a skull mesh (forensic/rhine_placement.h),
// written as a dowel file in the skull's own coordinates, with the rule that found each point and the
// Frankfurt horizontal the skull was oriented by. `--projections DIR` also writes the oriented skull's front,
// left, right and inferior projections with a mm grid (and a picks file of the frame they were made in), from
// which a manual placement is read; `--picks` back-projects such a placement instead of placing automatically.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "cli/commands.h"
#include "cli/frame_option.h"
#include "core/error.h"
#include "core/output_set.h"
#include "core/png_file.h"
#include "forensic/dowel_file.h"
#include "forensic/landmark_picks.h"
#include "forensic/rhine_placement.h"
#include "forensic/skull_projection.h"
#include "mesh/mesh_reader.h"

namespace likeness::cli {
namespace {

struct PlaceOptions {
    std::string skull;
    std::string out;
    std::string catalogue = "rhine";
    std::string frame = "x,y,z";
    bool noFrankfurt = false;
    double tilt = 0.0;
    std::string projections, picks;
    bool marks = false;
    double gridMm = 10.0, pixelMm = 0.5;
    std::vector<std::string> crops;
};

void printPoint(const char* label, const std::optional<Vec3>& p) {
    if (p) std::printf("  %-10s %8.2f %8.2f %8.2f\n", label, p->x(), p->y(), p->z());
    else std::printf("  %-10s not found\n", label);
}

// "VIEW:U0:U1:V0:V1:SCALE": a window of one projection, enlarged SCALE times (nearest pixel).
void writeCrop(const std::string& dir, const std::string& spec, const forensic::SkullProjection& view,
               const RgbImage& image) {
    std::stringstream in(spec);
    std::string part;
    std::vector<std::string> f;
    while (std::getline(in, part, ':')) f.push_back(part);
    if (f.size() != 6) throw Error("--crop " + spec + ": expected VIEW:U0:U1:V0:V1:SCALE");
    double n[5];
    for (int k = 0; k < 5; ++k) {
        std::size_t used = 0;
        try {
            n[k] = std::stod(f[k + 1], &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != f[k + 1].size() || !std::isfinite(n[k]))
            throw Error("--crop " + spec + ": '" + f[k + 1] + "' is not a number");
    }
    const int scale = int(n[4]);
    if (scale < 1 || scale > 16 || scale != n[4]) throw Error("--crop " + spec + ": SCALE must be a whole number 1-16");
    if (!(n[0] < n[1]) || !(n[2] < n[3])) throw Error("--crop " + spec + ": expected U0 < U1 and V0 < V1");
    const Vec2 a = view.pixelOf({std::max(n[0], -1e4), std::min(n[3], 1e4)});
    const Vec2 b = view.pixelOf({std::min(n[1], 1e4), std::max(n[2], -1e4)});
    const int c0 = int(std::clamp(a.x(), 0.0, double(image.width))), r0 = int(std::clamp(a.y(), 0.0, double(image.height)));
    const int c1 = int(std::clamp(b.x(), -1.0, double(image.width - 1))), r1 = int(std::clamp(b.y(), -1.0, double(image.height - 1)));
    if (c1 <= c0 || r1 <= r0) throw Error("--crop " + spec + ": the window is outside the image");
    RgbImage out;
    out.width = (c1 - c0 + 1) * scale;
    out.height = (r1 - r0 + 1) * scale;
    out.rgb.resize(std::size_t(out.width) * out.height * 3);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int k = 0; k < 3; ++k)
                out.rgb[(std::size_t(y) * out.width + x) * 3 + k] =
                    image.rgb[(std::size_t(r0 + y / scale) * image.width + c0 + x / scale) * 3 + k];
    std::string name = spec;
    for (char& ch : name)
        if (ch == ':') ch = '_';
    writePng(dir + "/crop-" + name + ".png", out);
}

int runPlace(const PlaceOptions& o) {
    if (o.catalogue != "rhine") throw Error("--catalogue: only \"rhine\" is placed automatically");
    if (!(o.pixelMm >= 0.05 && o.pixelMm <= 10.0)) throw Error("--pixel: expected 0.05-10 mm");
    if (!(o.gridMm == 0.0 || (o.gridMm >= 0.5 && o.gridMm <= 500.0))) throw Error("--grid: expected 0 (none) or 0.5-500 mm");
    for (const std::string& c : o.crops) {
        const std::string view = c.substr(0, c.find(':'));
        if (view != "midline") forensic::parseProjectionView(view);  // throws for an unknown view
    }
    OutputSet outputs({o.skull, o.picks});
    const std::string stagedDowels = outputs.stage(o.out);
    const forensic::SkullModel skull(mesh::readMesh(o.skull));
    if (!o.picks.empty()) {
        const forensic::LandmarkPicks picks = forensic::readLandmarkPicks(o.picks);
        const forensic::DowelSet set = forensic::backProjectPicks(skull, picks, o.picks);
        forensic::writeDowelFile(stagedDowels, set);
        outputs.commit();
        std::printf("back-projected %zu picks of %s onto %s\nwrote %s\n", set.dowels.size(), o.picks.c_str(),
                    o.skull.c_str(), o.out.c_str());
        return 0;
    }
    forensic::RhinePlacementOptions options;
    options.rotation = parseFrameOption(o.frame);
    options.frankfurt = !o.noFrankfurt;
    options.frankfurtTiltDeg = o.tilt;
    forensic::RhinePlacementReport report;
    const forensic::DowelSet set = forensic::placeRhineDowels(skull, options, &report);
    forensic::writeDowelFile(stagedDowels, set);
    outputs.commit();
    std::printf("mid-sagittal plane: normal (%.4f %.4f %.4f), offset %.2f mm, symmetry RMS %.2f mm\n",
                report.planeNormal.x(), report.planeNormal.y(), report.planeNormal.z(), report.planeOffset,
                report.symmetryRmsMm);
    const forensic::FrankfurtEstimate& fh = report.frankfurt;
    if (!options.frankfurt) std::printf("Frankfurt horizontal: not estimated (--no-frankfurt), tilt %.1f deg\n", o.tilt);
    else if (!fh.found) std::printf("Frankfurt horizontal: not found (%s); kept the frame's pitch, tilt %.1f deg\n",
                                    fh.failure.empty() ? "no ear opening or orbit floor" : fh.failure.c_str(), o.tilt);
    else if (!fh.applied) std::printf("Frankfurt horizontal: found (the input frame pitched %.1f deg), but in that frame %s; kept the frame's pitch\n",
                     fh.inputPitchDeg, fh.failure.c_str());
    else std::printf("Frankfurt horizontal: the input frame pitched %.1f deg (orbitale above porion), turned by %.1f deg\n",
                     fh.inputPitchDeg, fh.inputPitchDeg - o.tilt);
    if (options.frankfurt) {
        printPoint("porion-l", fh.porion[0]);
        printPoint("porion-r", fh.porion[1]);
        printPoint("orbitale-l", fh.orbitale[0]);
        printPoint("orbitale-r", fh.orbitale[1]);
    }
    for (std::size_t i = 0; i < set.dowels.size(); ++i) {
        const forensic::Dowel& d = set.dowels[i];
        std::printf("%-20s %8.2f %8.2f %8.2f  snap %.2f  %s\n", d.name.c_str(), d.position.x(), d.position.y(),
                    d.position.z(), report.snapDistanceMm[i], report.methods[i].c_str());
    }
    if (!report.skipped.empty()) std::printf("not placed: %s\n", forensic::describeSkipped(report.skipped).c_str());
    std::printf("wrote %zu dowels to %s\n", set.dowels.size(), o.out.c_str());
    if (!o.projections.empty()) {
        std::filesystem::create_directories(o.projections);
        forensic::SkullProjectionOptions po;
        po.pixelMm = o.pixelMm;
        for (forensic::ProjectionView v : {forensic::ProjectionView::Front, forensic::ProjectionView::Left,
                                           forensic::ProjectionView::Right, forensic::ProjectionView::Below}) {
            const forensic::SkullProjection view(skull, report.frame, v, po);
            std::vector<Vec2> marks;
            if (o.marks)
                for (const forensic::Dowel& d : set.dowels) marks.push_back(view.project(d.position));
            if (o.marks)
                for (const auto& p : {fh.porion[0], fh.porion[1], fh.orbitale[0], fh.orbitale[1]})
                    if (p) marks.push_back(view.project(*p));
            const RgbImage image = view.image(o.gridMm, marks);
            const std::string name = forensic::projectionViewName(v);
            writePng(o.projections + "/" + name + ".png", image);
            for (const std::string& c : o.crops)
                if (c.rfind(name + ":", 0) == 0) writeCrop(o.projections, c, view, image);
            if (v == forensic::ProjectionView::Right && skull.closed()) {
                // the mid-sagittal section in the right view's coordinates, for the midline landmarks
                const RgbImage cut = view.section(0.0, o.gridMm, marks);
                writePng(o.projections + "/midline.png", cut);
                for (const std::string& c : o.crops)
                    if (c.rfind("midline:", 0) == 0) writeCrop(o.projections, c, view, cut);
            }
        }
        forensic::LandmarkPicks picks;
        picks.landmarkSet = set.landmarkSet;
        picks.frame = report.frame;
        picks.how = "the frame of the projections in this directory; add one pick per landmark";
        forensic::writeLandmarkPicks(o.projections + "/picks.json", picks);
        std::printf("wrote the front, left, right and below projections, the mid-sagittal section (midline.png, in the right view's coordinates) (%.2f mm pixels, %.0f mm grid) and picks.json to %s\n",
                    o.pixelMm, o.gridMm, o.projections.c_str());
    }
    return 0;
}

}  // namespace

void addPlaceCommand(CLI::App& app, Runner& run) {
    auto o = std::make_shared<PlaceOptions>();
    CLI::App* sub = app.add_subcommand("place", "Place a landmark catalogue's dowels on a skull automatically");
    sub->add_option("--skull", o->skull, "Skull mesh (OBJ, STL, PLY, OFF, glTF), mm")->required();
    sub->add_option("--out", o->out, "Dowel file to write (likeness-dowels/1, skull coordinates)")->required();
    sub->add_flag("--no-frankfurt", o->noFrankfurt, "Keep the frame's pitch instead of the Frankfurt horizontal");
    sub->add_option("--frankfurt-tilt", o->tilt, "Correct the orientation: degrees about the left-right axis, positive turns the face up")
        ->capture_default_str();
    sub->add_option("--projections", o->projections, "Also write the oriented skull's projections (PNG, mm grid) and a picks file here");
    sub->add_flag("--marks", o->marks, "Mark the placed landmarks on the projections");
    sub->add_option("--grid", o->gridMm, "Grid spacing of the projections, mm")->capture_default_str();
    sub->add_option("--pixel", o->pixelMm, "Pixel size of the projections, mm")->capture_default_str();
    sub->add_option("--crop", o->crops, "Also write a window VIEW:U0:U1:V0:V1:SCALE of a projection (VIEW front, left, right, below or midline), enlarged");
    sub->add_option("--picks", o->picks, "Back-project a manual placement (likeness-landmark-picks/1) instead of placing automatically");
    sub->add_option("--catalogue", o->catalogue, "Landmark catalogue (rhine)")->capture_default_str();
    sub->add_option("--frame", o->frame, "Skull axes that become the subject's left, up and anterior, e.g. \"x,-z,y\"")
        ->capture_default_str();
    sub->callback([o, &run] { run = [o] { return runPlace(*o); }; });
}

}  // namespace likeness::cli
