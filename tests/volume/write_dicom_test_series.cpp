// likeness_test_write_dicom FOLDER: writes the synthetic head phantom CT series (64 x 64 x 20,
// 0.6 x 0.7 x 1.5 mm, shuffled file order) that the CLI test segments.
#include <cstdio>
#include <exception>

#include "dicom_test_series.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: likeness_test_write_dicom FOLDER\n");
        return 2;
    }
    try {
        likeness::testing::DicomTestSeries series;
        series.hu = likeness::testing::headPhantom();
        likeness::testing::writeDicomTestSeries(argv[1], series);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
