# libFuzzer targets for every reader (tools/fuzz.sh builds and runs them all and prints a table):
#   meshes:  obj_fuzz stl_fuzz ply_fuzz off_fuzz gltf_fuzz (streams, likeness::mesh)
#   volumes: nrrd_fuzz nhdr_fuzz mha_fuzz mhd_fuzz inr_fuzz inrgz_fuzz dicom_fuzz (files through
#            volume::readVolume, written to /tmp/likeness-fuzz-<pid>/ by fuzz_input.h), gzip_fuzz
#   JSON/CSV: dowels_fuzz skin_landmarks_fuzz landmark_picks_fuzz reference_network_fuzz
#            tissue_depth_csv_fuzz growth_landmarks_fuzz growth_weights_fuzz growth_atlas_fuzz
#            template_fuzz project_fuzz
# Built only with Clang and -DLIKENESS_FUZZ=ON (likeness_module then instruments the readers' code):
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DLIKENESS_FUZZ=ON -DLIKENESS_SANITIZE=ON -DLIKENESS_BENCH=OFF
#   cmake --build build-fuzz --target obj_fuzz
#   ./build-fuzz/bin/obj_fuzz tests/data/mesh/broken/obj_nan.obj          # replay one input
#   mkdir -p corpus/obj && ./build-fuzz/bin/obj_fuzz -max_total_time=300 corpus/obj tests/data/mesh/broken
# Seeds: tests/data, assets and tests/fuzz/corpus/<target>/ (tools/fuzz.sh gathers them); a finding is
# written as crash-<sha1> (or leak-, oom-, timeout-).
# LIKENESS_FUZZ is declared in the top-level CMakeLists.txt.
if(NOT LIKENESS_FUZZ OR NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  return()
endif()

function(likeness_fuzz_target name)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${ARGN} likeness::options)
  target_include_directories(${name}_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  set_property(GLOBAL APPEND PROPERTY likeness_fuzz_targets ${name}_fuzz)
endfunction()

foreach(reader obj stl ply off gltf)
  likeness_fuzz_target(${reader} likeness::mesh)
endforeach()
foreach(reader nrrd nhdr mha mhd inr inrgz dicom gzip)
  likeness_fuzz_target(${reader} likeness::volume)
endforeach()
foreach(reader dowels skin_landmarks landmark_picks reference_network tissue_depth_csv)
  likeness_fuzz_target(${reader} likeness::forensic)
endforeach()
foreach(reader growth_landmarks growth_weights growth_atlas)
  likeness_fuzz_target(${reader} likeness::growth)
endforeach()
likeness_fuzz_target(template likeness::methods)
likeness_fuzz_target(project likeness::project)

# Seeds the repository has no file for, written by gather_seeds.sh (tools/fuzz.sh, the replay tests).
add_executable(write_fuzz_seeds write_fuzz_seeds.cpp)
target_link_libraries(write_fuzz_seeds PRIVATE likeness::project likeness::methods likeness::forensic likeness::spline likeness_test_dicom ZLIB::ZLIB
                                               likeness::options)
target_include_directories(write_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests/volume)

# Replay tests: every target runs once over all its seeds (no mutation, -runs=0), so each seed and each
# fixed finding in tests/fuzz/corpus is a regression test under the sanitizers of this build.
get_property(targets GLOBAL PROPERTY likeness_fuzz_targets)
set(seeds ${CMAKE_BINARY_DIR}/fuzz-replay/seeds)
add_test(NAME likeness_fuzz_gather_seeds
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gather_seeds.sh $<TARGET_FILE:write_fuzz_seeds> ${seeds} ${targets})
set_tests_properties(likeness_fuzz_gather_seeds PROPERTIES FIXTURES_SETUP likeness_fuzz_seeds)
foreach(target IN LISTS targets)
  add_test(NAME likeness_fuzz_replay_${target}
           COMMAND ${target} -runs=0 -rss_limit_mb=2048 -timeout=20 ${seeds}/${target})
  set_tests_properties(likeness_fuzz_replay_${target} PROPERTIES FIXTURES_REQUIRED likeness_fuzz_seeds
                       ENVIRONMENT TMPDIR=${CMAKE_BINARY_DIR}/fuzz-replay)
endforeach()
