# The firmware where it runs: symbol checks of the cross builds and host-vs-qemu test vectors.
add_executable(arith_vectors_host arith_vectors_main.cpp vector_table.cpp)
target_link_libraries(arith_vectors_host PRIVATE cograsp_firmware_model cograsp_tables_reader cograsp_warnings)

# vector_table.cpp is generated and committed (the cross build has no host tools): it must be what
# the table builder makes today.
add_test(NAME firmware.vector_table_is_current
         COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:table_seeds> -DCOMMITTED=${CMAKE_CURRENT_SOURCE_DIR}/vector_table.cpp
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/vector_table.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/check_vector_table.cmake)
set_tests_properties(firmware.vector_table_is_current PROPERTIES LABELS unit)

foreach(core IN LISTS COGRASP_CORES)
  set(dir ${COGRASP_FIRMWARE_DIR_${core}})
  set(soft OFF)
  if(core STREQUAL "m4-soft")
    set(soft ON)
  endif()
  add_test(NAME firmware.symbols_${core}
           COMMAND ${CMAKE_COMMAND} -DNM=${COGRASP_ARM_NM} -DSOFT_FLOAT=${soft}
                   "-DFILES=${dir}/firmware/libcograsp_firmware_model.a|${dir}/tables/libcograsp_tables_reader.a|${dir}/firmware/libcograsp_firmware_control.a|${dir}/firmware/libcograsp_firmware_replay.a|${dir}/hal/can/libcograsp_can_protocol.a|${dir}/firmware/targets/arith_vectors.elf|${dir}/firmware/targets/controller_replay.elf"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
  set_tests_properties(firmware.symbols_${core} PROPERTIES LABELS unit)
endforeach()

set(canary ${COGRASP_FIRMWARE_DIR_m4-soft}/firmware/targets/CMakeFiles/symbol_check_canary.dir/__/__/tests/firmware/symbol_check_canary.cpp.obj)
add_test(NAME firmware.symbols_canary_is_flagged
         COMMAND ${CMAKE_COMMAND} -DNM=${COGRASP_ARM_NM} -DSOFT_FLOAT=ON -DEXPECT_FAIL=ON -DFILES=${canary}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
set_tests_properties(firmware.symbols_canary_is_flagged PROPERTIES LABELS unit)

foreach(pair "m7;mps2-an500" "m4;mps2-an386" "m4-soft;mps2-an386")
  list(GET pair 0 core)
  list(GET pair 1 machine)
  add_test(NAME qemu.arith_vectors_${core}
           COMMAND ${CMAKE_COMMAND} -DHOST=$<TARGET_FILE:arith_vectors_host> -DQEMU=${COGRASP_QEMU_ARM} -DMACHINE=${machine}
                   -DIMAGE=${COGRASP_FIRMWARE_DIR_${core}}/firmware/targets/arith_vectors.elf -DEXPECT_SETS=14
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_vectors.cmake)
  set_tests_properties(qemu.arith_vectors_${core} PROPERTIES LABELS qemu TIMEOUT 180)
endforeach()

# The controller image replays the SIL recording the host build made (cmake/firmware_cross_builds.cmake)
# and must command the drives exactly as the host build does; its timing feeds the budget report.
foreach(pair "m7;mps2-an500" "m4;mps2-an386" "m4-soft;mps2-an386")
  list(GET pair 0 core)
  list(GET pair 1 machine)
  add_test(NAME qemu.controller_replay_${core}
           COMMAND ${CMAKE_COMMAND} -DCOGRASP=$<TARGET_FILE:cograsp> -DQEMU=${COGRASP_QEMU_ARM} -DMACHINE=${machine}
                   -DRECORDING=${COGRASP_REPLAY_DIR}/sil/replay.bin -DTABLE=${COGRASP_REPLAY_DIR}/plan/table.bin
                   -DIMAGE=${COGRASP_FIRMWARE_DIR_${core}}/firmware/targets/controller_replay.elf
                   -DTIMING=${CMAKE_BINARY_DIR}/budget/image_${core}.txt
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_replay.cmake)
  set_tests_properties(qemu.controller_replay_${core} PROPERTIES LABELS qemu TIMEOUT 180
                       FIXTURES_SETUP image_timing_${core})
endforeach()

# The budget report on the M7 image (scripts/budget.py, named in the README): CPU, stack, memory and
# the CAN bus time against firmware/targets/mps2/budget_m7.json; and on limits it cannot meet, where
# it must fail and name them.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME budget.report_m7 COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/budget.py ${CMAKE_BINARY_DIR}
                                       --json ${CMAKE_BINARY_DIR}/budget/budget_m7.json)
set_tests_properties(budget.report_m7 PROPERTIES LABELS qemu TIMEOUT 300)
add_test(NAME budget.report_fails_over_limit
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${Python3_EXECUTABLE}
                 "-DARGS=${PROJECT_SOURCE_DIR}/scripts/budget.py|${CMAKE_BINARY_DIR}|--limits|${PROJECT_SOURCE_DIR}/tests/data/budget_too_tight.json|--host-cycles|1000"
                 -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=budget: OVER: stack, worst path \\(B\\), CAN bus time"
                 -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.cmake)
set_tests_properties(budget.report_fails_over_limit PROPERTIES LABELS qemu TIMEOUT 300)

# The comparison itself on the failing side: two empty outputs are equal, and must not pass.
add_test(NAME firmware.compare_vectors_refuses_empty_outputs
         COMMAND ${CMAKE_COMMAND} -DHOST=/bin/true -DQEMU=/bin/true -DMACHINE=none -DIMAGE=none -DEXPECT_SETS=14
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_vectors.cmake)
set_tests_properties(firmware.compare_vectors_refuses_empty_outputs PROPERTIES LABELS unit WILL_FAIL TRUE)
