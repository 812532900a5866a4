# The CLI as a user runs it.
if(LIKENESS_CLI)
  # The snapshot renderer, compiled into the test from the CLI's sources.
  likeness_add_test_suite(likeness_cli_tests
    SOURCES snapshot_render_test.cpp ${PROJECT_SOURCE_DIR}/src/cli/snapshot_render.cpp
    LIBS likeness::raycast TBB::tbb
    LABELS cli)
  target_include_directories(likeness_cli_tests PRIVATE ${CMAKE_BINARY_DIR}/include/cli)
  add_test(NAME likeness_cli_snapshot_bad_clip
           COMMAND likeness snapshot --mesh ${PROJECT_SOURCE_DIR}/tests/data/mesh/broken/empty.stl --clip q<3 --out x.png)
  set_tests_properties(likeness_cli_snapshot_bad_clip PROPERTIES PASS_REGULAR_EXPRESSION "error: --clip: expected AXIS" LABELS cli)
  add_test(NAME likeness_cli_version COMMAND likeness --version)
  set_tests_properties(likeness_cli_version PROPERTIES PASS_REGULAR_EXPRESSION "likeness ${PROJECT_VERSION}" LABELS cli)
  add_test(NAME likeness_cli_demo COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/demo -P ${CMAKE_CURRENT_SOURCE_DIR}/run_demo.cmake)
  set_tests_properties(likeness_cli_demo PROPERTIES LABELS cli)
  add_test(NAME likeness_cli_bad_argument COMMAND likeness demo --samples 2)
  set_tests_properties(likeness_cli_bad_argument PROPERTIES WILL_FAIL TRUE LABELS cli)
  # CT import on the small headsq volume, read in place from ../shared/data.
  if(LIKENESS_HAVE_SHARED_DATA)
    add_test(NAME likeness_cli_segment COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
             -DCT=${LIKENESS_SHARED_DATA}/headsq/quarter.nhdr -DOUT=${CMAKE_CURRENT_BINARY_DIR}/segment
             -P ${CMAKE_CURRENT_SOURCE_DIR}/run_segment.cmake)
    set_tests_properties(likeness_cli_segment PROPERTIES LABELS "cli;shared")
  else()
    likeness_left_out(likeness_cli_segment "likeness segment on headsq/quarter.nhdr")
  endif()
  # place and reconstruct on the mean skull with a part cut away by a helper.
  add_executable(likeness_test_cut_skull cut_skull.cpp)
  target_link_libraries(likeness_test_cut_skull PRIVATE likeness_test_main likeness::forensic likeness::mesh)
  foreach(part IN ITEMS mandible nasal-bones left-zygomatic-arch teeth)
    if(LIKENESS_HAVE_SHARED_DATA)
      add_test(NAME likeness_cli_place_incomplete_${part} COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
               -DCUT=$<TARGET_FILE:likeness_test_cut_skull> -DSKULL=${LIKENESS_SHARED_DATA}/mean-skull-skin/skull.obj
               -DPART=${part} -DMETHODS=hspline,template-free,cylinder
               -DOUT=${CMAKE_CURRENT_BINARY_DIR}/place_incomplete_${part}
               -P ${CMAKE_CURRENT_SOURCE_DIR}/run_place_incomplete.cmake)
      set_tests_properties(likeness_cli_place_incomplete_${part} PROPERTIES LABELS "cli;shared")
    else()
      likeness_left_out(likeness_cli_place_incomplete_${part} "likeness place on mean-skull-skin without ${part}")
    endif()
  endforeach()
  # The default template from the CGAL sample head (Debian libcgal-demo), when LIKENESS_CGAL_HEAD names it.
  set(LIKENESS_CGAL_HEAD "" CACHE FILEPATH "CGAL's data/meshes/head.off, for the default template test")
  add_test(NAME likeness_cli_template_build COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -DHEAD=${LIKENESS_CGAL_HEAD} -DLANDMARKS=${PROJECT_SOURCE_DIR}/assets/templates/cgal-head-landmarks.json
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/template -P ${CMAKE_CURRENT_SOURCE_DIR}/run_template.cmake)
  set_tests_properties(likeness_cli_template_build PROPERTIES LABELS cli SKIP_REGULAR_EXPRESSION "CGAL head not found")
  add_test(NAME likeness_cli_template_bad_landmarks
           COMMAND likeness template build --mesh ${PROJECT_SOURCE_DIR}/tests/data/mesh/broken/empty.stl
                   --landmarks /nonexistent/landmarks.json --out x.json)
  set_tests_properties(likeness_cli_template_bad_landmarks PROPERTIES
                       PASS_REGULAR_EXPRESSION "error: /nonexistent/landmarks.json" LABELS cli)
  # CT import from a DICOM folder (a synthetic series the test writes with GDCM).
  add_test(NAME likeness_cli_segment_dicom COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -DWRITER=$<TARGET_FILE:likeness_test_write_dicom> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/segment_dicom
           -P ${CMAKE_CURRENT_SOURCE_DIR}/run_segment_dicom.cmake)
  set_tests_properties(likeness_cli_segment_dicom PROPERTIES LABELS cli)
  add_test(NAME likeness_cli_segment_missing_file COMMAND likeness segment --ct /nonexistent/ct.nhdr --bone 300 --skull x.ply)
  set_tests_properties(likeness_cli_segment_missing_file PROPERTIES WILL_FAIL TRUE LABELS cli)
  # Running out of memory is a plain one-line error, not an "internal error". Not under AddressSanitizer:
  # it cannot start with the address space capped.
  if(NOT LIKENESS_SANITIZE)
    add_test(NAME likeness_cli_segment_no_memory COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
             -DOUT=${CMAKE_CURRENT_BINARY_DIR}/segment_no_memory -P ${CMAKE_CURRENT_SOURCE_DIR}/run_segment_no_memory.cmake)
    set_tests_properties(likeness_cli_segment_no_memory PROPERTIES LABELS cli)
  endif()
  # A data file longer than its header declares is read with a warning.
  add_test(NAME likeness_cli_segment_trailing_bytes COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/segment_trailing_bytes -P ${CMAKE_CURRENT_SOURCE_DIR}/run_segment_trailing_bytes.cmake)
  set_tests_properties(likeness_cli_segment_trailing_bytes PROPERTIES LABELS cli)
