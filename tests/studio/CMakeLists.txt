likeness_add_test_suite(likeness_studio_tests
  SOURCES
    command_property_test.cpp
    command_test.cpp
    growth_test.cpp
    project_file_test.cpp
    sample_document_test.cpp
    sculpt_test.cpp
  LIBS likeness::studio_document
  LABELS studio)
# The sample-document tests are skipped when the sample case is missing.
set_property(TEST likeness_studio_tests APPEND PROPERTY ENVIRONMENT "LIKENESS_SAMPLE_DIR=${LIKENESS_SAMPLE_DIR}")

# The studio application under xvfb-run (a hidden GLFW window needs an X server; Mesa's llvmpipe draws).
if(LIKENESS_STUDIO AND LIKENESS_XVFB_RUN AND TARGET likeness::studio_app)
  add_executable(likeness_studio_app_tests growth_render_test.cpp headless_render_test.cpp studio_script_test.cpp)
  target_link_libraries(likeness_studio_app_tests PRIVATE likeness_test_main likeness::studio_app)
  add_test(NAME likeness_studio_app_tests
           COMMAND ${LIKENESS_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:likeness_studio_app_tests>
                   --order rand --warn NoAssertions)
  set_tests_properties(likeness_studio_app_tests PROPERTIES LABELS "studio;slow" ENVIRONMENT
                       "LIKENESS_SAMPLE_DIR=${LIKENESS_SAMPLE_DIR};LIKENESS_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data")
endif()
