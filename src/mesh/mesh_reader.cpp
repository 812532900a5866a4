#include "mesh/mesh_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/log.h"
#include "mesh/gltf_reader.h"
#include "mesh/obj_reader.h"
#include "mesh/off_reader.h"
#include "mesh/ply_reader.h"
#include "mesh/skull_scale.h"
#include "mesh/stl_reader.h"

namespace likeness::mesh {

TriangleMesh readMesh(const std::string& path, const ReadOptions& options) {
    if (!(options.scale > 0.0) || !std::isfinite(options.scale))
        throwFileError(path, "scale must be a positive number, got " + std::to_string(options.scale));
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".obj" && ext != ".stl" && ext != ".ply" && ext != ".off" && ext != ".gltf" && ext != ".glb")
        throwFileError(path, "unknown mesh extension '" + ext + "' (expected .obj, .stl, .ply, .off, .gltf or .glb)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throwFileError(path, std::string("cannot open for reading: ") + std::strerror(errno));
    if (std::filesystem::is_directory(path)) throwFileError(path, "is a folder, not a mesh file");

    TriangleMesh mesh;
    if (ext == ".obj")
        mesh = readObj(in, path);
    else if (ext == ".stl")
        mesh = readStl(in, path);
    else if (ext == ".ply")
        mesh = readPly(in, path);
    else if (ext == ".off")
        mesh = readOff(in, path);
    else
        mesh = readGltf(in, path, std::filesystem::path(path).parent_path().string());

    if (options.scale != 1.0)
        for (Vec3& p : mesh.positions) p *= options.scale;
    for (const Vec3& p : mesh.positions)
        if (!p.allFinite())
            throwFileError(path, "coordinates overflow after scaling by " + std::to_string(options.scale));
    mesh.validate(path);

    if (options.expectSkull && options.warnImplausibleSize) {
        const AxisBox box = mesh.bounds();
        if (!plausibleSkullSize(box)) {
            const Vec3 s = box.size();
            std::ostringstream msg;
            msg.precision(4);
            msg << path << ": skull measures " << s.x() << " x " << s.y() << " x " << s.z()
                << " mm, outside the plausible 60-300 mm per axis; wrong units? try --scale "
                << suggestSkullScale(mesh) * options.scale;
            logWarning(msg.str());
        }
    }
    return mesh;
}

}  // namespace likeness::mesh
