likeness_add_test_suite(likeness_volume_tests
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
  LIBS likeness::volume
  LABELS volume)
