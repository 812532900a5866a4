add_library(likeness_volume
  volume.cpp
  voxel_type.cpp
  header_fields.cpp
  slice_file_pattern.cpp
  volume_limits.cpp
  gzip_decompress.cpp
  voxel_data_file.cpp
  raw_reader.cpp
  nrrd_reader.cpp
  metaimage_reader.cpp
  inr_reader.cpp
  dicom_file_check.cpp
  dicom_series_reader.cpp
  read_volume.cpp
  extract_isosurface.cpp
  voxel_mask.cpp
  mask_components.cpp
  mask_morphology.cpp
  mask_cleanup.cpp
  tissue_surface.cpp
)
add_library(likeness::volume ALIAS likeness_volume)
likeness_module(likeness_volume volume)
target_link_libraries(likeness_volume PUBLIC likeness::mesh PRIVATE TBB::tbb)

# gzip-encoded NRRD, compressed MetaImage and .inr.gz go through zlib.
target_link_libraries(likeness_volume PRIVATE ZLIB::ZLIB)
target_compile_definitions(likeness_volume PRIVATE LIKENESS_VOLUME_ZLIB)

# DICOM series through GDCM, only inside dicom_series_reader.cpp.
target_link_libraries(likeness_volume PRIVATE gdcmMSFF)
