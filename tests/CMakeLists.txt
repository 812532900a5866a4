# One Catch2 executable per module, each registered with CTest.
add_library(likeness_test_main STATIC test_main.cpp)
target_link_libraries(likeness_test_main PUBLIC Catch2::Catch2 likeness::options)
target_include_directories(likeness_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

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
add_subdirectory(spline)
add_subdirectory(fitting)
add_subdirectory(cli)
if(LIKENESS_BENCH)
  add_subdirectory(bench)
endif()
