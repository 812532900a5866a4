# A command's outputs are one transaction (docs/cli.md): named before any work, refused when one names an
# input or another output or lies in a missing folder, put in place together at the end, and a killed
# run's temporaries removed by the next. Runs `likeness reconstruct --method cylinder` on the sample skull.
if(NOT EXISTS ${SAMPLE}/skull.ply)
  message("sample case not found: ${SAMPLE}/skull.ply (tools/setup.sh prepares it)")
  return()
endif()
include(${CMAKE_CURRENT_LIST_DIR}/expect_error.cmake)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(COPY ${SAMPLE}/skull.ply DESTINATION ${OUT})
file(SHA256 ${OUT}/skull.ply skullHash)
file(WRITE ${OUT}/face.ply "the previous face")
set(case reconstruct --method cylinder --variants normal --skull ${OUT}/skull.ply)

expect_error("a report in a missing folder" "r.json: cannot be written: the folder /nonexistent does not exist"
             ${case} --out ${OUT}/face.ply --report /nonexistent/r.json)
file(READ ${OUT}/face.ply face)
if(NOT face STREQUAL "the previous face")
  message(FATAL_ERROR "a refused run replaced face.ply")
endif()
expect_error("the face over the skull" "skull.ply: is also an input" ${case} --out ${OUT}/skull.ply)
file(SHA256 ${OUT}/skull.ply after)
if(NOT after STREQUAL skullHash)
  message(FATAL_ERROR "the skull was overwritten")
endif()
expect_error("the report over the face" "face.ply: is named twice as an output"
             ${case} --out ${OUT}/face.ply --report ${OUT}/face.ply)
expect_error("an age past a human life" "--to-age must be an age from 0 to 120 years"
             grow --mesh ${OUT}/skull.ply --landmarks ${OUT}/none.json --auto-weights 30 --from-age 5 --to-age 1e308
             --out ${OUT}/grown.ply)

# A temporary left by a killed run (process 0 is never ours) is removed; a finished run leaves none.
file(WRITE ${OUT}/face.tmp-0-1.ply "half a face")
execute_process(COMMAND ${LIKENESS} -q ${case} --out ${OUT}/face.ply RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "reconstruct exited with ${rc}: ${err}")
endif()
file(READ ${OUT}/face.ply face LIMIT 3)
if(NOT face MATCHES "^ply")
  message(FATAL_ERROR "face.ply was not replaced by the new face")
endif()
file(GLOB left ${OUT}/*tmp-*)
if(left)
  message(FATAL_ERROR "temporaries left behind: ${left}")
endif()
if(NOT EXISTS ${OUT}/face-report.json)
  message(FATAL_ERROR "no report beside the face")
endif()
