# `likeness render` on the sample case: a reconstruction is written first, then rendered as the default input
# (LIKENESS_SAMPLE_DIR pointing at it), as another variant in profile with a wireframe, and the skull with the
# case's dowel file (depths from the default table) with a short frame benchmark; the images and the printed
# orientation are checked. Skipped when the sample case (tools/setup.sh) is missing.
if(NOT EXISTS ${SAMPLE}/skull.ply OR NOT EXISTS ${SAMPLE}/template.json)
  message("sample case not found in ${SAMPLE}")
  return()
endif()
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

function(run expect)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "exited with ${rc}: ${ARGN}")
  endif()
  string(FIND "${out}" "${expect}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "output lacks '${expect}'")
  endif()
endfunction()

run("wrote ${OUT}/reconstruction.glb" ${LIKENESS} reconstruct --skull ${SAMPLE}/skull.ply
    --template ${SAMPLE}/template.json --variants normal,obese --out ${OUT}/reconstruction.glb)
run("32 dowels; oriented by the dowels' landmarks"
    ${CMAKE_COMMAND} -E env LIKENESS_SAMPLE_DIR=${OUT} ${LIKENESS} render --size 640x400 --out ${OUT}/default.png)
run("left view" ${LIKENESS} render --reconstruction ${OUT}/reconstruction.glb --variant obese --view left --wireframe
    --size 640x400 --out ${OUT}/left.png)
run("| draw " ${LIKENESS} render --skull ${SAMPLE}/skull.ply --dowels ${DOWELS} --view three-quarter --size 320x240
    --bench-frames 2 --out ${OUT}/dowels.png)
foreach(f default.png left.png dowels.png)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "render did not write ${f}")
  endif()
  file(SIZE ${OUT}/${f} size)
  if(size LESS 10000)
    message(FATAL_ERROR "${f} is only ${size} bytes: blank?")
  endif()
endforeach()
execute_process(COMMAND ${LIKENESS} render --reconstruction ${OUT}/reconstruction.glb --variant emaciated
                --out ${OUT}/none.png RESULT_VARIABLE rc ERROR_VARIABLE err)
string(FIND "${err}" "reconstruction.glb: no face for variant 'emaciated' (the scene has: normal, obese)" at)
if(rc EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "an unknown variant gave: ${err}")
endif()
