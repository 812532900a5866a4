#include "mesh/mesh_writer.h"

#include <algorithm>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "mesh/obj_writer.h"
#include "mesh/ply_writer.h"

namespace likeness::mesh {

void writeMesh(const std::string& path, const TriangleMesh& mesh) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".ply")
        writeFileAtomic(path, [&](std::ostream& out) { writePly(out, mesh); });
    else if (ext == ".obj")
        writeFileAtomic(path, [&](std::ostream& out) { writeObj(out, mesh); });
    else
        throwFileError(path, "unknown mesh extension '" + ext + "' (expected .ply or .obj)");
}

}  // namespace likeness::mesh
