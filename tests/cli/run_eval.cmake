# Runs `likeness eval` on two concentric cubes written here (half-sizes 10 and 12 mm): every point of the
# inner cube is exactly 2 mm from the outer one, so truth -> reconstruction is 2 mm in every statistic.
# Then the JSON form, the heat map, and the one-line errors for a missing file and bad landmarks.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
function(write_cube path a)
  set(m "-${a}")
  file(WRITE ${path} "v ${m} ${m} ${m}\nv ${a} ${m} ${m}\nv ${a} ${a} ${m}\nv ${m} ${a} ${m}\n"
                     "v ${m} ${m} ${a}\nv ${a} ${m} ${a}\nv ${a} ${a} ${a}\nv ${m} ${a} ${a}\n"
                     "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                     "f 4 8 7\nf 4 7 3\nf 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\n")
endfunction()
write_cube(${OUT}/truth.obj 10)
write_cube(${OUT}/recon.obj 12)

execute_process(COMMAND ${LIKENESS} eval --truth ${OUT}/truth.obj --recon ${OUT}/recon.obj
                        --heatmap ${OUT}/heat.ply
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "likeness eval exited with ${rc}")
endif()
if(NOT out MATCHES "region: all: whole surfaces compared \\(no landmarks given\\)")
  message(FATAL_ERROR "the output does not say that whole surfaces were compared")
endif()
if(NOT out MATCHES "all +truth->recon +[0-9.]+ +2\\.000 +2\\.000 +2\\.000 +2\\.000 +2\\.000 +100\\.0% +100\\.0% +\\+2\\.000")
  message(FATAL_ERROR "truth -> reconstruction is not 2 mm everywhere")
endif()
file(READ ${OUT}/heat.ply heat LIMIT 400)
if(NOT heat MATCHES "property uchar red")
  message(FATAL_ERROR "the heat map has no vertex colours")
endif()

execute_process(COMMAND ${LIKENESS} eval --truth ${OUT}/truth.obj --recon ${OUT}/recon.obj --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "likeness eval --json exited with ${rc}: ${err}")
endif()
string(JSON format GET "${out}" format)
string(JSON mean GET "${out}" regions 0 truth_to_reconstruction mean_abs_mm)
string(JSON within GET "${out}" regions 0 truth_to_reconstruction within_5mm)
if(NOT format STREQUAL "likeness-eval/1" OR mean LESS 1.999999 OR mean GREATER 2.000001 OR NOT within EQUAL 1)
  message(FATAL_ERROR "unexpected JSON: ${out}")
endif()

# Errors: one line on stderr naming the file, exit status 1.
include(${CMAKE_CURRENT_LIST_DIR}/expect_error.cmake)
expect_error("missing mesh" "^likeness: error: .*missing\\.obj" eval --truth ${OUT}/missing.obj --recon ${OUT}/recon.obj)
file(WRITE ${OUT}/few.json "{\"format\": \"likeness-dowels/1\", \"units\": \"mm\", \"dowels\": [{\"name\": \"nasion\", \"position\": [0, 0, 10]}]}")
expect_error("landmarks missing" "few\\.json.*missing landmarks.*supraglabella" eval --truth ${OUT}/truth.obj
             --recon ${OUT}/recon.obj --dowels ${OUT}/few.json)
expect_error("face without landmarks" "--dowels" eval --truth ${OUT}/truth.obj --recon ${OUT}/recon.obj --region face)
file(WRITE ${OUT}/broken.json "{\"format\": \"likeness-dowels/1\", \"dowels\": [{\"name\": \"nasion\"}]}")
expect_error("dowel without position" "broken\\.json: dowel 0 .*position" eval --truth ${OUT}/truth.obj
             --recon ${OUT}/recon.obj --dowels ${OUT}/broken.json --region all)

# Seed 000's Table I measures: arch dowels 0.5 mm inside the inner cube's sides, pointing out: the skull
# measures 19 mm across, the truth (the inner cube) 20 mm, the reconstruction (the outer cube) 24 mm.
file(WRITE ${OUT}/arches.json "{\"format\": \"likeness-dowels/1\", \"units\": \"mm\", \"dowels\": ["
           "{\"name\": \"zygomatic-arch-l\", \"position\": [9.5, 1, 2], \"direction\": [1, 0, 0]},"
           "{\"name\": \"zygomatic-arch-r\", \"position\": [-9.5, 1, 2], \"direction\": [-1, 0, 0]}]}")
execute_process(COMMAND ${LIKENESS} eval --truth ${OUT}/truth.obj --recon ${OUT}/recon.obj --dowels ${OUT}/arches.json
                        --region all
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "bizygomatic breadth +zygomatic-arch-l – zygomatic-arch-r: skull 19\\.0, reconstruction 24\\.0, truth 20\\.0")
  message(FATAL_ERROR "the Table I bizygomatic breadth is not 19 / 24 / 20 mm")
endif()
