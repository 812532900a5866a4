#include "mesh/gltf_reader.h"

#include <cstring>
#include <functional>
#include <istream>

#include <tiny_gltf.h>

#include "core/error.h"
#include "core/json_file.h"
#include "core/log.h"
#include "mesh/reader_support.h"

namespace likeness::mesh {
namespace {

using Mat4 = Eigen::Matrix4d;

constexpr const char* kDraco = "KHR_draco_mesh_compression";
constexpr const char* kDracoRefused =
    "Draco-compressed meshes (KHR_draco_mesh_compression) are not supported; export without Draco compression";

std::uint32_t littleUint32(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = v << 8 | static_cast<unsigned char>(bytes[at + k]);
    return v;
}

// The JSON text of a .gltf, or of a .glb's first chunk; throws for a glTF 1.0 binary (header version 1).
std::string jsonText(const std::string& bytes, const std::string& name) {
    if (bytes.size() < 12 || bytes.compare(0, 4, "glTF") != 0) return bytes;
    if (littleUint32(bytes, 4) == 1) throwFileError(name, "glTF 1.0 is not supported; convert to glTF 2.0");
    if (bytes.size() < 20 || littleUint32(bytes, 16) != 0x4E4F534Au) return {};  // "JSON"; tinygltf says what is wrong
    return bytes.substr(20, std::min<std::size_t>(littleUint32(bytes, 12), bytes.size() - 20));
}

bool listsString(const Json& doc, const char* key, const char* value) {
    const auto it = doc.find(key);
    if (it == doc.end() || !it->is_array()) return false;
    for (const Json& v : *it)
        if (v.is_string() && v.get<std::string>() == value) return true;
    return false;
}

// Refuses plainly what tinygltf would refuse obscurely: glTF 1.0 (asset.version 1.x, or its dictionaries
// where 2.0 has arrays) and required Draco compression. A file that is no JSON is left to tinygltf.
void refuseUnsupported(const std::string& bytes, const std::string& name) {
    const Json doc = Json::parse(jsonText(bytes, name), nullptr, false);
    if (!doc.is_object()) return;
    bool version1 = false;
    if (const auto asset = doc.find("asset"); asset != doc.end() && asset->is_object()) {
        const auto v = asset->find("version");
        if (v != asset->end() && v->is_string()) version1 = v->get<std::string>().starts_with("1");
        if (v != asset->end() && v->is_number()) version1 = v->get<double>() < 2.0;
    }
    for (const char* key : {"meshes", "accessors", "nodes", "buffers"})
        if (const auto it = doc.find(key); it != doc.end() && it->is_object() && !it->empty()) version1 = true;
    if (version1) throwFileError(name, "glTF 1.0 is not supported; convert to glTF 2.0");
    if (listsString(doc, "extensionsRequired", kDraco)) throwFileError(name, kDracoRefused);
}

bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;  // geometry only: never decode untrusted image bytes
}

Mat4 localTransform(const tinygltf::Node& node) {
    Mat4 m = Mat4::Identity();
    if (node.matrix.size() == 16) {
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m(r, c) = node.matrix[4 * c + r];  // column-major
        return m;
    }
    Eigen::Affine3d a = Eigen::Affine3d::Identity();
    if (node.translation.size() == 3) a.translate(Vec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4)
        a.rotate(
            Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]).normalized());
    if (node.scale.size() == 3) a.scale(Vec3(node.scale[0], node.scale[1], node.scale[2]));
    return a.matrix();
}

// Bounds-checked view of an accessor's elements: element i starts at data + i * stride.
struct AccessorView {
    const unsigned char* data = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
    int componentType = 0;
};

AccessorView viewOf(const tinygltf::Model& model, int index, int type, const std::string& name, const char* what) {
    if (index < 0 || index >= static_cast<int>(model.accessors.size()))
        throwFileError(name, std::string(what) + " accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = model.accessors[index];
    if (a.type != type)
        throwFileError(name, std::string(what) + " accessor " + std::to_string(index) + " has the wrong type");
    if (a.sparse.isSparse) throwFileError(name, std::string(what) + " accessor uses sparse storage (not supported)");
    if (a.bufferView < 0 || a.bufferView >= static_cast<int>(model.bufferViews.size()))
        throwFileError(name, std::string(what) + " accessor " + std::to_string(index) + " has no buffer view");
    const tinygltf::BufferView& bv = model.bufferViews[a.bufferView];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(model.buffers.size()))
        throwFileError(name, "buffer view " + std::to_string(a.bufferView) + " refers to a missing buffer");
    const auto& buffer = model.buffers[bv.buffer].data;
    const int componentSize = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
    const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    if (componentSize <= 0 || components <= 0)
        throwFileError(name, std::string(what) + " accessor has an unknown component type");
    const std::size_t element = static_cast<std::size_t>(componentSize) * static_cast<std::size_t>(components);
    const std::size_t stride = bv.byteStride > 0 ? bv.byteStride : element;
    const std::size_t begin = bv.byteOffset + a.byteOffset;
    const std::size_t viewEnd = bv.byteOffset + bv.byteLength;
    if (stride < element || viewEnd > buffer.size() || viewEnd < bv.byteOffset || begin < bv.byteOffset ||
        (a.count > 0 &&
         (begin > viewEnd || (viewEnd - begin - element) / stride + 1 < a.count || viewEnd - begin < element)))
        throwFileError(name, std::string(what) + " accessor " + std::to_string(index) + " reaches past its buffer");
    return {buffer.data() + begin, stride, a.count, a.componentType};
}

