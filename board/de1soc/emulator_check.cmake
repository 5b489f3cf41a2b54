# ctest, with the SDK: maps a simulated sequence with the emulated .aocx and
# with the reference backend, and fails unless the maps are identical.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${LAM}" simulate --out "${WORK}/seq" --scans 120 --seed 3 RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "simulate failed")
endif()
execute_process(COMMAND "${LAM}" map --input "${WORK}/seq" --out "${WORK}/emulator.pcd" --binary "${AOCX}"
                        --device "emulat" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "mapping with the emulator failed")
endif()
execute_process(COMMAND "${LAM}" map --input "${WORK}/seq" --out "${WORK}/reference.pcd" --backend reference
                RESULT_VARIABLE rc)
execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${WORK}/emulator.pcd" "${WORK}/reference.pcd"
                RESULT_VARIABLE differ)
if(rc OR differ)
  message(FATAL_ERROR "the emulated kernels' map differs from the reference map")
endif()
