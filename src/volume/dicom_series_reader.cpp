// DICOM PS3.3 C.7.6.2 (Image Plane module): Image Position (Patient) is the centre of the first
// transmitted pixel, Image Orientation (Patient) the direction cosines of the first row (r, along
// which the column index i grows) and of the first column (c, along which the row index j grows);
// Pixel Spacing is "distance between rows \ distance between columns". Slices are ordered by
// s = IPP . n with n = r x c, and voxel (i, j, k) sits at IPP_0 + i dx r + j dy c + k d, d the mean
// step between consecutive positions. A step with a component across n (gantry tilt) is kept as a
// non-orthogonal third direction rather than resampled. PS3.3 C.11.1.1.2: value = slope x stored +
// intercept (Hounsfield units for CT).

#include "volume/dicom_series_reader.h"

#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmReader.h>
#include <gdcmScanner.h>
#include <gdcmTrace.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/log.h"
#include "volume/dicom_file_check.h"
#include "volume/header_fields.h"
#include "volume/volume_limits.h"

namespace likeness::volume {
namespace {

namespace fs = std::filesystem;

const gdcm::Tag kModality(0x0008, 0x0060);
const gdcm::Tag kSeriesUid(0x0020, 0x000e);
const gdcm::Tag kPosition(0x0020, 0x0032);
const gdcm::Tag kOrientation(0x0020, 0x0037);
const gdcm::Tag kSamplesPerPixel(0x0028, 0x0002);
const gdcm::Tag kFrames(0x0028, 0x0008);
const gdcm::Tag kRows(0x0028, 0x0010);
const gdcm::Tag kColumns(0x0028, 0x0011);
const gdcm::Tag kBitsAllocated(0x0028, 0x0100);
const gdcm::Tag kPixelSpacing(0x0028, 0x0030);
const gdcm::Tag kIntercept(0x0028, 0x1052);
const gdcm::Tag kSlope(0x0028, 0x1053);
const gdcm::Tag kPixelData(0x7fe0, 0x0010);

struct Slice {
    std::string file;
    Vec3 position;
    double along = 0.0;  // position . slice normal, mm
    double slope = 1.0, intercept = 0.0;
    std::size_t pixelBytes = 0;  // Rows x Columns x Bits Allocated / 8
};

std::string value(const gdcm::Scanner& scanner, const std::string& file, const gdcm::Tag& tag) {
    const char* v = scanner.GetValue(file.c_str(), tag);
    return v ? detail::trim(v) : std::string();
}

// "a\b\c" -> numbers; throws naming the file and the field.
std::vector<double> numbers(const std::string& text, std::size_t count, const std::string& file,
                            const std::string& field) {
    std::string spaced = text;
    std::replace(spaced.begin(), spaced.end(), '\\', ' ');
    return detail::parseNumbers(spaced, count, file, field);
}

double optionalNumber(const std::string& text, double fallback, const std::string& file, const std::string& field) {
    return text.empty() ? fallback : detail::parseNumber(text, file, field);
}

bool axisAligned(const Mat3& direction) {
    for (int c = 0; c < 3; ++c)
        if (direction.col(c).cwiseAbs().maxCoeff() < 1.0 - 1e-6) return false;
    return true;
}

std::uint32_t littleOrBig(const unsigned char* b, int bytes, bool big) {
    std::uint32_t v = 0;
    for (int q = 0; q < bytes; ++q) v |= static_cast<std::uint32_t>(b[big ? bytes - 1 - q : q]) << (8 * q);
    return v;
}

// Refuses a slice whose Pixel Data element declares more bytes than the file holds after it, or (for
// native, uncompressed encodings) fewer than the `needed` bytes of Rows x Columns x Bits Allocated, before
// GDCM allocates the element. GDCM parses the header and skips the element's value; its tag and length
// (the 8 or 12 bytes before the value) are read here.
void checkPixelDataLength(const std::string& file, std::size_t needed) {
    gdcm::Reader reader;
    reader.SetFileName(file.c_str());
    if (!reader.ReadUpToTag(kPixelData, {kPixelData})) throwFileError(file, "unreadable DICOM header");
    const gdcm::TransferSyntax& ts = reader.GetFile().GetHeader().GetDataSetTransferSyntax();
    const std::size_t value = reader.GetStreamCurrentPosition();  // just after the element's header
    const std::size_t headerBytes = ts.IsExplicit() ? 12 : 8;     // OB/OW: tag, VR, 2 reserved, 4-byte length
    std::error_code ec;
    const auto size = static_cast<std::size_t>(fs::file_size(file, ec));
    if (ec || value < headerBytes || value > size) return;  // no pixel data: GDCM's reader reports it
    unsigned char head[12] = {};
    std::ifstream in(file, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(value - headerBytes));
    in.read(reinterpret_cast<char*>(head), static_cast<std::streamsize>(headerBytes));
    const bool big = ts.GetSwapCode() == gdcm::SwapCode::BigEndian;
    if (!in || littleOrBig(head, 2, big) != 0x7fe0 || littleOrBig(head + 2, 2, big) != 0x0010) return;
    const std::uint32_t length = littleOrBig(head + headerBytes - 4, 4, big);
    if (length == 0xffffffffu) return;  // encapsulated (compressed) fragments: GDCM checks each
    const std::size_t present = size - value;
    if (length > present)
        throwFileError(file, "truncated pixel data: Pixel Data declares " + std::to_string(length) +
                                 " bytes, the file holds " + std::to_string(present) + " (" +
                                 std::to_string(length - present) + " missing)");
    if (!ts.IsEncapsulated() && length < needed)
        throwFileError(file, "truncated pixel data: Rows x Columns x Bits Allocated need " + std::to_string(needed) +
                                 " bytes, Pixel Data holds " + std::to_string(length) + " (" +
                                 std::to_string(needed - length) + " missing)");
}

// Stored pixels of one slice, rescaled into `out` (columns x rows floats).
void readPixels(const Slice& slice, int columns, int rows, float* out) {
    checkPixelDataLength(slice.file, slice.pixelBytes);
    gdcm::ImageReader reader;
    reader.SetFileName(slice.file.c_str());
    if (!reader.Read()) {
        if (!reader.GetFile().GetDataSet().FindDataElement(kPixelData))
            throwFileError(slice.file, "no pixel data (7FE0,0010)");
        throwFileError(slice.file, "unreadable pixel data");
    }
    const gdcm::Image& image = reader.GetImage();
    if (image.GetColumns() != static_cast<unsigned>(columns) || image.GetRows() != static_cast<unsigned>(rows))
        throwFileError(slice.file, "pixel data size differs from the Rows/Columns of the series");
    if (image.GetPixelFormat().GetSamplesPerPixel() != 1) throwFileError(slice.file, "colour images are not CT");
    const std::size_t n = static_cast<std::size_t>(columns) * rows;
    std::vector<char> buffer(image.GetBufferLength());
    if (!image.GetBuffer(buffer.data())) throwFileError(slice.file, "unreadable pixel data");
    const auto convert = [&](auto typeTag) {
        using T = decltype(typeTag);
        if (buffer.size() < n * sizeof(T)) throwFileError(slice.file, "truncated pixel data");
        for (std::size_t q = 0; q < n; ++q) {
            T stored;
            std::memcpy(&stored, buffer.data() + q * sizeof(T), sizeof(T));
            out[q] = static_cast<float>(slice.slope * static_cast<double>(stored) + slice.intercept);
        }
    };
    switch (image.GetPixelFormat().GetScalarType()) {
        case gdcm::PixelFormat::UINT8:
            convert(std::uint8_t{});
            break;
        case gdcm::PixelFormat::INT8:
            convert(std::int8_t{});
            break;
        case gdcm::PixelFormat::UINT16:
            convert(std::uint16_t{});
            break;
        case gdcm::PixelFormat::INT16:
            convert(std::int16_t{});
            break;
        case gdcm::PixelFormat::UINT32:
            convert(std::uint32_t{});
            break;
        case gdcm::PixelFormat::INT32:
            convert(std::int32_t{});
            break;
        case gdcm::PixelFormat::FLOAT32:
            convert(float{});
            break;
        case gdcm::PixelFormat::FLOAT64:
            convert(double{});
            break;
        default:
            throwFileError(slice.file,
                           std::string("unsupported pixel format ") + image.GetPixelFormat().GetScalarTypeAsString());
    }
}

}  // namespace

Volume readDicomSeries(const std::string& path, const DicomSeriesOptions& options) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throwFileError(path, "no such DICOM folder or file");
    const fs::path folder = fs::is_directory(path, ec) ? fs::path(path) : fs::path(path).parent_path();
    const std::string where = folder.empty() ? std::string(".") : folder.string();
    std::vector<std::string> files;
    for (const fs::directory_entry& e : fs::directory_iterator(where, ec))
        if (e.is_regular_file(ec)) files.push_back(e.path().string());
    if (ec) throwFileError(where, "cannot list the folder: " + ec.message());
    if (files.empty()) throwFileError(where, "empty folder (expected DICOM slice files)");
    // Files whose meta information is broken are left out (like other files that are no DICOM image).
    const std::size_t listed = files.size();
    std::size_t notPart10 = 0;
    std::erase_if(files, [&](const std::string& f) {
        const std::string why = detail::brokenDicomFile(f);
        if (why == detail::kNotPart10)
            ++notPart10;
        else if (!why.empty())
            logWarning(f + ": not read as DICOM: " + why);
        return !why.empty();
    });
    if (notPart10 > 0 && !files.empty())
        logWarning(where + ": " + std::to_string(notPart10) + " of its files are not DICOM Part 10 files (no \"DICM\" "
                   "at byte 128) and were not read");
    if (files.empty())
        throwFileError(where, "no DICOM image files among its " + std::to_string(listed) + " files");
    std::sort(files.begin(), files.end());

