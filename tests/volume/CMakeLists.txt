# Synthetic DICOM series for the reader and CLI tests, written with GDCM (tests only; the library
# keeps GDCM private).
add_library(likeness_test_dicom STATIC dicom_test_series.cpp)
target_link_libraries(likeness_test_dicom PUBLIC likeness::core PRIVATE gdcmMSFF)
add_executable(likeness_test_write_dicom write_dicom_test_series.cpp)
target_link_libraries(likeness_test_write_dicom PRIVATE likeness_test_dicom)

likeness_add_test_suite(likeness_volume_tests SHARED
  SOURCES
    volume_test.cpp
    slice_file_pattern_test.cpp
    raw_reader_test.cpp
    nrrd_reader_test.cpp
    metaimage_reader_test.cpp
    inr_reader_test.cpp
    read_volume_test.cpp
    extract_isosurface_test.cpp
    voxel_mask_test.cpp
    dicom_series_reader_test.cpp
    mask_cleanup_test.cpp
    volume_limits_test.cpp
    voxel_data_file_test.cpp
  LIBS likeness::volume likeness_test_dicom ZLIB::ZLIB
  LABELS volume)

# Segmentation of the real CT heads (shared data, and the CGAL skull when LIKENESS_CGAL_SKULL is set):
# a few seconds, labelled slow.
likeness_add_test_suite(likeness_volume_data_tests SHARED
  SOURCES tissue_surface_data_test.cpp
  LIBS likeness::volume likeness::raycast
  LABELS "volume;slow")
# The CGAL sample skull volume (Debian libcgal-demo: data/images/skull_2.9.inr), prepared by tools/setup.sh.
set(LIKENESS_CGAL_SKULL "" CACHE FILEPATH "CGAL's data/images/skull_2.9.inr, for the sample skull test")
if(LIKENESS_CGAL_SKULL)
  set_property(TEST likeness_volume_data_tests likeness_volume_tests APPEND PROPERTY ENVIRONMENT "LIKENESS_CGAL_SKULL=${LIKENESS_CGAL_SKULL}")
endif()
