# Runs `likeness segment` on a MetaImage whose data file holds 8 bytes more than its DimSize needs: the
# volume is read (the bone threshold finds the bright voxel) with one warning naming the ignored bytes.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
file(WRITE ${OUT}/v.mhd "NDims = 3\nDimSize = 3 3 3\nElementType = MET_UCHAR\nElementDataFile = v.raw\n")
string(REPEAT "0" 13 before)
string(REPEAT "0" 13 after)
file(WRITE ${OUT}/v.raw "${before}~${after}trailing")  # 27 voxels, the centre one bright, then 8 bytes
execute_process(COMMAND ${LIKENESS} segment --ct ${OUT}/v.mhd --bone 100 --skull ${OUT}/skull.ply
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "warning: [^\n]*v.raw: 8 bytes after the 27 bytes of voxel data are ignored")
  message(FATAL_ERROR "exit ${rc}, stderr '${err}'")
endif()
file(REMOVE_RECURSE ${OUT})
