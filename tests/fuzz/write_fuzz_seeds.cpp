// write_fuzz_seeds FOLDER ASSETS: writes small valid seed files for the fuzz targets that the
// repository has no file for, one folder per target (FOLDER/<target>/): NRRD, MetaImage and INR
// volumes (raw and gzip-compressed), gzip streams for gzip_fuzz, a single DICOM slice, a
// project and a template (the generic head; the committed template is too big to fuzz quickly).
// tools/fuzz.sh runs it before fuzzing; the seeds are made here, not copied from data elsewhere.
#include <zlib.h>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "dicom_test_series.h"
#include "forensic/dowel_file.h"
#include "forensic/skin_landmarks.h"
#include "methods/template_head.h"
#include "project/project.h"
#include "project/project_file.h"
#include "spline/generic_head.h"

namespace fs = std::filesystem;

namespace {

void write(const fs::path& path, const std::string& bytes) {
    fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

// `bytes` as a gzip (or zlib) stream.
std::string compress(const std::string& bytes, bool gzip) {
    z_stream z{};
    if (deflateInit2(&z, Z_BEST_COMPRESSION, Z_DEFLATED, gzip ? 31 : 15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        throw std::runtime_error("deflateInit2");
    std::string out(deflateBound(&z, bytes.size()) + 32, '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    z.avail_in = static_cast<uInt>(bytes.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = static_cast<uInt>(out.size());
    if (deflate(&z, Z_FINISH) != Z_STREAM_END) throw std::runtime_error("deflate");
    out.resize(z.total_out);
    deflateEnd(&z);
    return out;
}

// 16-bit little-endian ramp of n voxels.
std::string int16Data(int n) {
    std::string s;
    for (int i = 0; i < n; ++i) {
        const auto v = static_cast<unsigned short>(static_cast<short>(i * 97 - 300));
        s += static_cast<char>(v & 0xff);
        s += static_cast<char>(v >> 8);
    }
    return s;
}

std::string inrHeader(const std::string& fields) {
    std::string h = "#INRIMAGE-4#{\n" + fields;
    h += std::string(256 - 4 - h.size(), '\n');
    return h + "##}\n";
}

// The little-endian count and skip gzip_fuzz reads before the stream.
std::string range(std::size_t count, std::size_t skip) {
    return {static_cast<char>(count & 0xff), static_cast<char>(count >> 8), static_cast<char>(skip & 0xff),
            static_cast<char>(skip >> 8)};
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: write_fuzz_seeds FOLDER ASSETS\n");
        return 2;
    }
    try {
        const fs::path root = argv[1];
        const fs::path assets = argv[2];
        const std::string data = int16Data(3 * 2 * 2);
        const std::string sep = "--data--\n";

        // NRRD: attached raw, gzip and ascii; detached with "data file: volume.raw" (fuzz_input.h).
        const std::string nrrd = "NRRD0004\n# seed\ntype: short\ndimension: 3\nspace: left-posterior-superior\n"
                                 "sizes: 3 2 2\nspace directions: (0.8,0,0) (0,0.9,0) (0,0,2.5)\n"
                                 "space origin: (1,2,3)\nendian: little\n";
        write(root / "nrrd/raw.nrrd", nrrd + "encoding: raw\n\n" + data);
        write(root / "nrrd/gzip.nrrd", nrrd + "encoding: gzip\n\n" + compress(data, true));
        write(root / "nrrd/ascii.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 1\nspacings: 1 1 2\n"
                                        "encoding: ascii\n\n1 2 3 4\n");
        write(root / "nrrd/slice.nrrd", "NRRD0004\ntype: int8\ndimension: 2\nsizes: 2 2\nencoding: raw\n\n\x01\x02\xff\x04");
        write(root / "nhdr/raw.nhdr", nrrd + "encoding: raw\ndata file: volume.raw\n\n" + sep + data);
        write(root / "nhdr/skip.nhdr", nrrd + "encoding: raw\nbyte skip: -1\ndata file: volume.raw\n\n" + sep + "xx" + data);
        write(root / "nhdr/gzip.nhdr", nrrd + "encoding: gzip\ndata file: volume.raw\n\n" + sep + compress(data, true));

        // MetaImage: .mha with LOCAL data (raw and compressed), .mhd naming volume.raw.
        const std::string meta = "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
                                 "TransformMatrix = 0 1 0 -1 0 0 0 0 1\nOffset = 1 2 3\n"
                                 "ElementSpacing = 0.8 0.9 2.5\nDimSize = 3 2 2\nElementType = MET_SHORT\n";
        write(root / "mha/raw.mha", meta + "CompressedData = False\nElementDataFile = LOCAL\n" + data);
        const std::string z = compress(data, false);
        write(root / "mha/zlib.mha", meta + "CompressedData = True\nCompressedDataSize = " + std::to_string(z.size()) +
                                         "\nElementDataFile = LOCAL\n" + z);
        write(root / "mhd/raw.mhd", meta + "ElementDataFile = volume.raw\n" + sep + data);
        write(root / "mhd/skip.mhd", meta + "HeaderSize = -1\nElementDataFile = volume.raw\n" + sep + "xxxx" + data);

        // INR: 16-bit and float, and the same compressed for .inr.gz.
        const std::string inr16 = inrHeader("XDIM=3\nYDIM=2\nZDIM=2\nVDIM=1\nTYPE=signed fixed\nPIXSIZE=16 bits\n"
                                            "SCALE=2**0\nCPU=decm\nVX=0.8\nVY=0.9\nVZ=2.5\nXO=1\nYO=2\nZO=3\n") + data;
        const std::string inrf = inrHeader("XDIM=2\nYDIM=1\nZDIM=1\nVDIM=1\nTYPE=float\nPIXSIZE=32 bits\nCPU=decm\n"
                                           "VX=1\nVY=1\nVZ=1\n#GEOMETRY=CARTESIAN\n") + std::string("\0\0\x80\x3f\0\0\0\x40", 8);
        write(root / "inr/int16.inr", inr16);
        write(root / "inr/float.inr", inrf);
        write(root / "inrgz/int16.inr.gz", compress(inr16, true));
        write(root / "inrgz/float.inr.gz", compress(inrf, true));

        // gzip_fuzz: count and skip, then a gzip or zlib stream.
        const std::string text = "a few decompressed bytes of a seed stream, repeated: abcabcabcabcabcabc";
        write(root / "gzip/all.gz", range(text.size(), 0) + compress(text, true));
        write(root / "gzip/part.zlib", range(10, 5) + compress(text, false));
        write(root / "gzip/short.gz", range(text.size() + 1, 0) + compress(text, true));

        // DICOM: one slice of a small synthetic CT series.
        {
            const fs::path series = root / "dicom-series";
            fs::remove_all(series);
            fs::create_directories(series);
            likeness::testing::DicomTestSeries s;
            s.dims = likeness::Vec3i(8, 8, 1);
            s.shuffleSeed = 0;
            s.hu = likeness::testing::headPhantom();
            likeness::testing::writeDicomTestSeries(series.string(), s);
            fs::create_directories(root / "dicom");
            for (const auto& entry : fs::directory_iterator(series))
                fs::copy_file(entry.path(), root / "dicom" / (entry.path().filename().string() + ".dcm"),
                              fs::copy_options::overwrite_existing);
            fs::remove_all(series);
        }

        // Project: the defaults, and the sample case's dowels.
        {
            likeness::project::Project p;
            write(root / "project/empty.likeness.json", likeness::project::projectText(p, root.string()));
            p.dowels = likeness::forensic::readDowelFile((assets / "cases/cgal-skull/dowels.json").string()).dowels;
            write(root / "project/dowels.likeness.json", likeness::project::projectText(p, root.string()));
        }

        // Template: the generic head, every skin landmark on it.
        {
            likeness::methods::TemplateHead t;
            t.surface = likeness::spline::makeGenericHead();
            t.sourceMesh = "head.ply";
            const auto& names = likeness::forensic::skinLandmarkCatalogue();
            for (std::size_t k = 0; k < names.size(); ++k) {
                const likeness::Vec2 uv(0.3 + 0.4 * double(k) / double(names.size()),
                                        0.35 + 0.3 * double(k) / double(names.size()));
                t.landmarks.push_back({names[k], uv, t.surface.evaluate(uv.x(), uv.y()).position, 0.0});
            }
            fs::create_directories(root / "template");
            likeness::methods::writeTemplate((root / "template/generic-head.json").string(), t);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "write_fuzz_seeds: %s\n", e.what());
        return 1;
    }
    return 0;
}