Vec3 readVec3(const AccessorView& v, std::size_t i) {
    float f[3];
    std::memcpy(f, v.data + i * v.stride, sizeof f);
    return Vec3(f[0], f[1], f[2]);
}

std::uint32_t readIndex(const AccessorView& v, std::size_t i) {
    const unsigned char* p = v.data + i * v.stride;
    switch (v.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return *p;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t s;
            std::memcpy(&s, p, sizeof s);
            return s;
        }
        default: {
            std::uint32_t u;
            std::memcpy(&u, p, sizeof u);
            return u;
        }
    }
}

bool isTriangleMode(int mode) {
    return mode < 0 || mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
           mode == TINYGLTF_MODE_TRIANGLE_FAN;
}

// Appends the triangles of a TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN index list, offset by `base`, as
// glTF 2.0 (section 3.7.2.1) orders them: strip triangle i is (i, i+1+i%2, i+2-i%2), alternating the
// winding; fan triangle i is (i+1, i+2, 0). The triangles a strip repeats an index in (to join pieces)
// are left out.
void appendTriangles(const std::vector<std::uint32_t>& v, int mode, int base, std::vector<Eigen::Vector3i>& faces) {
    const auto add = [&](std::size_t a, std::size_t b, std::size_t c) {
        if (mode != TINYGLTF_MODE_TRIANGLES && (v[a] == v[b] || v[b] == v[c] || v[a] == v[c])) return;
        faces.emplace_back(base + static_cast<int>(v[a]), base + static_cast<int>(v[b]), base + static_cast<int>(v[c]));
    };
    if (mode == TINYGLTF_MODE_TRIANGLES)
        for (std::size_t i = 0; i + 2 < v.size(); i += 3) add(i, i + 1, i + 2);
    else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
        for (std::size_t i = 0; i + 2 < v.size(); ++i) add(i, i + 1 + i % 2, i + 2 - i % 2);
    else
        for (std::size_t i = 0; i + 2 < v.size(); ++i) add(i + 1, i + 2, 0);
}

void appendPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& prim, const Mat4& world,
                     const std::string& name, TriangleMesh& out) {
    const auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) throwFileError(name, "a triangle primitive has no POSITION attribute");
    if (prim.extensions.count(kDraco) && pos->second >= 0 && pos->second < static_cast<int>(model.accessors.size()) &&
        model.accessors[pos->second].bufferView < 0)
        throwFileError(name, kDracoRefused);  // no uncompressed fallback
    const AccessorView P = viewOf(model, pos->second, TINYGLTF_TYPE_VEC3, name, "POSITION");
    if (P.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) throwFileError(name, "POSITION is not of float type");
    AccessorView N;
    bool normals = false;
    if (const auto nor = prim.attributes.find("NORMAL"); nor != prim.attributes.end()) {
        N = viewOf(model, nor->second, TINYGLTF_TYPE_VEC3, name, "NORMAL");
        normals = N.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && N.count == P.count;
    }
    const std::size_t base = out.positions.size();
    if (P.count > static_cast<std::size_t>(std::numeric_limits<int>::max()) - base)
        throwFileError(name, "too many vertices");
    const Mat3 linear = world.topLeftCorner<3, 3>();
    const Mat3 normalMatrix = linear.inverse().transpose();
    // Normals of the merged mesh exist only when every primitive has them.
    const bool keepNormals = normals && out.normals.size() == base;
    if (!keepNormals) out.normals.clear();
    for (std::size_t i = 0; i < P.count; ++i) {
        const Vec3 p = linear * readVec3(P, i) + world.topRightCorner<3, 1>();
        detail::requireFinite(p, name, " (POSITION element " + std::to_string(i) + ")");
        out.positions.push_back(p);
        if (keepNormals) {
            const Vec3 n = normalMatrix * readVec3(N, i);
            out.normals.push_back(n.allFinite() && n.norm() > 0.0 ? Vec3(n.normalized()) : Vec3::Zero());
        }
    }
    std::vector<std::uint32_t> indices;
    if (prim.indices >= 0) {
        const AccessorView I = viewOf(model, prim.indices, TINYGLTF_TYPE_SCALAR, name, "index");
        if (I.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            I.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            I.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            throwFileError(name, "indices are not of an unsigned integer type");
        indices.resize(I.count);
        for (std::size_t i = 0; i < I.count; ++i) indices[i] = readIndex(I, i);
    } else {
        indices.resize(P.count);
        for (std::size_t i = 0; i < P.count; ++i) indices[i] = static_cast<std::uint32_t>(i);
    }
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode == TINYGLTF_MODE_TRIANGLES && indices.size() % 3 != 0)
        throwFileError(name,
                       "triangle primitive has " + std::to_string(indices.size()) + " indices (not a multiple of 3)");
    for (const std::uint32_t i : indices)
        if (i >= P.count)
            throwFileError(name, "index " + std::to_string(i) + " out of range (" + std::to_string(P.count) +
                                     " vertices in the primitive)");
    appendTriangles(indices, mode, static_cast<int>(base), out.faces);
}

}  // namespace