    gdcm::Trace::WarningOff();  // GDCM's own stderr chatter; our errors name the problem
    gdcm::Scanner scanner;
    for (const gdcm::Tag& t : {kModality, kSeriesUid, kPosition, kOrientation, kSamplesPerPixel, kFrames, kRows,
                               kColumns, kBitsAllocated, kPixelSpacing, kIntercept, kSlope})
        scanner.AddTag(t);
    scanner.Scan(files);

    // Image files (those with rows and columns), grouped by series.
    std::map<std::string, std::vector<std::string>> series;
    for (const std::string& f : files)
        if (scanner.IsKey(f.c_str()) && !value(scanner, f, kRows).empty())
            series[value(scanner, f, kSeriesUid)].push_back(f);
    if (series.empty())
        throwFileError(where, "no DICOM image files among its " + std::to_string(files.size()) + " files");
    auto chosen = series.begin();
    for (auto it = series.begin(); it != series.end(); ++it)
        if (it->second.size() > chosen->second.size()) chosen = it;
    const std::vector<std::string>& members = chosen->second;
    if (series.size() > 1)
        logInfo(where + ": " + std::to_string(series.size()) + " DICOM series; reading " + chosen->first + " (" +
                std::to_string(members.size()) + " slices, the most)");

    // Geometry shared by every slice.
    const std::string& first = members.front();
    const auto sizeOf = [&](const std::string& f, const gdcm::Tag& t, const char* field) {
        return static_cast<int>(detail::parseInteger(value(scanner, f, t), f, field));
    };
    const int columns = sizeOf(first, kColumns, "Columns"), rows = sizeOf(first, kRows, "Rows");
    if (columns <= 0 || rows <= 0) throwFileError(first, "Rows/Columns must be positive");
    const std::vector<double> iop =
        numbers(value(scanner, first, kOrientation), 6, first, "Image Orientation (Patient)");
    const Vec3 r = Vec3(iop[0], iop[1], iop[2]).normalized(), c = Vec3(iop[3], iop[4], iop[5]).normalized();
    const Vec3 normal = r.cross(c).normalized();
    const std::vector<double> ps = numbers(value(scanner, first, kPixelSpacing), 2, first, "Pixel Spacing");
    checkSpacing(ps[0], first, "Pixel Spacing");
    checkSpacing(ps[1], first, "Pixel Spacing");
    checkVolumeSize(Vec3i(columns, rows, static_cast<int>(members.size())), where);

