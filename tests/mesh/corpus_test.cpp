#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "mesh/mesh_reader.h"

using namespace likeness;
using namespace likeness::mesh;
namespace fs = std::filesystem;

// Debian's assimp-testmodels (/usr/share/assimp/models, or $LIKENESS_ASSIMP_MODELS): 100 PLY, STL, OBJ, OFF,
// glTF and GLB files from many exporters, some broken on purpose. CTest runs this suite only where the
// package is installed (tests/mesh/CMakeLists.txt) and otherwise names it as left out.
namespace {

fs::path corpusRoot() {
    const char* env = std::getenv("LIKENESS_ASSIMP_MODELS");
    return env && *env ? fs::path(env) : fs::path("/usr/share/assimp/models");
}

std::vector<fs::path> meshFiles(const fs::path& root) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        std::string ext = entry.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
        if (entry.is_regular_file() &&
            (ext == ".ply" || ext == ".stl" || ext == ".obj" || ext == ".off" || ext == ".gltf" || ext == ".glb"))
            files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// The area of the first face of an OBJ whose faces are planar polygons, from half the Newell vector's
// length: a route independent of any triangulation.
double objFirstPolygonArea(const fs::path& file) {
    std::ifstream in(file);
    std::vector<Vec3> v;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream s(line);
        std::string key;
        s >> key;
        if (key == "v") {
            Vec3 p;
            s >> p.x() >> p.y() >> p.z();
            v.push_back(p);
        } else if (key == "f") {
            std::vector<Vec3> corners;
            for (std::string c; s >> c;) corners.push_back(v[std::stoi(c) - 1]);
            Vec3 n = Vec3::Zero();
            for (std::size_t k = 0; k < corners.size(); ++k) n += corners[k].cross(corners[(k + 1) % corners.size()]);
            return n.norm() / 2.0;
        }
    }
    return 0.0;
}

}  // namespace

TEST_CASE("assimp-testmodels: every mesh file is read or refused with a message naming it", "[corpus]") {
    const fs::path root = corpusRoot();
    REQUIRE(fs::is_directory(root));
    const std::vector<fs::path> files = meshFiles(root);
    CHECK(files.size() >= 100);
    std::map<std::string, TriangleMesh> read;
    std::map<std::string, std::string> refused;
    for (const fs::path& file : files) {
        const std::string key = fs::relative(file, root).generic_string();
        INFO(key);
        try {
            read[key] = readMesh(file.string());
        } catch (const Error& e) {
            CHECK(std::string(e.what()).find(file.string()) != std::string::npos);
            refused[key] = e.what();
        }
    }
    std::string summary;
    for (const auto& [key, why] : refused) summary += "\n  " + why;
    WARN(read.size() << " of " << files.size() << " files read; refused:" << summary);

    // A concave 66-corner polygon (it touches itself at two corners): its own area, not the fan's 13 times that.
    REQUIRE(read.count("OBJ/concave_polygon.obj"));
    const double polygon = objFirstPolygonArea(root / "OBJ/concave_polygon.obj");
    CHECK(polygon == Approx(0.2455).epsilon(1e-3));
    CHECK(read["OBJ/concave_polygon.obj"].area() == Approx(polygon).epsilon(1e-9));

    // Blender 2.47's header line without 'comment'.
    REQUIRE(read.count("PLY/Wuson.ply"));
    CHECK(read["PLY/Wuson.ply"].faceCount() == 3732);

    // The same unit square as TRIANGLES (_06, _13), TRIANGLE_STRIP (_04, _11) and TRIANGLE_FAN (_05, _12).
    const std::string modes = "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_";
    REQUIRE(read.count(modes + "06.gltf"));
    const TriangleMesh& list = read[modes + "06.gltf"];
    const auto normal = [](const TriangleMesh& m) {
        Vec3 n = Vec3::Zero();
        for (const auto& f : m.faces)
            n += (m.positions[f[1]] - m.positions[f[0]]).cross(m.positions[f[2]] - m.positions[f[0]]);
        return n;
    };
    for (const char* k : {"04", "05", "11", "12", "13"}) {
        INFO(modes + k);
        REQUIRE(read.count(modes + k + ".gltf"));
        const TriangleMesh& m = read[modes + k + ".gltf"];
        CHECK(m.faceCount() == 2);
        CHECK(m.area() == Approx(list.area()));
        CHECK(normal(m).isApprox(normal(list)));  // same side up: the strip's winding alternates as it should
    }
    for (const char* k : {"00", "01", "02", "03", "07", "08", "09", "10"}) {  // points and lines only
        INFO(modes + k);
        REQUIRE(refused.count(modes + k + ".gltf"));
        CHECK_THAT(refused[modes + k + ".gltf"], Catch::Contains("only point and line primitives"));
    }

    for (const char* k : {"glTF/TwoBoxes/TwoBoxes.gltf", "glTF/CesiumMilkTruck/CesiumMilkTruck.gltf",
                          "glTF/BoxTextured-glTF-Binary/BoxTextured.glb"}) {
        INFO(k);
        REQUIRE(refused.count(k));
        CHECK_THAT(refused[k], Catch::Contains("glTF 1.0 is not supported; convert to glTF 2.0"));
    }
    REQUIRE(refused.count("glTF2/draco/2CylinderEngine.gltf"));
    CHECK_THAT(refused["glTF2/draco/2CylinderEngine.gltf"], Catch::Contains("Draco-compressed meshes"));
}
