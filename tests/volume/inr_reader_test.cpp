#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

#include "core/error.h"
#include "mesh/mesh_topology.h"
#include "test_volumes.h"
#include "volume/extract_isosurface.h"
#include "volume/inr_reader.h"

using namespace likeness;
using namespace likeness::volume;
using Catch::Matchers::Contains;
using likeness::testing::inrHeader;
using likeness::testing::ScratchDir;

TEST_CASE("Inrimage volumes of each type and byte order", "[volume][inr]") {
    const ScratchDir dir("inr");
    SECTION("float, little-endian") {
        const float f[4] = {0.5f, 1.5f, 2.5f, 3.5f};
        const std::string path =
            dir.write("f.inr", inrHeader("XDIM=2\nYDIM=2\nZDIM=1\nVDIM=1\nTYPE=float\nPIXSIZE=32 bits\nCPU=decm\n"
                                         "VX=3.94305\nVY=3.94305\nVZ=3.65079\n#GEOMETRY=CARTESIAN\n") +
                                   std::string(reinterpret_cast<const char*>(f), 16));
        const Volume v = readInr(path);
        REQUIRE(v.dims() == Vec3i(2, 2, 1));
        CHECK(v.spacing() == Vec3(3.94305, 3.94305, 3.65079));
        CHECK(v.at(1, 1, 0) == 3.5f);
    }
    SECTION("signed 16-bit, big-endian (sun), with origin") {
        const std::string path = dir.write(
            "s.inr", inrHeader("XDIM=3\nYDIM=1\nZDIM=1\nVDIM=1\nTYPE=signed fixed\nPIXSIZE=16 bits\nSCALE=2**0\n"
                               "CPU=sun\nVX=1\nVY=1\nVZ=1\nXO=-5\nYO=6\nZO=7\n") +
                         likeness::testing::int16Bytes({-1024, 3, 300}, true));
        const Volume v = readInr(path);
        CHECK(v.at(0, 0, 0) == -1024.0f);
        CHECK(v.at(2, 0, 0) == 300.0f);
        CHECK(v.origin() == Vec3(-5, 6, 7));
    }
    SECTION("unsigned 8-bit without CPU") {
        const Volume v = readInr(dir.write(
            "u.inr", inrHeader("XDIM=2\nYDIM=1\nZDIM=1\nTYPE=unsigned fixed\nPIXSIZE=8 bits\n") + "\x07\xff"));
        CHECK(v.at(1, 0, 0) == 255.0f);
    }
}

TEST_CASE("Inrimage errors name the file and the problem", "[volume][inr]") {
    const ScratchDir dir("inr_errors");
    auto fails = [&](const std::string& name, const std::string& bytes, const std::string& what) {
        INFO(name);
        CHECK_THROWS_WITH(readInr(dir.write(name, bytes)), Contains(name) && Contains(what));
    };
    const std::string dims = "XDIM=2\nYDIM=2\nZDIM=2\n";
    fails("magic.inr", "#INRIMAGE-5#{\n", "not an Inrimage");
    fails("open.inr", "#INRIMAGE-4#{\nXDIM=2\n", "'##}'");
    fails("type.inr", inrHeader(dims + "TYPE=packed\nPIXSIZE=1 bits\n"), "unsupported TYPE 'packed'");
    fails("bits.inr", inrHeader(dims + "TYPE=float\nPIXSIZE=16 bits\nCPU=pc\n"), "PIXSIZE 16");
    fails("vdim.inr", inrHeader(dims + "VDIM=3\nTYPE=float\nPIXSIZE=32 bits\nCPU=pc\n"), "VDIM");
    fails("cpu.inr", inrHeader(dims + "TYPE=float\nPIXSIZE=32 bits\nCPU=vax\n"), "unknown CPU");
    fails("short.inr", inrHeader(dims + "TYPE=float\nPIXSIZE=32 bits\nCPU=pc\n") + std::string(31, '\0'), "truncated");
    fails("nodim.inr", inrHeader("XDIM=2\nYDIM=2\nTYPE=float\nPIXSIZE=32 bits\nCPU=pc\n"), "'ZDIM'");
}

TEST_CASE("CGAL's skull_2.9.inr (LIKENESS_CGAL_SKULL, prepared by tools/setup.sh)", "[volume][inr][data]") {
    const char* env = std::getenv("LIKENESS_CGAL_SKULL");  // Debian libcgal-demo; not in the repo
    const std::string path = env ? env : "";
    if (path.empty() || !std::filesystem::exists(path)) {
        WARN("LIKENESS_CGAL_SKULL not set or missing: skipping the CGAL skull");
        SUCCEED("skipped");  // a skip, not a test without assertions
        return;
    }
    const Volume v = readInr(path);
    CHECK(v.dims() == Vec3i(64, 64, 64));
    CHECK((v.spacing() - Vec3(3.94305, 3.94305, 3.65079)).norm() < 1e-9);
    const mesh::TriangleMesh m = extractIsosurface(v, {2.9});  // the level CGAL's meshing examples use
    const mesh::AxisBox box = m.bounds();
    INFO(m.faceCount() << " faces, box " << box.size().transpose() << " mm");
    // Measured: 114816 faces, box 151.0 x 200.2 x 215.9 mm.
    CHECK(m.faceCount() > 100000);
    CHECK((box.size() - Vec3(151.0, 200.2, 215.9)).cwiseAbs().maxCoeff() < 1.0);
    const mesh::EdgeCounts e = mesh::countEdges(m);
    CHECK(e.nonManifoldEdges == 0);
    CHECK(e.inconsistentEdges == 0);
}
