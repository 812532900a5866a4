# One Catch2 executable per module, each registered with CTest.
add_library(likeness_test_main STATIC test_main.cpp)
target_link_libraries(likeness_test_main PUBLIC Catch2::Catch2 likeness::options)
target_include_directories(likeness_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The sample case tools/setup.sh prepares (skull.ply, template.json), for the tests that use it.
set(LIKENESS_SAMPLE_DIR "${CMAKE_BINARY_DIR}/sample" CACHE PATH "The sample case tools/setup.sh prepares")

# The development data (../shared/data beside the checkout: real CT heads, skulls and skins). The test cases
# that read it are tagged [shared]; they are registered only where it is, and named as left out where it is not.
set(LIKENESS_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "The development data folder, for the test cases tagged [shared]")
if(IS_DIRECTORY "${LIKENESS_SHARED_DATA}")
  set(LIKENESS_HAVE_SHARED_DATA ON)
else()
  set(LIKENESS_HAVE_SHARED_DATA OFF)
  message(STATUS "No development data at ${LIKENESS_SHARED_DATA}: the test cases that need it are left out")
endif()

# A CTest test that runs nothing and reports `what` as left out for want of the development data (shown as
# skipped; tools/test.sh prints what was left out). LIST_SUITE: a suite whose [shared] cases it names.
# DATA and ABOUT: another folder it wants, and what that folder is (default: the development data).
function(likeness_left_out name what)
  cmake_parse_arguments(ARG "" "LIST_SUITE;DATA;ABOUT" "" ${ARGN})
  if(NOT ARG_DATA)
    set(ARG_DATA ${LIKENESS_SHARED_DATA})
    set(ARG_ABOUT "the development data")
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DWHAT=${what}" "-DDATA=${ARG_DATA}" "-DABOUT=${ARG_ABOUT}"
                                "-DSUITE=${ARG_LIST_SUITE}" -P ${PROJECT_SOURCE_DIR}/tests/left_out.cmake)
  set_tests_properties(${name} PROPERTIES LABELS left-out SKIP_REGULAR_EXPRESSION "left out for want of")
endfunction()

# Registers the Catch2 executable `target` with CTest: `target` runs every case not tagged [shared]; with
# SHARED (the suite has such cases) `target_shared` runs those where the development data is, and otherwise
# names them as left out. LAUNCHER: a command the suite runs under (xvfb-run); ENVIRONMENT: VAR=value items.
function(likeness_register_suite target)
  cmake_parse_arguments(ARG "SHARED" "" "LAUNCHER;LABELS;ENVIRONMENT" ${ARGN})
  set(run ${ARG_LAUNCHER} $<TARGET_FILE:${target}> --order rand --warn NoAssertions)
  set(env "LIKENESS_SHARED_DATA=${LIKENESS_SHARED_DATA}" ${ARG_ENVIRONMENT})
  if(ARG_SHARED)
    add_test(NAME ${target} COMMAND ${run} "~[shared]")
  else()
    add_test(NAME ${target} COMMAND ${run})
  endif()
  set_tests_properties(${target} PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "${env}")
  if(ARG_SHARED AND LIKENESS_HAVE_SHARED_DATA)
    add_test(NAME ${target}_shared COMMAND ${run} "[shared]")
    set_tests_properties(${target}_shared PROPERTIES LABELS "${ARG_LABELS};shared" ENVIRONMENT "${env}")
  elseif(ARG_SHARED)
    likeness_left_out(${target}_shared "the [shared] cases of ${target}" LIST_SUITE $<TARGET_FILE:${target}>)
  endif()
endfunction()

# One Catch2 executable per module. SHARED: some of its cases are tagged [shared] (see above).
function(likeness_add_test_suite name)
  cmake_parse_arguments(ARG "SHARED" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE likeness_test_main ${ARG_LIBS})
  if(ARG_SHARED)
    likeness_register_suite(${name} SHARED LABELS ${ARG_LABELS})
  else()
    likeness_register_suite(${name} LABELS ${ARG_LABELS})
  endif()
endfunction()

add_subdirectory(arrows)
add_subdirectory(core)
add_subdirectory(mesh)
add_subdirectory(raycast)
add_subdirectory(volume)
add_subdirectory(spline)
add_subdirectory(fitting)
add_subdirectory(forensic)
add_subdirectory(methods)
add_subdirectory(evaluation)
add_subdirectory(growth)
if(LIKENESS_STUDIO)
  add_subdirectory(render)
endif()
add_subdirectory(document)
add_subdirectory(soak)
add_subdirectory(studio)
add_subdirectory(cli)
if(LIKENESS_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)
