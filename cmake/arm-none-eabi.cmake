# Cross toolchain for bare-metal Cortex-M with Debian's gcc-arm-none-eabi.
# The core is chosen with COGRASP_CORTEX (m7 with double-precision FPU, m4 with single-precision FPU,
# m4-soft: no FPU, soft-float ABI, used to prove the controller needs no floating point at all).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_AR arm-none-eabi-ar)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy)
set(CMAKE_NM arm-none-eabi-nm)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(COGRASP_CORTEX "m7" CACHE STRING "Cortex-M core: m7, m4 or m4-soft")
if(COGRASP_CORTEX STREQUAL "m7")
  set(_cpu "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
elseif(COGRASP_CORTEX STREQUAL "m4")
  set(_cpu "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
elseif(COGRASP_CORTEX STREQUAL "m4-soft")
  set(_cpu "-mcpu=cortex-m4 -mthumb -mfloat-abi=soft")
else()
  message(FATAL_ERROR "COGRASP_CORTEX must be m7, m4 or m4-soft, got '${COGRASP_CORTEX}'")
endif()

set(CMAKE_C_FLAGS_INIT "${_cpu} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${_cpu} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${_cpu}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${_cpu} -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
