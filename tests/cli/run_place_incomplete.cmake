# `likeness place` and `likeness reconstruct` on the mean skull without PART (mandible, nasal-bones,
# left-zygomatic-arch, teeth; the whole skull's placement sets the cut, tests/incomplete_skull.h): place exits
# 0 and writes the dowels it placed, and each method gives a face. Without the mandible place prints the
# landmarks it left out with the reason, and each method says what it left out.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} exited with ${rc}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
# Fails with `what` unless the last run's output matches `pattern`.
function(expect pattern what)
  if(NOT out MATCHES "${pattern}")
    message(FATAL_ERROR "${what}")
  endif()
endfunction()

run("likeness place (whole skull)" ${LIKENESS} place --skull ${SKULL} --out ${OUT}/whole.json)
run("the cut" ${CUT} ${SKULL} ${OUT}/whole.json ${PART} ${OUT}/cut.ply)
run("likeness place (no ${PART})" ${LIKENESS} place --skull ${OUT}/cut.ply --out ${OUT}/cut.json)
set(mandible FALSE)
if(PART STREQUAL "mandible")
  set(mandible TRUE)
  expect("not placed: [^\n]*beneath-chin \\(no mandible under the front of the skull\\)"
         "place does not say that beneath-chin was not placed, and why")
  expect("gonion-l \\(depends on beneath-chin\\)"
         "place does not say that gonion-l depends on beneath-chin")
  expect("wrote 24 dowels to"
         "place did not write the 24 dowels the bone allows")
endif()
string(REPLACE "," ";" methods "${METHODS}")
foreach(method IN LISTS methods)
  run("likeness reconstruct --method ${method}" ${LIKENESS} reconstruct --skull ${OUT}/cut.ply
      --dowels ${OUT}/cut.json --method ${method} --variants normal --out ${OUT}/${method}.ply)
  if(NOT EXISTS ${OUT}/${method}.ply)
    message(FATAL_ERROR "reconstruct --method ${method} wrote no face")
  endif()
  if(NOT mandible)
    continue()
  endif()
  expect("no dowel for 8 of rhine's landmarks \\([^)]*\\): lower-lip-margin, chin-lip-fold, mental-eminence, beneath-chin"
         "reconstruct --method ${method} does not say which landmarks have no dowel")
  file(READ ${OUT}/${method}-report.json report)
  string(JSON missing LENGTH "${report}" missing_landmarks)
  if(NOT missing EQUAL 8)
    message(FATAL_ERROR "the ${method} report lists ${missing} missing landmarks, not 8")
  endif()
  if(method STREQUAL "template-free")
    expect("left out: the network triangles at [^\n]*beneath-chin"
           "the template-free method does not say which network triangles it left out")
  elseif(method STREQUAL "cylinder")
    expect("up from the upper teeth \\(no chin dowel\\)" "the cylinder method does not say that the upper teeth set up")
  endif()
endforeach()
