cmake_minimum_required(VERSION 3.25)
project(likeness VERSION 0.1.0 DESCRIPTION "Craniofacial reconstruction and growth modeller" LANGUAGES CXX)

option(LIKENESS_CLI "Build the likeness command-line tool" ON)
option(LIKENESS_STUDIO "Build the OpenGL renderer (src/render), likeness render and the studio" ON)
option(LIKENESS_TESTS "Build the Catch2 test suites" ON)
option(LIKENESS_BENCH "Build the benchmark programs in tests/bench" ON)
option(LIKENESS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIKENESS_FUZZ "Build the libFuzzer targets in tests/fuzz (Clang only)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Compile options shared by every Likeness target (attached per target, no global flags).
add_library(likeness_options INTERFACE)
add_library(likeness::options ALIAS likeness_options)
target_compile_features(likeness_options INTERFACE cxx_std_20)
target_compile_options(likeness_options INTERFACE -Wall -Wextra -Wpedantic)
if(LIKENESS_SANITIZE)
  target_compile_options(likeness_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
  target_link_options(likeness_options INTERFACE -fsanitize=address,undefined)
endif()
target_compile_definitions(likeness_options INTERFACE LIKENESS_VERSION="${PROJECT_VERSION}"
                                                      LIKENESS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

include(third_party/dependencies.cmake)

# One folder = one namespace = one target, and a target sees only the headers of the modules it links:
# likeness_module(<target> <folder>) gives <target> its own include directory, build/include/<folder>, holding
# one link <folder> -> src/<folder>, so `#include "<folder>/x.h"` resolves only where the target (or a module it
# links PUBLIC) is linked. The arrows of docs/architecture.md are the target_link_libraries lines.
function(likeness_module target folder)
  set(root ${CMAKE_BINARY_DIR}/include/${folder})
  if(NOT EXISTS ${root}/${folder})
    file(MAKE_DIRECTORY ${root})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${folder} ${root}/${folder} SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC ${root})
  # With -DLIKENESS_FUZZ=ON and Clang the code the tests/fuzz targets drive gets libFuzzer's coverage
  # instrumentation, so they see every branch of the readers (executables are left alone).
  get_target_property(type ${target} TYPE)
  if(LIKENESS_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND type MATCHES "LIBRARY$")
    likeness_fuzz_instrument(${target} ${folder})
  endif()
endfunction()

# The readers' modules whole, and only the reader files of the modules that compute: instrumenting the
# fitting, placement and evaluation code would make their tests under the sanitizers half as slow again.
set(LIKENESS_FUZZ_MODULES core mesh volume growth project)
set(LIKENESS_FUZZ_FILES forensic/dowel_file.cpp forensic/skin_landmarks.cpp forensic/landmark_picks.cpp
    forensic/landmark_catalogue.cpp forensic/reference_network.cpp forensic/tissue_depth_table.cpp
    forensic/tissue_depth_library.cpp spline/surface_json.cpp methods/template_head.cpp)
function(likeness_fuzz_instrument target folder)
  if(folder IN_LIST LIKENESS_FUZZ_MODULES)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    return()
  endif()
  get_target_property(sources ${target} SOURCES)
  foreach(source IN LISTS sources)
    get_filename_component(name ${source} NAME)
    if("${folder}/${name}" IN_LIST LIKENESS_FUZZ_FILES)
      set_property(SOURCE ${source} APPEND PROPERTY COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
    endif()
  endforeach()
endfunction()
add_subdirectory(src)

if(LIKENESS_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(LIKENESS_BENCH)
  add_subdirectory(tests/bench)
endif()