    std::vector<Slice> slices;
    for (const std::string& f : members) {
        if (sizeOf(f, kColumns, "Columns") != columns || sizeOf(f, kRows, "Rows") != rows)
            throwFileError(where, "mixed slice sizes: " + f + " is " + value(scanner, f, kColumns) + " x " +
                                      value(scanner, f, kRows) + ", " + first + " is " + std::to_string(columns) +
                                      " x " + std::to_string(rows));
        const std::string spp = value(scanner, f, kSamplesPerPixel);
        if (!spp.empty() && spp != "1") throwFileError(f, "colour images (Samples per Pixel " + spp + ") are not CT");
        const std::string frames = value(scanner, f, kFrames);
        if (!frames.empty() && detail::parseInteger(frames, f, "Number of Frames") > 1)
            throwFileError(f, "multi-frame DICOM images are not supported (expected one file per slice)");
        const std::vector<double> o = numbers(value(scanner, f, kOrientation), 6, f, "Image Orientation (Patient)");
        if ((Vec3(o[0], o[1], o[2]).normalized() - r).norm() > 1e-4 ||
            (Vec3(o[3], o[4], o[5]).normalized() - c).norm() > 1e-4)
            throwFileError(where, "mixed slice orientations: " + f + " differs from " + first);
        Slice s;
        s.file = f;
        const std::vector<double> p = numbers(value(scanner, f, kPosition), 3, f, "Image Position (Patient)");
        s.position = Vec3(p[0], p[1], p[2]);
        checkOrigin(s.position, f, "Image Position (Patient)");
        s.along = s.position.dot(normal);
        s.slope = optionalNumber(value(scanner, f, kSlope), 1.0, f, "Rescale Slope");
        s.intercept = optionalNumber(value(scanner, f, kIntercept), 0.0, f, "Rescale Intercept");
        const double bits = optionalNumber(value(scanner, f, kBitsAllocated), 16.0, f, "Bits Allocated");
        if (!(bits >= 1 && bits <= 64)) throwFileError(f, "Bits Allocated must be 1 to 64");
        s.pixelBytes = (static_cast<std::size_t>(columns) * rows * static_cast<std::size_t>(bits) + 7) / 8;
        slices.push_back(std::move(s));
    }
    std::sort(slices.begin(), slices.end(), [](const Slice& a, const Slice& b) { return a.along < b.along; });

