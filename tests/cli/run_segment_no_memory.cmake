# Runs `likeness segment` on a plausible 1024 x 1024 x 256 volume (a sparse 256 MiB data file) with the
# address space capped at 600 MB: the CLI must say plainly that memory ran out, in one line, exit 1.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(WRITE ${OUT}/big.nhdr "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1024 1024 256\nencoding: raw\ndata file: big.raw\n")
execute_process(COMMAND truncate -s 268435456 ${OUT}/big.raw RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cannot make the sparse data file")
endif()
execute_process(COMMAND sh -c "ulimit -v 600000 && exec \"$0\" -q segment --ct \"$1\" --bone 300 --skull \"$2\""
                        ${LIKENESS} ${OUT}/big.nhdr ${OUT}/skull.ply
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCHALL "\n" lines "${err}")
list(LENGTH lines n)
if(NOT rc EQUAL 1 OR NOT n EQUAL 1 OR NOT err MATCHES "^likeness: error: not enough memory to ")
  message(FATAL_ERROR "exit ${rc}, stderr '${err}'")
endif()
file(REMOVE_RECURSE ${OUT})