endif()
if(LIKENESS_CLI)
  # Tissue-depth tables and landmark catalogues from the source tree's assets/.
  add_test(NAME likeness_cli_tables COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tables.cmake)
  set_tests_properties(likeness_cli_tables PROPERTIES LABELS cli)
  add_test(NAME likeness_cli_tables_unknown_id COMMAND likeness tables --id unknown)
  set_tests_properties(likeness_cli_tables_unknown_id PROPERTIES WILL_FAIL TRUE LABELS cli)
  # Evaluation on two concentric cubes written by the script, and its one-line errors.
  add_test(NAME likeness_cli_eval COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/eval -P ${CMAKE_CURRENT_SOURCE_DIR}/run_eval.cmake)
  set_tests_properties(likeness_cli_eval PROPERTIES LABELS cli)
endif()
if(LIKENESS_CLI)
  # likeness reconstruct's one-line errors. The ones that need the sample skull and template (prepared by
  # tools/setup.sh in build/sample) are skipped when it is missing.
  set(sample ${LIKENESS_SAMPLE_DIR})
  set(cases ${PROJECT_SOURCE_DIR}/tests/data/forensic)
  add_test(NAME likeness_cli_reconstruct_unknown_table
           COMMAND likeness reconstruct --tables rhine:american-caucasian:male:robust --dowels ${cases}/off-skull.json)
  set_tests_properties(likeness_cli_reconstruct_unknown_table PROPERTIES LABELS cli
                       PASS_REGULAR_EXPRESSION "error: unknown table id 'rhine:american-caucasian:male:robust'")
  add_test(NAME likeness_cli_reconstruct_unreadable_skull
           COMMAND likeness reconstruct --skull /nonexistent/skull.ply --dowels ${cases}/off-skull.json)
  set_tests_properties(likeness_cli_reconstruct_unreadable_skull PROPERTIES LABELS cli
                       PASS_REGULAR_EXPRESSION "error: /nonexistent/skull.ply: not found")
  add_test(NAME likeness_cli_reconstruct_dowel_off_skull
           COMMAND likeness reconstruct --skull ${sample}/skull.ply --template ${sample}/template.json
                   --dowels ${cases}/off-skull.json --out ${CMAKE_CURRENT_BINARY_DIR}/off.glb)
  set_tests_properties(likeness_cli_reconstruct_dowel_off_skull PROPERTIES LABELS cli
                       PASS_REGULAR_EXPRESSION "off-skull.json: nasion lies .* mm from the skull .*: it misses the skull"
                       SKIP_REGULAR_EXPRESSION "sample case is prepared by")
  add_test(NAME likeness_cli_reconstruct_missing_depth
           COMMAND likeness reconstruct --skull ${sample}/skull.ply --template ${sample}/template.json
                   --dowels ${cases}/one-on-cgal-skull.json --tables helmer:white-european:male:20-29
                   --out ${CMAKE_CURRENT_BINARY_DIR}/missing.glb)
  set_tests_properties(likeness_cli_reconstruct_missing_depth PROPERTIES LABELS cli
                       PASS_REGULAR_EXPRESSION "error: helmer:white-european:male:20-29: no depth for 1 of 1 landmarks: supraglabella"
                       SKIP_REGULAR_EXPRESSION "sample case is prepared by")
  # The template-free method (seed 000) on the sample case: the Rhine network, three faces and the report.
  add_test(NAME likeness_cli_reconstruct_template_free
           COMMAND likeness reconstruct --method template-free --skull ${sample}/skull.ply
                   --out ${CMAKE_CURRENT_BINARY_DIR}/template-free.glb)
  set_tests_properties(likeness_cli_reconstruct_template_free PROPERTIES LABELS cli
                       PASS_REGULAR_EXPRESSION "template-free\\): 51 network triangles .*obese .*wrote .*template-free-report.json"
                       SKIP_REGULAR_EXPRESSION "sample case is prepared by")
  # Seed 001's cylinder projection on the sample case: no template, one face per build.
  add_test(NAME likeness_cli_reconstruct_cylinder
           COMMAND likeness reconstruct --method cylinder --skull ${sample}/skull.ply
                   --out ${CMAKE_CURRENT_BINARY_DIR}/cylinder.ply)
  set_tests_properties(likeness_cli_reconstruct_cylinder PROPERTIES LABELS cli
                       PASS_REGULAR_EXPRESSION "reconstruct \\(cylinder\\): 32 dowels \\(11 left, 11 right, 10 midline\\).*obese.*wrote [^\n]*cylinder-obese.ply"
                       SKIP_REGULAR_EXPRESSION "sample case is prepared by")
  # Outputs as one transaction: refusals before any work, nothing replaced on failure, no temporaries left.
  add_test(NAME likeness_cli_outputs COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -DSAMPLE=${sample} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/outputs -P ${CMAKE_CURRENT_SOURCE_DIR}/run_outputs.cmake)
  set_tests_properties(likeness_cli_outputs PROPERTIES LABELS cli SKIP_REGULAR_EXPRESSION "sample case not found")
  add_test(NAME likeness_cli_reconstruct_unknown_method COMMAND likeness reconstruct --method sphere)
  set_tests_properties(likeness_cli_reconstruct_unknown_method PROPERTIES LABELS cli
                       PASS_REGULAR_EXPRESSION "--method: sphere not in")
