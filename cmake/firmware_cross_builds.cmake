# The Cortex-M builds of the firmware, made as part of the host build so that one ctest run checks
# them (symbol checks, qemu runs). Each is a separate CMake tree with cmake/arm-none-eabi.cmake.
include(ExternalProject)
find_program(COGRASP_ARM_GXX arm-none-eabi-g++)
find_program(COGRASP_ARM_NM arm-none-eabi-nm)
find_program(COGRASP_QEMU_ARM qemu-system-arm)
if(NOT COGRASP_ARM_GXX OR NOT COGRASP_ARM_NM OR NOT COGRASP_QEMU_ARM)
  message(FATAL_ERROR "arm-none-eabi-g++, arm-none-eabi-nm and qemu-system-arm are needed (./scripts/setup.sh installs them)")
endif()

# The data the controller replay image links in (firmware/targets): the paper's moderate scenario
# planned, compiled to a table and run in the SIL bench with its cycles recorded.
set(COGRASP_REPLAY_DIR ${PROJECT_BINARY_DIR}/replay)
set(COGRASP_REPLAY_SCENARIO ${PROJECT_SOURCE_DIR}/examples/paper_moderate.yaml)
add_custom_command(
  OUTPUT ${COGRASP_REPLAY_DIR}/plan/table.bin ${COGRASP_REPLAY_DIR}/sil/replay.bin
  COMMAND ${CMAKE_COMMAND} -E make_directory ${COGRASP_REPLAY_DIR}
  COMMAND ${CMAKE_COMMAND} -DCOGRASP=$<TARGET_FILE:cograsp> -DSCENARIO=${COGRASP_REPLAY_SCENARIO} -DDIR=${COGRASP_REPLAY_DIR}
          -P ${PROJECT_SOURCE_DIR}/cmake/record_replay.cmake
  DEPENDS cograsp ${COGRASP_REPLAY_SCENARIO} ${PROJECT_SOURCE_DIR}/cmake/record_replay.cmake
  COMMENT "Recording the moderate paper scenario in the SIL bench for the replay images"
  VERBATIM)
add_custom_target(replay_recording DEPENDS ${COGRASP_REPLAY_DIR}/plan/table.bin ${COGRASP_REPLAY_DIR}/sil/replay.bin)

set(COGRASP_CORES m7 m4 m4-soft)
foreach(core IN LISTS COGRASP_CORES)
  ExternalProject_Add(firmware_${core}
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${PROJECT_BINARY_DIR}/firmware-${core}
    CMAKE_GENERATOR Ninja
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/arm-none-eabi.cmake -DCOGRASP_CORTEX=${core}
               -DCMAKE_BUILD_TYPE=Release -DCOGRASP_REPLAY_TABLE=${COGRASP_REPLAY_DIR}/plan/table.bin
               -DCOGRASP_REPLAY_RECORDING=${COGRASP_REPLAY_DIR}/sil/replay.bin
    DEPENDS replay_recording
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON)
  set(COGRASP_FIRMWARE_DIR_${core} ${PROJECT_BINARY_DIR}/firmware-${core})
endforeach()
