# libFuzzer targets for the mesh readers: obj_fuzz, stl_fuzz, ply_fuzz, off_fuzz, gltf_fuzz.
# Built only with Clang and -DLIKENESS_FUZZ=ON (the mesh library is then instrumented too):
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DLIKENESS_FUZZ=ON -DLIKENESS_SANITIZE=ON -DLIKENESS_BENCH=OFF
#   cmake --build build-fuzz --target obj_fuzz stl_fuzz ply_fuzz off_fuzz gltf_fuzz
#   ./build-fuzz/bin/obj_fuzz tests/data/mesh/broken/obj_nan.obj          # replay one input
#   mkdir -p corpus/obj && ./build-fuzz/bin/obj_fuzz -max_total_time=300 corpus/obj tests/data/mesh/broken
# Seeds are the broken-file corpus in tests/data/mesh/broken/; a finding is written as crash-<sha1>.
# LIKENESS_FUZZ is declared in the top-level CMakeLists.txt (src/mesh reads it too).
if(NOT LIKENESS_FUZZ OR NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  return()
endif()

foreach(reader obj stl ply off gltf)
  add_executable(${reader}_fuzz ${reader}_fuzz.cpp)
  target_link_libraries(${reader}_fuzz PRIVATE likeness::mesh likeness::options)
  target_compile_options(${reader}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${reader}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()
