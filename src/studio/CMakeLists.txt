# The studio application (GL, GLFW and ImGui live here, never in src/document).
if(LIKENESS_STUDIO)
  # Dear ImGui's GLFW and OpenGL 3 backends from the Debian package's sources (not copied into the tree), on
  # libepoxy's GL declarations instead of their own loader.
  add_library(likeness_imgui_backends STATIC
    ${LIKENESS_IMGUI_BACKENDS}/imgui_impl_glfw.cpp
    ${LIKENESS_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp
  )
  target_include_directories(likeness_imgui_backends PUBLIC /usr/include/imgui/backends)
  target_compile_definitions(likeness_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
  target_compile_options(likeness_imgui_backends PRIVATE -include epoxy/gl.h)
  target_compile_features(likeness_imgui_backends PRIVATE cxx_std_20)
  target_link_libraries(likeness_imgui_backends PUBLIC PkgConfig::imgui PkgConfig::glfw3 PkgConfig::epoxy)

  # The studio application: window, tool bar, step panels, headless renders, scripts (GL and ImGui live here,
  # never in the document layer).
  add_library(likeness_studio_app
    background_job.cpp
    compare_panel.cpp
    document_scene.cpp
    dowels_panel.cpp
    export_panel.cpp
    fit_panel.cpp
    growth_panel.cpp
    growth_scene.cpp
    headless_render.cpp
    sculpt_panel.cpp
    skull_panel.cpp
    step_panels.cpp
    studio_app.cpp
    studio_export.cpp
    studio_script.cpp
    studio_window.cpp
    variants_panel.cpp
  )
  add_library(likeness::studio_app ALIAS likeness_studio_app)
  likeness_module(likeness_studio_app studio)
target_link_libraries(likeness_studio_app PUBLIC likeness::document likeness::render likeness::volume
                                            PRIVATE likeness_imgui_backends)

  add_executable(likeness-studio studio_main.cpp)
  target_link_libraries(likeness-studio PRIVATE likeness::studio_app CLI11::CLI11)
  # The sample case tools/setup.sh prepares (overridden at run time by LIKENESS_SAMPLE_DIR).
  target_compile_definitions(likeness-studio PRIVATE LIKENESS_DEFAULT_SAMPLE_DIR="${CMAKE_BINARY_DIR}/sample")
endif()