    // The slice step: uniform within tolerance, possibly tilted off the normal.
    Vec3 step = Vec3::UnitZ();
    double gap = 1.0;
    for (std::size_t k = 1; k < slices.size(); ++k)
        if (slices[k].along - slices[k - 1].along < 1e-3)
            throwFileError(where, "two slices at one position: " + slices[k - 1].file + " and " + slices[k].file);
    if (slices.size() > 1) {
        step = (slices.back().position - slices.front().position) / static_cast<double>(slices.size() - 1);
        gap = step.norm();
        for (std::size_t k = 1; k < slices.size(); ++k) {
            const Vec3 d = slices[k].position - slices[k - 1].position;
            if ((d - step).norm() > options.spacingTolerance * gap) {
                std::ostringstream m;
                m << "non-uniform slice spacing: " << d.norm() << " mm between " << slices[k - 1].file << " and "
                  << slices[k].file << ", mean " << gap << " mm (missing slices?)";
                throwFileError(where, m.str());
            }
        }
    }

    Mat3 direction;
    direction.col(0) = r;
    direction.col(1) = c;
    direction.col(2) = slices.size() > 1 ? Vec3(step / gap) : normal;
    checkDirections(direction, where, "Image Orientation (Patient)");
    if (slices.size() > 1) checkSpacing(gap, where, "slice step");
    Volume volume(Vec3i(columns, rows, static_cast<int>(slices.size())), Vec3(ps[1], ps[0], gap),
                  slices.front().position, direction);
    if (std::abs(direction.col(2).dot(normal)) < 1.0 - 1e-6) {
        const double tilt = std::acos(std::clamp(direction.col(2).dot(normal), -1.0, 1.0)) * 180.0 / M_PI;
        logInfo(where + ": slices are tilted by " + std::to_string(tilt) +
                " degrees (gantry tilt); kept as a sheared grid, not resampled");
    }
    if (!axisAligned(direction)) logInfo(where + ": the slice orientation is not aligned with the patient axes");
    const std::string modality = value(scanner, first, kModality);
    volume.setHounsfield(modality == "CT");
    if (modality != "CT")
        logInfo(where + ": modality " + (modality.empty() ? "unknown" : modality) +
                ", values are not Hounsfield units");

    const std::size_t sliceSize = static_cast<std::size_t>(columns) * rows;
    for (std::size_t k = 0; k < slices.size(); ++k)
        readPixels(slices[k], columns, rows, volume.voxels().data() + k * sliceSize);
    return volume;
}

}  // namespace likeness::volume
