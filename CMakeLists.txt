cmake_minimum_required(VERSION 3.25)
project(cograsp VERSION 0.1.0 DESCRIPTION "Time-optimal cooperative grasping: planner, tables, firmware, HAL, SIL"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(cmake/warnings.cmake)

if(NOT CMAKE_CROSSCOMPILING)
  # The host libraries also go into the Python module (a shared object); without interposition the
  # code is what the executables had as position-independent executables.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

# The firmware's generic code is header-only and included as "firmware/...", "hal/...", etc.
add_library(cograsp_firmware_headers INTERFACE)
target_include_directories(cograsp_firmware_headers INTERFACE ${PROJECT_SOURCE_DIR})

if(CMAKE_CROSSCOMPILING)
  # Each object's stack use and call graph (<object>.ci) for the worst-case stack depth
  # (scripts/stack_depth.py); it does not change the code.
  add_compile_options(-fcallgraph-info=su)
endif()

add_subdirectory(tables)
add_subdirectory(firmware)
add_subdirectory(hal/can)

if(CMAKE_CROSSCOMPILING)
  # A cross build (cmake/arm-none-eabi.cmake) makes only the controller's objects and images.
  return()
endif()

option(COGRASP_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
if(COGRASP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # GCC 12 reports false "maybe uninitialized" inside libstdc++ (std::regex, std::function) once the
  # sanitizers' instrumentation changes inlining; the release build keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)

# The host CLI lands at <build>/cograsp (build/host/cograsp for the default preset).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_subdirectory(planner_host)
add_subdirectory(tables/compiler)
add_subdirectory(sim)
add_subdirectory(app)
# The Python module needs an uninstrumented interpreter to load it, so the sanitizer tree has none.
if(COGRASP_SANITIZE)
  set(COGRASP_PYTHON_DEFAULT OFF)
else()
  set(COGRASP_PYTHON_DEFAULT ON)
endif()
option(COGRASP_PYTHON "Build the Python module (pybind11) into <build>/python" ${COGRASP_PYTHON_DEFAULT})
if(COGRASP_PYTHON)
  add_subdirectory(python)
endif()
option(COGRASP_CROSS "Also build the Cortex-M firmware trees (symbol checks, qemu tests)" ON)
if(COGRASP_CROSS)
  include(cmake/firmware_cross_builds.cmake)
endif()

enable_testing()
add_subdirectory(tests)
