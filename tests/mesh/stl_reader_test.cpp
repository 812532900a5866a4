#include <catch2/catch.hpp>

#include <cstring>
#include <sstream>

#include "core/error.h"
#include "mesh/stl_reader.h"
#include "mesh/stl_writer.h"
#include "test_meshes.h"

using namespace likeness;
using namespace likeness::mesh;

TEST_CASE("STL ASCII: facets welded into an indexed mesh", "[mesh][stl]") {
    std::istringstream in(
        "solid two\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
        "  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n   vertex 1 0 0\n   vertex 1 1 0\n"
        "   vertex 0 1 0\n  endloop\n endfacet\nendsolid two\n");
    const TriangleMesh m = readStl(in, "two.stl");
    CHECK(m.faceCount() == 2);
    CHECK(m.vertexCount() == 4);
}

TEST_CASE("STL binary: detected by size even when the header starts with 'solid'", "[mesh][stl]") {
    const TriangleMesh sphere = test::icosphere(1, 10.0);
    std::ostringstream out;
    writeStl(out, sphere);
    std::string bytes = out.str();
    CHECK(bytes.size() == 84 + 50 * sphere.faceCount());
    std::memcpy(bytes.data(), "solid trap", 10);
    std::istringstream in(bytes);
    const TriangleMesh m = readStl(in, "sphere.stl");
    CHECK(m.faceCount() == sphere.faceCount());
    CHECK(m.vertexCount() == sphere.vertexCount());
    std::istringstream cut(bytes.substr(0, bytes.size() - 7));
    CHECK_THROWS_WITH(readStl(cut, "cut.stl"), Catch::Contains("cut.stl") && Catch::Contains("does not match"));
}
