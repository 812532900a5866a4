#include "dicom_test_series.h"

#include <gdcmAttribute.h>
#include <gdcmImageWriter.h>
#include <gdcmTrace.h>
#include <gdcmWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

namespace likeness::testing {
namespace {

const char* kCtImageStorage = "1.2.840.10008.5.1.4.1.1.2";

// SOP class, modality and series of every test file.
void setIdentity(gdcm::DataSet& ds, const DicomTestSeries& s, int slice) {
    gdcm::Attribute<0x0008, 0x0016> sopClass;
    sopClass.SetValue(kCtImageStorage);
    ds.Replace(sopClass.GetAsDataElement());
    gdcm::Attribute<0x0008, 0x0018> sopInstance;
    sopInstance.SetValue(s.seriesUid + "." + std::to_string(slice + 1));
    ds.Replace(sopInstance.GetAsDataElement());
    gdcm::Attribute<0x0008, 0x0060> modality;
    modality.SetValue(s.modality);
    ds.Replace(modality.GetAsDataElement());
    gdcm::Attribute<0x0020, 0x000e> series;
    series.SetValue(s.seriesUid);
    ds.Replace(series.GetAsDataElement());
}

}  // namespace

std::function<double(const Vec3&)> headPhantom(const Vec3& centre) {
    return [centre](const Vec3& p) {
        const double r = (p - centre).norm();
        return r <= 8.0 ? 1000.0 : r <= 13.0 ? 40.0 : -1000.0;
    };
}

void writeDicomTestSeries(const std::string& folder, const DicomTestSeries& s, const std::vector<int>& skip) {
    const int nz = s.dims.z();
    std::vector<int> order(nz);
    std::iota(order.begin(), order.end(), 0);
    if (s.shuffleSeed) std::shuffle(order.begin(), order.end(), std::mt19937(s.shuffleSeed));
    gdcm::Trace::WarningOff();
    const Vec3 r = s.direction.col(0), c = s.direction.col(1), d = s.direction.col(2);
    for (int file = 0; file < nz; ++file) {
        const int k = order[file];
        if (std::find(skip.begin(), skip.end(), k) != skip.end()) continue;
        gdcm::ImageWriter writer;
        gdcm::Image& image = writer.GetImage();
        image.SetNumberOfDimensions(2);
        image.SetDimension(0, static_cast<unsigned>(s.dims.x()));
        image.SetDimension(1, static_cast<unsigned>(s.dims.y()));
        image.SetPixelFormat(gdcm::PixelFormat::INT16);
        image.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
        image.SetSpacing(0, s.spacing.x());
        image.SetSpacing(1, s.spacing.y());
        const Vec3 position = s.origin + k * s.spacing.z() * d;
        for (unsigned a = 0; a < 3; ++a) image.SetOrigin(a, position[a]);  // all three, also for a 2D image
        const double iop[6] = {r.x(), r.y(), r.z(), c.x(), c.y(), c.z()};
        image.SetDirectionCosines(iop);
        image.SetSlope(s.slope);
        image.SetIntercept(s.intercept);
        std::vector<std::int16_t> pixels(static_cast<std::size_t>(s.dims.x()) * s.dims.y());
        for (int j = 0; j < s.dims.y(); ++j)
            for (int i = 0; i < s.dims.x(); ++i) {
                const Vec3 p = position + i * s.spacing.x() * r + j * s.spacing.y() * c;
                pixels[static_cast<std::size_t>(j) * s.dims.x() + i] =
                    static_cast<std::int16_t>(std::lround((s.hu(p) - s.intercept) / s.slope));
            }
        gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
        pixelData.SetByteValue(reinterpret_cast<const char*>(pixels.data()),
                               static_cast<std::uint32_t>(pixels.size() * sizeof(std::int16_t)));
        image.SetDataElement(pixelData);
        setIdentity(writer.GetFile().GetDataSet(), s, k);
        char name[32];
        std::snprintf(name, sizeof name, "/IM%04d", file);
        writer.SetFileName((folder + name).c_str());
        if (!writer.Write()) throw std::runtime_error("GDCM could not write " + folder + name);
    }
}

void writeDicomWithoutPixels(const std::string& file, const DicomTestSeries& s) {
    gdcm::Writer writer;
    gdcm::DataSet& ds = writer.GetFile().GetDataSet();
    setIdentity(ds, s, 999);
    gdcm::Attribute<0x0028, 0x0010> rows;
    rows.SetValue(static_cast<std::uint16_t>(s.dims.y()));
    ds.Replace(rows.GetAsDataElement());
    gdcm::Attribute<0x0028, 0x0011> columns;
    columns.SetValue(static_cast<std::uint16_t>(s.dims.x()));
    ds.Replace(columns.GetAsDataElement());
    gdcm::Attribute<0x0020, 0x0032> position;
    const Vec3 p = s.origin + (s.dims.z() - 1) * s.spacing.z() * s.direction.col(2);  // the last slice
    for (unsigned a = 0; a < 3; ++a) position.SetValue(p[a], a);
    ds.Replace(position.GetAsDataElement());
    gdcm::Attribute<0x0020, 0x0037> orientation;
    for (unsigned a = 0; a < 6; ++a) orientation.SetValue(s.direction(a % 3, a / 3), a);
    ds.Replace(orientation.GetAsDataElement());
    gdcm::Attribute<0x0028, 0x0030> spacing;
    spacing.SetValue(s.spacing.y(), 0);
    spacing.SetValue(s.spacing.x(), 1);
    ds.Replace(spacing.GetAsDataElement());
    writer.GetFile().GetHeader().SetDataSetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    writer.SetFileName(file.c_str());
    if (!writer.Write()) throw std::runtime_error("GDCM could not write " + file);
}

}  // namespace likeness::testing
