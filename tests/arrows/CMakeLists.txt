# The arrows of docs/architecture.md are enforced by the include paths: a module sees only the headers of the
# modules it links (likeness_module in the top CMakeLists.txt). Each probe is a one-line source compiled
# against one module's links, outside the normal build; the test builds it. A probe that includes a header
# the module may use must compile; one that crosses an arrow must fail on that include.
function(likeness_arrow_probe name header allowed)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  set(source ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
  file(WRITE ${source} "#include \"${header}\"\n")
  add_library(likeness_probe_${name} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(likeness_probe_${name} PRIVATE ${ARG_LIBS})
  add_test(NAME likeness_arrows_${name} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target likeness_probe_${name})
  if(allowed)
    set_tests_properties(likeness_arrows_${name} PROPERTIES LABELS arrows)
  else()
    set_tests_properties(likeness_arrows_${name} PROPERTIES LABELS arrows
                         PASS_REGULAR_EXPRESSION "${header}: No such file or directory|'${header}' file not found")
  endif()
endfunction()

# The evaluation builds without splines or fitting; the forensic knowledge without the methods.
likeness_arrow_probe(evaluation_raycast raycast/ray_scene.h TRUE LIBS likeness::evaluation)
likeness_arrow_probe(evaluation_spline spline/hierarchical_surface.h FALSE LIBS likeness::evaluation)
likeness_arrow_probe(evaluation_fitting fitting/surface_fitter.h FALSE LIBS likeness::evaluation)
likeness_arrow_probe(forensic_methods methods/reconstructor.h FALSE LIBS likeness::forensic)
likeness_arrow_probe(forensic_spline spline/tessellate.h FALSE LIBS likeness::forensic)
likeness_arrow_probe(methods_evaluation evaluation/evaluation.h FALSE LIBS likeness::methods)
# The case layer and the project file (what the CLI links) know nothing of the studio's document or window.
likeness_arrow_probe(project_reconstruction reconstruction/make_method.h TRUE LIBS likeness::project)
likeness_arrow_probe(project_document document/document.h FALSE LIBS likeness::project likeness::reconstruction)
if(TARGET likeness::render)
  # The renderer takes plain ray data: no ray caster (and so no Embree) behind it.
  likeness_arrow_probe(render_raycast raycast/ray.h FALSE LIBS likeness::render)
  likeness_arrow_probe(render_studio studio/studio_app.h FALSE LIBS likeness::render)
endif()
