// `likeness snapshot`: renders meshes, landmarks and dowels to a PNG on the CPU, for checking a skull,
// a face or a dowel placement on a machine without a display.
#include <cstdio>

#include "cli/commands.h"
#include "cli/snapshot_render.h"
#include "core/error.h"
#include "core/json_file.h"
#include "mesh/mesh_reader.h"

namespace likeness::cli {
namespace {

struct SnapshotArgs {
    std::vector<std::string> meshes;
    std::vector<std::string> points;
    std::string out;
    std::vector<std::string> views{"front"};
    int size = 600;
    double markerRadius = 1.5;
    std::string clip;
    std::vector<int> seeThrough;
};

constexpr std::array<Rgb, 4> kMarkerColours{{{220, 40, 40}, {40, 200, 230}, {240, 160, 30}, {200, 60, 200}}};

// Markers from a JSON file: a dowel file ("dowels": position, optional direction and depth_mm or tip),
// a landmark file ("landmarks": position) or a plain array of [x, y, z].
std::vector<SnapshotMarker> readMarkers(const std::string& path, Rgb colour) {
    const Json doc = readJsonFile(path);
    const Json* list = &doc;
    if (doc.is_object()) {
        if (doc.contains("dowels"))
            list = &doc["dowels"];
        else if (doc.contains("landmarks"))
            list = &doc["landmarks"];
        else
            throw Error(path + ": expected a 'dowels' or 'landmarks' array");
    }
    if (!list->is_array()) throw Error(path + ": the point list is not an array");
    std::vector<SnapshotMarker> markers;
    for (std::size_t i = 0; i < list->size(); ++i) {
        const Json& e = (*list)[i];
        const std::string where = path + ": entry " + std::to_string(i);
        SnapshotMarker mk;
        mk.color = colour;
        if (e.is_array()) {
            mk.base = vec3FromJson(e, where);
        } else {
            mk.base = vec3FromJson(requireField(e, "position", where), where + " position");
            if (e.contains("tip")) {
                mk.tip = vec3FromJson(e["tip"], where + " tip");
            } else if (e.contains("direction") && e.contains("depth_mm") && e["depth_mm"].is_number()) {
                const Vec3 dir = vec3FromJson(e["direction"], where + " direction").normalized();
                mk.tip = mk.base + e["depth_mm"].get<double>() * dir;
            }
        }
        markers.push_back(mk);
    }
    return markers;
}

std::optional<ClipPlane> parseClip(const std::string& text) {
    if (text.empty()) return std::nullopt;
    if (text.size() < 3 || std::string("xyz").find(text[0]) == std::string::npos || (text[1] != '<' && text[1] != '>'))
        throw Error("--clip: expected AXIS<VALUE or AXIS>VALUE, e.g. z<0, got '" + text + "'");
    ClipPlane clip;
    clip.axis = text[0] - 'x';
    clip.keepBelow = text[1] == '<';
    try {
        std::size_t used = 0;
        clip.value = std::stod(text.substr(2), &used);
        if (used != text.size() - 2) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
        throw Error("--clip: '" + text.substr(2) + "' is not a number (mm)");
    }
    return clip;
}

int runSnapshot(const SnapshotArgs& a) {
    const std::optional<ClipPlane> clip = parseClip(a.clip);
    std::vector<mesh::TriangleMesh> meshes;
    for (const std::string& path : a.meshes) meshes.push_back(mesh::readMesh(path));
    std::vector<SnapshotMarker> markers;
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        std::vector<SnapshotMarker> more = readMarkers(a.points[i], kMarkerColours[i % kMarkerColours.size()]);
        markers.insert(markers.end(), more.begin(), more.end());
    }
    SnapshotOptions options;
    options.views = a.views;
    options.tileSize = a.size;
    options.markerRadius = a.markerRadius;
    options.clip = clip;
    options.seeThrough.assign(meshes.size(), false);
    for (int k : a.seeThrough) {
        if (k < 1 || k > static_cast<int>(meshes.size()))
            throw Error("--see-through: mesh number " + std::to_string(k) + " is not between 1 and " +
                        std::to_string(meshes.size()));
        options.seeThrough[k - 1] = true;
    }
    const RgbImage image = renderSnapshot(meshes, markers, options);
    writePng(a.out, image);
    std::printf("snapshot: %s, %d x %d pixels, %zu meshes, %zu markers\n", a.out.c_str(), image.width, image.height,
                meshes.size(), markers.size());
    return 0;
}

}  // namespace

void addSnapshotCommand(CLI::App& app, Runner& run) {
    auto args = std::make_shared<SnapshotArgs>();
    CLI::App* cmd = app.add_subcommand("snapshot", "Render meshes, landmarks and dowels to a PNG on the CPU");
    cmd->add_option("--mesh", args->meshes, "Mesh to draw (OBJ, STL, PLY, OFF, glTF); repeat for several")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--points", args->points, "Dowel or landmark JSON file to draw as markers; repeatable")
        ->check(CLI::ExistingFile);
    cmd->add_option("--out", args->out, "PNG file to write")->required();
    cmd->add_option("--view", args->views, "Views, tiled: front, back, left, right, top, bottom, oblique")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--size", args->size, "Tile size in pixels")->check(CLI::Range(16, 4096))->capture_default_str();
    cmd->add_option("--marker-radius", args->markerRadius, "Marker radius (mm)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--clip", args->clip, "Keep only AXIS<VALUE or AXIS>VALUE (mm), e.g. z<0, to look inside");
    cmd->add_option("--see-through", args->seeThrough, "Mesh numbers (1 = first --mesh) drawn at 40 % opacity")
        ->delimiter(',');
    cmd->callback([&run, args] { run = [args] { return runSnapshot(*args); }; });
}

}  // namespace likeness::cli
