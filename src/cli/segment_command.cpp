// `likeness segment`: a CT volume in, the skull (and optionally the skin) out as a mesh, with no
// external segmentation software (seed 001, sections 13–14, names this as the missing step).
// Bone: threshold, keep the components with a thick core (skull and mandible, not the table or
// streak fragments); skin: threshold, cut sheets and table off by an opening, fill cavities; then a
// watertight isosurface (capped at the scan border), optional smoothing and decimation
// (volume::extractBoneSurface / extractSkinSurface).
#include <cstdio>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "cli/progress.h"
#include "core/error.h"
#include "core/output_set.h"
#include "core/stopwatch.h"
#include "mesh/mesh_writer.h"
#include "volume/read_volume.h"
#include "volume/tissue_surface.h"

namespace likeness::cli {
namespace {

struct SegmentOptions {
    std::string ct;
    std::optional<double> bone;
    std::optional<double> skin;
    std::string skull;
    std::string skinOut;
    std::size_t decimate = 0;
    int smooth = 0;
    volume::BoneCleanupOptions boneCleanup;
    volume::SkinCleanupOptions skinCleanup;
    bool noFill = false;
};

void progress(int step, int steps, const char* what) {
    printProgress("segment", step, steps, what);
}

volume::TissueSurfaceOptions surfaceOptions(const SegmentOptions& o, double threshold) {
    volume::TissueSurfaceOptions t;
    t.threshold = threshold;
    t.smoothIterations = o.smooth;
    t.decimate = o.decimate;
    return t;
}

void report(const char* what, const std::string& path, const mesh::TriangleMesh& m) {
    const Vec3 size = m.bounds().size();
    std::printf("%s: %s, %zu triangles, %zu vertices, box %.1f x %.1f x %.1f mm\n", what, path.c_str(), m.faceCount(),
                m.vertexCount(), size.x(), size.y(), size.z());
}

int runSegment(const SegmentOptions& o) {
    Stopwatch total;
    const int steps = o.skinOut.empty() ? 3 : 5;
    OutputSet outputs({o.ct});
    const std::string stagedSkull = outputs.stage(o.skull);
    const std::string stagedSkin = o.skinOut.empty() ? std::string() : outputs.stage(o.skinOut);
    int step = 0;
    progress(step, steps, "reading the volume");
    const volume::Volume ct = volume::readVolume(o.ct);
    double bone;
    if (o.bone)
        bone = *o.bone;
    else if (ct.hounsfield())
        bone = 300.0;
    else
        throw Error(o.ct + ": values are not in Hounsfield units; give the bone threshold with --bone");
    progress(++step, steps, "extracting the skull");
    const volume::TissueSurface boneSurface = volume::extractBoneSurface(ct, surfaceOptions(o, bone), o.boneCleanup);
    if (boneSurface.mesh.faces.empty()) throw Error(o.ct + ": no bone at the threshold " + std::to_string(bone));
    const mesh::TriangleMesh& skull = boneSurface.mesh;
    progress(++step, steps, "writing the skull");
    mesh::writeMesh(stagedSkull, skull);
    std::optional<mesh::TriangleMesh> skin;
    if (!o.skinOut.empty()) {
        double level;
        if (o.skin)
            level = *o.skin;
        else if (ct.hounsfield())
            level = -200.0;
        else
            throw Error(o.ct + ": values are not in Hounsfield units; give the skin threshold with --skin");
        progress(++step, steps, "extracting the skin");
        volume::SkinCleanupOptions cleanup = o.skinCleanup;
        cleanup.fillHoles = cleanup.fillSliceHoles = !o.noFill;
        skin = volume::extractSkinSurface(ct, surfaceOptions(o, level), cleanup).mesh;
        if (skin->faces.empty()) throw Error(o.ct + ": no soft tissue at the threshold " + std::to_string(level));
        progress(++step, steps, "writing the skin");
        mesh::writeMesh(stagedSkin, *skin);
    }
    outputs.commit();
    progress(steps, steps, "done");
    const auto& d = ct.dims();
    const Vec3 sp = ct.spacing();
    std::printf("volume: %s, %d x %d x %d voxels of %.3g x %.3g x %.3g mm\n", o.ct.c_str(), d.x(), d.y(), d.z(), sp.x(),
                sp.y(), sp.z());
    std::printf("bone mask: %zu components, %zu kept (thick core)\n", boneSurface.cleanup.components,
                boneSurface.cleanup.kept);
    report("skull", o.skull, skull);
    if (skin) report("skin", o.skinOut, *skin);
    std::printf("time: %.2f s\n", total.elapsedMs() / 1000.0);
    return 0;
}

}  // namespace

void addSegmentCommand(CLI::App& app, Runner& run) {
    auto o = std::make_shared<SegmentOptions>();
    CLI::App* cmd = app.add_subcommand("segment", "Extract the skull (and skin) surface from a CT volume");
    cmd->add_option("--ct", o->ct, "CT volume: a DICOM folder or file, .nrrd, .nhdr, .mhd, .mha, .inr, .inr.gz")
        ->required();
    cmd->add_option("--bone", o->bone, "Bone threshold (HU; default 300 for HU data)");
    cmd->add_option("--skin", o->skin, "Soft-tissue threshold for --skin-out (HU; default -200 for HU data)");
    cmd->add_option("--skull", o->skull, "Output skull mesh (.ply .obj .stl .off .gltf .glb)")->required();
    cmd->add_option("--skin-out", o->skinOut, "Also write the skin surface");
    cmd->add_option("--decimate", o->decimate, "Decimate each surface to at most this many triangles");
    cmd->add_option("--smooth", o->smooth, "Taubin smoothing iterations on each surface (default 0)");
    cmd->add_option("--bone-core", o->boneCleanup.coreRadius,
                    "Thickness test for bone components, mm: parts thinner than ~2x this (table, sheets) have no "
                    "core (default 1.5; 0 = whole sizes)");
    cmd->add_option("--bone-keep", o->boneCleanup.minCoreShare,
                    "Keep bone components whose core is at least this share of the largest (default 0.02)");
    cmd->add_option("--skin-opening", o->skinCleanup.openingRadius,
                    "Opening radius, mm, that cuts sheets and table off the head before the skin (default 3; 0 = off)");
    cmd->add_flag("--no-fill", o->noFill, "Keep cavities (airways, sinuses) in the skin surface");
    cmd->callback([o, &run] { run = [o] { return runSegment(*o); }; });
}

}  // namespace likeness::cli