endif()
if(LIKENESS_CLI)
  # A studio project for the sample case, written and refitted from the command line.
  add_test(NAME likeness_cli_project COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -DSAMPLE=${LIKENESS_SAMPLE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/project -P ${CMAKE_CURRENT_SOURCE_DIR}/run_project.cmake)
  set_tests_properties(likeness_cli_project PROPERTIES LABELS cli SKIP_REGULAR_EXPRESSION "sample case not found")
  add_test(NAME likeness_cli_project_missing_dowels
           COMMAND likeness project new --skull ${PROJECT_SOURCE_DIR}/tests/data/mesh/broken/empty.stl
                   --dowels /nonexistent/dowels.json --template /nonexistent/template.json --out x.likeness.json)
  set_tests_properties(likeness_cli_project_missing_dowels PROPERTIES LABELS cli
                       PASS_REGULAR_EXPRESSION "error: /nonexistent/dowels.json")
  # Growth on the demo head: automatic and saved weights, backwards, transfer, the atlas, and errors.
  add_test(NAME likeness_cli_grow COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/grow -P ${CMAKE_CURRENT_SOURCE_DIR}/run_grow.cmake)
  set_tests_properties(likeness_cli_grow PROPERTIES LABELS "cli;growth")
endif()
if(LIKENESS_CLI AND LIKENESS_STUDIO)
  # likeness render, off screen through EGL (no display needed): the sample case, and one-line errors.
  add_test(NAME likeness_cli_render COMMAND ${CMAKE_COMMAND} -DLIKENESS=$<TARGET_FILE:likeness>
           -DSAMPLE=${LIKENESS_SAMPLE_DIR} -DDOWELS=${PROJECT_SOURCE_DIR}/assets/cases/cgal-skull/dowels.json
           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/render -P ${CMAKE_CURRENT_SOURCE_DIR}/run_render.cmake)
  set_tests_properties(likeness_cli_render PROPERTIES LABELS "cli;render" SKIP_REGULAR_EXPRESSION "sample case not found")
  add_test(NAME likeness_cli_render_missing_scene
           COMMAND likeness render --reconstruction /nonexistent/scene.glb --out x.png)
  set_tests_properties(likeness_cli_render_missing_scene PROPERTIES LABELS "cli;render"
                       PASS_REGULAR_EXPRESSION "error: /nonexistent/scene.glb: cannot open")
  add_test(NAME likeness_cli_render_bad_size
           COMMAND likeness render --skull ${PROJECT_SOURCE_DIR}/tests/data/mesh/broken/empty.stl --size 640 --out x.png)
  set_tests_properties(likeness_cli_render_bad_size PROPERTIES LABELS "cli;render"
                       PASS_REGULAR_EXPRESSION "error: --size: expected WIDTHxHEIGHT in pixels, like 1280x800, got '640'")
endif()
if(LIKENESS_CLI AND NOT LIKENESS_STUDIO)
  add_test(NAME likeness_cli_render_unavailable COMMAND likeness render --out x.png)
  set_tests_properties(likeness_cli_render_unavailable PROPERTIES LABELS cli
                       PASS_REGULAR_EXPRESSION "error: this likeness was built without rendering")
endif()
