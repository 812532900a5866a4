# One Catch2 executable per module, each registered with CTest.
add_library(likeness_test_main STATIC test_main.cpp)
target_link_libraries(likeness_test_main PUBLIC Catch2::Catch2 likeness::options)
target_include_directories(likeness_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The sample case tools/setup.sh prepares (skull.ply, template.json), for the tests that use it.
set(LIKENESS_SAMPLE_DIR "${CMAKE_BINARY_DIR}/sample" CACHE PATH "The sample case tools/setup.sh prepares")

function(likeness_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE likeness_test_main ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name} --order rand --warn NoAssertions)
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}"
                                          ENVIRONMENT "LIKENESS_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data")
endfunction()

add_subdirectory(core)
add_subdirectory(mesh)
add_subdirectory(raycast)
add_subdirectory(volume)
add_subdirectory(spline)
add_subdirectory(fitting)
add_subdirectory(forensic)
add_subdirectory(growth)
if(LIKENESS_STUDIO)
  add_subdirectory(render)
endif()
add_subdirectory(studio)
add_subdirectory(cli)
if(LIKENESS_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)
