#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <fstream>
#include <functional>
#include <iterator>

#include "core/error.h"
#include "dicom_test_series.h"
#include "test_volumes.h"
#include "volume/dicom_series_reader.h"
#include "volume/read_volume.h"

using namespace likeness;
using namespace likeness::volume;
using Catch::Matchers::Contains;
using likeness::testing::DicomTestSeries;
using likeness::testing::ScratchDir;

namespace {

// Largest |voxel value - phantom HU at the voxel's world point| over the whole volume.
double largestHuError(const Volume& v, const DicomTestSeries& s) {
    double worst = 0.0;
    for (int k = 0; k < v.nz(); ++k)
        for (int j = 0; j < v.ny(); ++j)
            for (int i = 0; i < v.nx(); ++i)
                worst = std::max(worst, std::abs(v.at(i, j, k) - s.hu(v.indexToWorld(Vec3(i, j, k)))));
    return worst;
}

// The bytes of a file, patched by `edit`, written back.
void patchFile(const std::string& file, const std::function<void(std::string&)>& edit) {
    std::ifstream in(file, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    edit(bytes);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

// Where the value of the first little-endian element `tag` (4 bytes) starts, explicit or implicit VR.
std::size_t valueOffset(const std::string& bytes, const std::string& tag) {
    const std::size_t at = bytes.find(tag, 132);
    REQUIRE(at != std::string::npos);
    const bool explicitVr = std::isupper(static_cast<unsigned char>(bytes[at + 4])) != 0;
    if (!explicitVr) return at + 8;
    return bytes[at + 4] == 'O' ? at + 12 : at + 8;
}

const std::string kPixelDataTag("\xe0\x7f\x10\x00", 4);

}  // namespace

TEST_CASE("a shuffled DICOM CT series reads in slice order with its spacing and HU", "[volume][dicom]") {
    const ScratchDir dir("dicom_axial");
    DicomTestSeries s;
    s.hu = likeness::testing::headPhantom(Vec3(1.0, -2.0, 0.5));
    likeness::testing::writeDicomTestSeries(dir.path.string(), s);

    const Volume v = readDicomSeries(dir.path.string());
    CHECK(v.dims() == s.dims);
    CHECK((v.spacing() - s.spacing).norm() < 1e-6);
    CHECK((v.origin() - s.origin).norm() < 1e-6);
    CHECK((v.direction() - Mat3::Identity()).norm() < 1e-9);
    CHECK(v.hounsfield());
    CHECK(largestHuError(v, s) == 0.0);  // every voxel: ordering, geometry and rescale all right
    CHECK(v.at(32, 32, 0) == -1000.0f);
    CHECK(v.sample(Vec3(1.0, -2.0, 0.5)) == Approx(1000.0));

    // One file stands for its folder; readVolume sends folders and DICOM files here.
    const Volume byFile = readVolume(dir.file("IM0003"));
    CHECK(byFile.voxels() == v.voxels());
    CHECK(readVolume(dir.path.string()).voxels() == v.voxels());
}

TEST_CASE("an oblique, descending DICOM series keeps its orientation", "[volume][dicom]") {
    const ScratchDir dir("dicom_oblique");
    DicomTestSeries s;
    s.dims = Vec3i(40, 36, 12);
    s.slope = 1.0;
    s.intercept = -1024.0;
    const Mat3 rotation = (Eigen::AngleAxisd(0.5, Vec3(1, 2, 3).normalized())).toRotationMatrix();
    s.direction = rotation;
    s.origin = Vec3(5.0, -3.0, 20.0);
    s.hu = [](const Vec3& p) { return std::round(10.0 * p.x() - 4.0 * p.y() + 7.0 * p.z()); };
    // Slice k written at position origin' - k d n (against the normal n = r x c): the reader must
    // reverse them and end up with the unreversed grid.
    DicomTestSeries reversed = s;
    reversed.origin = s.origin + (s.dims.z() - 1) * s.spacing.z() * rotation.col(2);
    reversed.direction.col(2) = -rotation.col(2);
    likeness::testing::writeDicomTestSeries(dir.path.string(), reversed);

    const Volume v = readDicomSeries(dir.path.string());
    CHECK(v.dims() == s.dims);
    CHECK((v.spacing() - s.spacing).norm() < 1e-6);
    CHECK((v.origin() - s.origin).norm() < 1e-4);
    CHECK((v.direction() - rotation).norm() < 1e-5);
    CHECK(largestHuError(v, s) <= 1.0);  // geometry holds in the patient frame, rounding aside
}

TEST_CASE("several series in one folder: the one with the most slices is read", "[volume][dicom]") {
    const ScratchDir dir("dicom_two_series");
    DicomTestSeries big, scout;
    big.hu = likeness::testing::headPhantom();
    big.dims = Vec3i(32, 32, 10);
    likeness::testing::writeDicomTestSeries(dir.path.string(), big);
    const ScratchDir other("dicom_scout");
    scout.dims = Vec3i(16, 16, 3);
    scout.seriesUid = "1.2.826.0.1.3680043.2.1125.77.2";
    scout.hu = [](const Vec3&) { return 500.0; };
    likeness::testing::writeDicomTestSeries(other.path.string(), scout);
    for (int f = 0; f < 3; ++f) {
        const std::string name = "IM000" + std::to_string(f);
        std::filesystem::copy_file(other.file(name), dir.file("scout_" + name));
    }
    dir.write("notes.txt", "not a DICOM file");
    const Volume v = readDicomSeries(dir.path.string());
    CHECK(v.dims() == big.dims);
}

TEST_CASE("DICOM series errors name the folder and the problem", "[volume][dicom]") {
    const ScratchDir dir("dicom_errors");
    const std::string root = dir.path.string();
    CHECK_THROWS_WITH(readDicomSeries(root + "/missing"), Contains("missing") && Contains("no such DICOM folder"));
    std::filesystem::create_directories(root + "/empty");
    CHECK_THROWS_WITH(readDicomSeries(root + "/empty"), Contains("empty") && Contains("empty folder"));

    std::filesystem::create_directories(root + "/text");
    dir.write("text/a.txt", "hello");
    dir.write("text/b.dcm", std::string(200, 'x'));
    CHECK_THROWS_WITH(readDicomSeries(root + "/text"), Contains("text") && Contains("no DICOM image files"));

    DicomTestSeries s;
    s.dims = Vec3i(16, 16, 6);
    s.hu = likeness::testing::headPhantom();
    std::filesystem::create_directories(root + "/gap");
    likeness::testing::writeDicomTestSeries(root + "/gap", s, {3});
    CHECK_THROWS_WITH(readDicomSeries(root + "/gap"), Contains("gap") && Contains("non-uniform slice spacing"));

    std::filesystem::create_directories(root + "/mixed");
    likeness::testing::writeDicomTestSeries(root + "/mixed", s, {5});
    DicomTestSeries small = s;
    small.dims = Vec3i(8, 8, 6);
    small.shuffleSeed = 0;
    const ScratchDir other("dicom_small");
    likeness::testing::writeDicomTestSeries(other.path.string(), small, {0, 1, 2, 3, 4});
    std::filesystem::copy_file(other.file("IM0005"), root + "/mixed/small");
    CHECK_THROWS_WITH(readDicomSeries(root + "/mixed"), Contains("mixed") && Contains("mixed slice sizes"));

    std::filesystem::create_directories(root + "/nopixels");
    likeness::testing::writeDicomTestSeries(root + "/nopixels", s, {5});
    likeness::testing::writeDicomWithoutPixels(root + "/nopixels/empty.dcm", s);
    CHECK_THROWS_WITH(readDicomSeries(root + "/nopixels"), Contains("empty.dcm") && Contains("no pixel data"));

    std::filesystem::create_directories(root + "/twice");
    likeness::testing::writeDicomTestSeries(root + "/twice", s);
    std::filesystem::copy_file(root + "/twice/IM0000", root + "/twice/copy");
    CHECK_THROWS_WITH(readDicomSeries(root + "/twice"), Contains("two slices at one position"));
}

TEST_CASE("a DICOM slice whose pixel data length lies or is cut short is refused before it is allocated",
          "[volume][dicom][limits]") {
    const ScratchDir dir("dicom_lying");
    DicomTestSeries s;
    s.dims = Vec3i(8, 8, 3);
    s.shuffleSeed = 0;
    s.hu = likeness::testing::headPhantom();
    const std::string root = dir.path.string();
    const likeness::testing::AddressSpaceLimit cap(std::size_t(512) << 20);

    std::filesystem::create_directories(root + "/lying");
    likeness::testing::writeDicomTestSeries(root + "/lying", s);
    patchFile(root + "/lying/IM0001", [](std::string& b) {
        const std::size_t length = valueOffset(b, kPixelDataTag) - 4;
        b.replace(length, 4, std::string("\xf0\xff\xff\xff", 4));
    });
    CHECK_THROWS_WITH(readDicomSeries(root + "/lying"),
                      Contains("IM0001") && Contains("Pixel Data declares 4294967280 bytes"));

    std::filesystem::create_directories(root + "/cut");
    likeness::testing::writeDicomTestSeries(root + "/cut", s);
    patchFile(root + "/cut/IM0002", [](std::string& b) { b.resize(b.size() - 100); });
    CHECK_THROWS_WITH(readDicomSeries(root + "/cut"), Contains("IM0002") && Contains("(100 missing)"));

    std::filesystem::create_directories(root + "/small");
    likeness::testing::writeDicomTestSeries(root + "/small", s);
    patchFile(root + "/small/IM0000", [](std::string& b) {  // Pixel Data shorter than Rows x Columns
        const std::size_t value = valueOffset(b, kPixelDataTag);
        b.replace(value - 4, 4, std::string("\x40\x00\x00\x00", 4));
        b.resize(value + 64);
    });
    CHECK_THROWS_WITH(readDicomSeries(root + "/small"), Contains("IM0000") && Contains("(64 missing)"));
}

TEST_CASE("a DICOM file with broken meta information or an element past its end is left out, not given to GDCM",
          "[volume][dicom][broken]") {
    // Found by dicom_fuzz: GDCM asserts (aborts the process) on these files' group 0002: an element
    // length past the end of the file, an unknown VR ("UJ"), a group length with VR OF, not UL; and a
    // data set element declaring 3.4 GB, which GDCM allocated before reading; and a file without the
    // preamble whose first element (explicit VR OW) declares more bytes than the file holds; and a
    // preamble followed by group 0102, not 0002, on which GDCM guessed big-endian and allocated 3.4 GB;
    // a file without the preamble on which GDCM asserted in FileMetaInformation::ReadCompat; and a meta
    // group whose group length runs past the end of the file, or that ends with the file (GDCM asserted in
    // ReadExplicitDataElement); an element after the pixel data declaring 3.5 GB; and one declaring 2.5 GB
    // inside a sequence.
    for (const char* name : {"dicom_meta_past_end.dcm", "dicom_meta_unknown_vr.dcm", "dicom_meta_wrong_vr.dcm",
                             "dicom_element_past_end.dcm", "dicom_no_preamble_past_end.dcm",
                             "dicom_preamble_without_meta.dcm", "dicom_no_preamble_implicit.dcm",
                             "dicom_meta_group_length.dcm", "dicom_meta_to_end.dcm",
                             "dicom_element_after_pixels.dcm", "dicom_element_in_sequence.dcm"}) {
        INFO(name);
        const ScratchDir dir("dicom_meta");
        std::ifstream in(std::string(LIKENESS_SOURCE_DIR) + "/tests/data/volume/broken/" + name, std::ios::binary);
        REQUIRE(in);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string file = dir.write("slice.dcm", bytes);
        CHECK_THROWS_WITH(readVolume(file), Contains(dir.path.string()) && Contains("no DICOM image files"));
    }
}

TEST_CASE("a DICOM series of 65535 x 65535 slices is refused as implausibly large", "[volume][dicom][limits]") {
    const ScratchDir dir("dicom_huge");
    DicomTestSeries s;
    s.dims = Vec3i(8, 8, 2);
    s.hu = likeness::testing::headPhantom();
    likeness::testing::writeDicomTestSeries(dir.path.string(), s);
    for (const char* name : {"IM0000", "IM0001"})
        patchFile(dir.file(name), [](std::string& b) {
            for (const char* tag : {"\x28\x00\x10\x00", "\x28\x00\x11\x00"})  // Rows, Columns
                b.replace(valueOffset(b, std::string(tag, 4)), 2, "\xff\xff");
        });
    const likeness::testing::AddressSpaceLimit cap(std::size_t(512) << 20);
    CHECK_THROWS_WITH(readDicomSeries(dir.path.string()), Contains("implausibly large"));
}
