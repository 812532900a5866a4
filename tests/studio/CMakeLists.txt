# The studio application under xvfb-run (a hidden GLFW window needs an X server; Mesa's llvmpipe draws).
if(LIKENESS_STUDIO AND LIKENESS_XVFB_RUN AND TARGET likeness::studio_app)
  add_executable(likeness_studio_app_tests growth_render_test.cpp headless_render_test.cpp studio_script_test.cpp)
  target_link_libraries(likeness_studio_app_tests PRIVATE likeness_test_main likeness::studio_app)
  likeness_register_suite(likeness_studio_app_tests SHARED
    LAUNCHER ${LIKENESS_XVFB_RUN} -a -s "-screen 0 1280x1024x24"
    LABELS studio slow
    ENVIRONMENT "LIKENESS_SAMPLE_DIR=${LIKENESS_SAMPLE_DIR}")
endif()
