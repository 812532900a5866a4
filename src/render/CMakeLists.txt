# OpenGL 3.3 core rendering (no GLFW, no ImGui): built only with LIKENESS_STUDIO.
add_library(likeness_render
  camera.cpp
  capture_scene.cpp
  dowel_glyphs.cpp
  gl_error.cpp
  gpu_lines.cpp
  gpu_mesh.cpp
  offscreen_context.cpp
  offscreen_target.cpp
  residual_ramp.cpp
  scene.cpp
  scene_renderer.cpp
  shader_directory.cpp
  shader_program.cpp
  standard_view.cpp
)
add_library(likeness::render ALIAS likeness_render)
likeness_module(likeness_render render)
target_link_libraries(likeness_render PUBLIC likeness::mesh likeness::core glm::glm
                                      PRIVATE PkgConfig::epoxy ${CMAKE_DL_LIBS})
# The source tree's shaders/, found at run time when LIKENESS_SHADERS is not set (shader_directory.h).
target_compile_definitions(likeness_render PRIVATE LIKENESS_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