std::vector<NamedMesh> readGltfScene(std::istream& in, const std::string& name, const std::string& baseDir) {
    const std::string bytes = detail::readAll(in, name);
    if (bytes.empty()) throwFileError(name, "empty file");
    refuseUnsupported(bytes, name);
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&skipImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    bool ok = false;
    if (bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0)
        ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                         static_cast<unsigned int>(bytes.size()), baseDir);
    else
        ok = loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                        baseDir);
    if (!ok) throwFileError(name, "not a valid glTF 2.0 file: " + detail::quoted(err.empty() ? warn : err, 160));

    std::vector<NamedMesh> scene;
    std::size_t pointsAndLines = 0;  // primitives of modes POINTS, LINES, LINE_LOOP, LINE_STRIP
    std::vector<char> visiting(model.nodes.size(), 0);
    std::function<void(int, const Mat4&, int)> visit = [&](int index, const Mat4& parent, int depth) {
        if (index < 0 || index >= static_cast<int>(model.nodes.size()))
            throwFileError(name, "scene refers to missing node " + std::to_string(index));
        if (visiting[index] || depth > 64)
            throwFileError(name, "node hierarchy has a cycle at node " + std::to_string(index));
        visiting[index] = 1;
        const tinygltf::Node& node = model.nodes[index];
        const Mat4 world = parent * localTransform(node);
        if (!world.allFinite()) throwFileError(name, "node " + std::to_string(index) + " has a non-finite transform");
        if (node.mesh >= 0) {
            if (node.mesh >= static_cast<int>(model.meshes.size()))
                throwFileError(
                    name, "node " + std::to_string(index) + " refers to missing mesh " + std::to_string(node.mesh));
            const tinygltf::Mesh& mesh = model.meshes[node.mesh];
            NamedMesh named;
            named.name = !node.name.empty()   ? node.name
                         : !mesh.name.empty() ? mesh.name
                                              : "node" + std::to_string(index);
            for (const auto& prim : mesh.primitives)
                if (isTriangleMode(prim.mode))
                    appendPrimitive(model, prim, world, name, named.mesh);
                else if (prim.mode <= TINYGLTF_MODE_LINE_STRIP)
                    ++pointsAndLines;
                else
                    throwFileError(name, "mesh " + std::to_string(node.mesh) + " has a primitive of unknown mode " +
                                             std::to_string(prim.mode));
            named.mesh.validate(name);
            if (!named.mesh.faces.empty()) scene.push_back(std::move(named));
        }
        for (int child : node.children) visit(child, world, depth + 1);
        visiting[index] = 0;
    };
    if (!model.scenes.empty()) {
        const int s = model.defaultScene >= 0 && model.defaultScene < static_cast<int>(model.scenes.size())
                          ? model.defaultScene
                          : 0;
        for (int root : model.scenes[s].nodes) visit(root, Mat4::Identity(), 0);
    } else {
        for (std::size_t i = 0; i < model.nodes.size(); ++i) visit(static_cast<int>(i), Mat4::Identity(), 0);
    }
    if (pointsAndLines > 0 && scene.empty())
        throwFileError(name, "has only point and line primitives, no triangles to read");
    if (pointsAndLines > 0)
        logWarning(name + ": skipped " + std::to_string(pointsAndLines) +
                   " point and line primitives (only triangles, strips and fans are read)");
    return scene;
}

TriangleMesh readGltf(std::istream& in, const std::string& name, const std::string& baseDir) {
    TriangleMesh merged;
    bool normals = true;
    for (NamedMesh& part : readGltfScene(in, name, baseDir)) {
        const int base = static_cast<int>(merged.positions.size());
        normals = normals && part.mesh.normals.size() == part.mesh.positions.size();
        merged.positions.insert(merged.positions.end(), part.mesh.positions.begin(), part.mesh.positions.end());
        if (normals) merged.normals.insert(merged.normals.end(), part.mesh.normals.begin(), part.mesh.normals.end());
        for (const auto& f : part.mesh.faces) merged.faces.emplace_back(f[0] + base, f[1] + base, f[2] + base);
    }
    if (!normals) merged.normals.clear();
    detail::finishRead(merged, name);
    return merged;
}

}  // namespace likeness::mesh
