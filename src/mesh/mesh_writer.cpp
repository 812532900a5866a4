#include "mesh/mesh_writer.h"

#include <algorithm>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mesh/gltf_writer.h"
#include "mesh/obj_writer.h"
#include "mesh/off_writer.h"
#include "mesh/ply_writer.h"
#include "mesh/stl_writer.h"

namespace likeness::mesh {

void writeMesh(const std::string& path, const TriangleMesh& mesh) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    mesh.requireFiniteForWriting(path);
    if (ext == ".ply")
        writeFileAtomic(path, [&](std::ostream& out) { writePly(out, mesh); });
    else if (ext == ".obj")
        writeFileAtomic(path, [&](std::ostream& out) { writeObj(out, mesh); });
    else if (ext == ".stl")
        writeFileAtomic(path, [&](std::ostream& out) { writeStl(out, mesh); });
    else if (ext == ".off")
        writeFileAtomic(path, [&](std::ostream& out) { writeOff(out, mesh); });
    else if (ext == ".gltf" || ext == ".glb")
        writeGltfScene(path, {NamedMesh{"mesh", mesh}});
    else
        throwFileError(path, "unknown mesh extension '" + ext + "' (expected .ply, .obj, .stl, .off, .gltf or .glb)");
}

}  // namespace likeness::mesh
