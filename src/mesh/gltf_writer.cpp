#include "mesh/gltf_writer.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <ostream>

#include <tiny_gltf.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace likeness::mesh {
namespace {

// Appends `bytes` to the buffer (4-byte aligned) as a new buffer view; returns the view's index.
int appendView(tinygltf::Model& model, const void* bytes, std::size_t size, int target) {
    auto& data = model.buffers[0].data;
    while (data.size() % 4 != 0) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), p, p + size);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size()) - 1;
}

int appendVec3Accessor(tinygltf::Model& model, const std::vector<Vec3>& values, bool withBounds) {
    std::vector<float> floats;
    floats.reserve(3 * values.size());
    std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -std::numeric_limits<double>::infinity());
    for (const Vec3& v : values)
        for (int k = 0; k < 3; ++k) {
            const float f = static_cast<float>(v[k]);
            floats.push_back(f);
            lo[k] = std::min<double>(lo[k], f);
            hi[k] = std::max<double>(hi[k], f);
        }
    tinygltf::Accessor a;
    a.bufferView = appendView(model, floats.data(), floats.size() * sizeof(float), TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = values.size();
    if (withBounds) {  // required for POSITION by the glTF specification
        a.minValues = lo;
        a.maxValues = hi;
    }
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
}

}  // namespace

void writeGltfScene(std::ostream& out, const std::vector<NamedMesh>& scene, bool binary) {
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "Likeness (units mm)";
    model.buffers.emplace_back();
    tinygltf::Scene s;
    for (const NamedMesh& named : scene) {
        const TriangleMesh& m = named.mesh;
        tinygltf::Node node;
        node.name = named.name;
        if (!m.faces.empty()) {
            tinygltf::Primitive prim;
            prim.mode = TINYGLTF_MODE_TRIANGLES;
            prim.attributes["POSITION"] = appendVec3Accessor(model, m.positions, true);
            if (!m.normals.empty() && m.normals.size() == m.positions.size())
                prim.attributes["NORMAL"] = appendVec3Accessor(model, m.normals, false);
            for (const VertexScalar& sc : m.scalars)
                if (sc.values.size() == m.positions.size()) {
                    // Application-specific attributes start with '_' (glTF 2.0, 3.7.2.1).
                    std::string name = "_" + sc.name;
                    for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
                    tinygltf::Accessor a;
                    a.bufferView = appendView(model, sc.values.data(), sc.values.size() * sizeof(float),
                                              TINYGLTF_TARGET_ARRAY_BUFFER);
                    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
                    a.type = TINYGLTF_TYPE_SCALAR;
                    a.count = sc.values.size();
                    model.accessors.push_back(a);
                    prim.attributes[name] = static_cast<int>(model.accessors.size()) - 1;
                }
            std::vector<std::uint32_t> indices;
            indices.reserve(3 * m.faces.size());
            for (const auto& f : m.faces)
                for (int k = 0; k < 3; ++k) indices.push_back(static_cast<std::uint32_t>(f[k]));
            tinygltf::Accessor a;
            a.bufferView = appendView(model, indices.data(), indices.size() * sizeof(std::uint32_t),
                                      TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
            a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
            a.type = TINYGLTF_TYPE_SCALAR;
            a.count = indices.size();
            model.accessors.push_back(a);
            prim.indices = static_cast<int>(model.accessors.size()) - 1;
            tinygltf::Mesh mesh;
            mesh.name = named.name;
            mesh.primitives.push_back(prim);
            model.meshes.push_back(mesh);
            node.mesh = static_cast<int>(model.meshes.size()) - 1;
        }
        model.nodes.push_back(node);
        s.nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
    }
    if (model.buffers[0].data.empty()) model.buffers.clear();
    model.scenes.push_back(s);
    model.defaultScene = 0;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, out, !binary, binary)) throw Error("glTF serialisation failed");
}

void writeGltfScene(const std::string& path, const std::vector<NamedMesh>& scene) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".glb" && ext != ".gltf")
        throwFileError(path, "unknown glTF extension '" + ext + "' (expected .glb or .gltf)");
    for (const NamedMesh& m : scene) m.mesh.requireFiniteForWriting(path + " (" + m.name + ")");
    writeFileAtomic(path, [&](std::ostream& out) {
        try {
            writeGltfScene(out, scene, ext == ".glb");
        } catch (const Error& e) {
            throwFileError(path, e.what());
        }
    });
}

}  // namespace likeness::mesh
