# Runs `likeness grow` and `likeness weights transfer` on the demo head (written here by `likeness demo`):
# automatic weights with an interpenetration check, saving weights and landmarks, growing back with the
# saved weights, transferring the weights onto the same mesh, growth from the Riolo atlas, and the
# one-line errors.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
foreach(mesh head:48 other:50)
  string(REPLACE ":" ";" mesh ${mesh})
  list(GET mesh 0 name)
  list(GET mesh 1 samples)
  execute_process(COMMAND ${LIKENESS} -q demo --out ${OUT}/${name}.ply --samples ${samples} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "likeness demo exited with ${rc}")
  endif()
endforeach()

function(run what)
  execute_process(COMMAND ${LIKENESS} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: exit ${rc}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
function(expect needle)
  string(FIND "${out}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the output lacks '${needle}'")
  endif()
endfunction()

# Three landmarks whose keyframes move them by 2 mm along x, y and z between 6 and 12 years.
file(WRITE ${OUT}/landmarks.json [[
{"format": "likeness-growth-landmarks/1", "units": "mm", "age_units": "years", "landmarks": [
 {"name": "a", "vertex": 100, "keyframes": [{"age": 6, "position": [0, 0, 0]}, {"age": 12, "position": [2, 0, 0]}]},
 {"name": "b", "vertex": 1000, "keyframes": [{"age": 6, "position": [0, 0, 0]}, {"age": 12, "position": [0, 2, 0]}]},
 {"name": "c", "vertex": 2000, "radius_mm": 30, "keyframes": [{"age": 6, "position": [0, 0, 0]}, {"age": 12, "position": [0, 0, 2]}]}]}
]])
run("grow with automatic weights" grow --mesh ${OUT}/head.ply --landmarks ${OUT}/landmarks.json --auto-weights 60
    --from-age 6 --to-age 12 --out ${OUT}/grown.ply --check-interpenetration --weights-out ${OUT}/weights.json
    --landmarks-out ${OUT}/grown-landmarks.json)
expect("growing from 6 to 12 years (forwards), 3 landmarks, linear interpolation")
expect("weights: automatic, radius 60 mm, wendland falloff")
expect("interpenetration: 0 crossing face pairs (0 faces), 0 vertices crossed")
if(NOT out MATCHES "c +keyframes +2\\.000")
  message(FATAL_ERROR "landmark c does not report its 2 mm growth vector")
endif()
foreach(f grown.ply weights.json grown-landmarks.json)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "grow did not write ${f}")
  endif()
endforeach()
file(READ ${OUT}/weights.json w)
string(JSON format GET "${w}" format)
string(JSON layers LENGTH "${w}" layers)
if(NOT format STREQUAL "likeness-growth-weights/1" OR NOT layers EQUAL 3)
  message(FATAL_ERROR "unexpected weights file")
endif()

run("grow backwards with the saved weights" grow --mesh ${OUT}/grown.ply --landmarks ${OUT}/grown-landmarks.json
    --weights ${OUT}/weights.json --from-age 12 --to-age 6 --interpolation smooth --out ${OUT}/back.obj
    --prevent-interpenetration 4)
expect("growing from 12 to 6 years (backwards), 3 landmarks, smooth interpolation")
expect("prevention: 4 sub-steps, 0 vertices frozen")

run("transfer onto the same mesh" weights transfer --from ${OUT}/head.ply ${OUT}/weights.json --to ${OUT}/head.ply
    --out ${OUT}/transferred.json)
expect("coverage: 100.00 %")
expect("surface residual: 0.000 mm RMS")

# Growth from ages alone: atlas landmarks with a single keyframe; their targets come from Riolo's figures.
file(WRITE ${OUT}/atlas-landmarks.json [[
{"format": "likeness-growth-landmarks/1", "landmarks": [
 {"name": "sella", "vertex": 10, "keyframes": [{"age": 8, "position": [0, 0, 0]}]},
 {"name": "nasion", "vertex": 500, "keyframes": [{"age": 8, "position": [0, 0, 0]}]},
 {"name": "menton", "vertex": 900, "keyframes": [{"age": 8, "position": [0, 0, 0]}]},
 {"name": "gonion-l", "vertex": 1300, "keyframes": [{"age": 8, "position": [0, 0, 0]}]},
 {"name": "gonion-r", "vertex": 1700, "keyframes": [{"age": 8, "position": [0, 0, 0]}]},
 {"name": "bregma", "vertex": 2200, "keyframes": [{"age": 8, "position": [0, 0, 0]}]}]}
]])
run("grow from the atlas" grow --mesh ${OUT}/head.ply --landmarks ${OUT}/atlas-landmarks.json --auto-weights 80
    --linear-precision --from-age 8 --to-age 14 --atlas riolo:female --out ${OUT}/atlas.ply)
expect("atlas: riolo")
expect("moving least squares")
if(NOT out MATCHES "ME-N +menton +nasion +ratio 1\\.1[0-9]+" OR NOT out MATCHES "bregma +similarity")
  message(FATAL_ERROR "the atlas pairs or the similarity for bregma are not reported")
endif()

# Errors: one line on stderr naming the file or option, exit status 1.
include(${CMAKE_CURRENT_LIST_DIR}/expect_error.cmake)
set(common --mesh ${OUT}/head.ply --from-age 6 --to-age 12 --out ${OUT}/x.ply)
expect_error("no weights" "give either --weights W or --auto-weights" grow --landmarks ${OUT}/landmarks.json ${common})
expect_error("one keyframe without an atlas" "atlas-landmarks\\.json: landmark 'sella' has one keyframe"
             grow --landmarks ${OUT}/atlas-landmarks.json --auto-weights 50 ${common})
expect_error("unknown atlas" "--atlas bolton:male: no atlas 'bolton'"
             grow --landmarks ${OUT}/landmarks.json --auto-weights 50 --atlas bolton:male ${common})
expect_error("atlas age" "covers ages 6.* to 16.*not 20" grow --mesh ${OUT}/head.ply --from-age 8 --to-age 20 --out ${OUT}/x.ply
             --landmarks ${OUT}/atlas-landmarks.json --auto-weights 50 --atlas riolo:male)
file(WRITE ${OUT}/outside.json [[
{"format": "likeness-growth-landmarks/1", "landmarks": [
 {"name": "far", "vertex": 99999999, "keyframes": [{"age": 6, "position": [0, 0, 0]}, {"age": 12, "position": [1, 0, 0]}]}]}
]])
expect_error("vertex outside" "outside\\.json: landmark 'far': vertex 99999999 is outside the mesh"
             grow --landmarks ${OUT}/outside.json --auto-weights 50 ${common})
expect_error("weights for another mesh" "transferred\\.json: weights for 2305 vertices, .*other\\.ply has"
             grow --landmarks ${OUT}/landmarks.json --weights ${OUT}/transferred.json --mesh ${OUT}/other.ply
             --from-age 6 --to-age 12 --out ${OUT}/x.ply)
file(WRITE ${OUT}/bad-weights.json "{\"format\": \"likeness-growth-weights/1\", \"vertex_count\": 5, \"layers\": [{\"landmark\": \"a\"}]}")
expect_error("bad weights file" "bad-weights\\.json: layer 0 \\('a'\\): missing field 'expansion'"
             weights transfer --from ${OUT}/head.ply ${OUT}/bad-weights.json --to ${OUT}/head.ply --out ${OUT}/y.json)
