# Images for the MPS2 boards qemu emulates: the controller replay image and the test vectors.
add_library(cograsp_mps2_runtime STATIC mps2/startup.cpp mps2/semihosting.cpp mps2/calibration.cpp)
target_link_libraries(cograsp_mps2_runtime PUBLIC cograsp_firmware_headers PRIVATE cograsp_warnings)

function(cograsp_mps2_image name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE cograsp_mps2_runtime cograsp_firmware_model cograsp_warnings)
  target_link_options(${name} PRIVATE -nostartfiles -specs=nosys.specs -T${CMAKE_CURRENT_SOURCE_DIR}/mps2/mps2.ld
                      -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map -Wl,--no-warn-rwx-segments)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2/mps2.ld)
endfunction()

cograsp_mps2_image(arith_vectors ${PROJECT_SOURCE_DIR}/tests/firmware/arith_vectors_main.cpp
                   ${PROJECT_SOURCE_DIR}/tests/firmware/vector_table.cpp)
target_link_libraries(arith_vectors PRIVATE cograsp_tables_reader)

# A deliberately bad object for the symbol checker's negative control: it must be flagged.
add_library(symbol_check_canary OBJECT ${PROJECT_SOURCE_DIR}/tests/firmware/symbol_check_canary.cpp)

# The controller image: the replay runner over the controller, with the table and the SIL recording
# (made by the host build, cmake/firmware_cross_builds.cmake) linked in as const data.
if(COGRASP_REPLAY_TABLE AND COGRASP_REPLAY_RECORDING)
  enable_language(ASM)
  configure_file(mps2/replay_data.S.in ${CMAKE_CURRENT_BINARY_DIR}/replay_data.S @ONLY)
  set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/replay_data.S PROPERTIES
                              OBJECT_DEPENDS "${COGRASP_REPLAY_TABLE};${COGRASP_REPLAY_RECORDING}")
  cograsp_mps2_image(controller_replay controller_replay.cpp ${CMAKE_CURRENT_BINARY_DIR}/replay_data.S)
  target_link_libraries(controller_replay PRIVATE cograsp_firmware_replay)
endif()

# The cycle's parts timed one by one on the same data (a profile for the budget report).
if(COGRASP_REPLAY_TABLE AND COGRASP_REPLAY_RECORDING)
  cograsp_mps2_image(cycle_profile cycle_profile.cpp ${CMAKE_CURRENT_BINARY_DIR}/replay_data.S)
  target_link_libraries(cycle_profile PRIVATE cograsp_firmware_replay)
endif()
