include(GoogleTest)

# cograsp_test(<name> SOURCES ... [LIBS ...] [LABELS ...]): one GoogleTest executable, each test case
# registered with ctest and labelled (unit, integration, vm, qemu).
function(cograsp_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} cograsp_test_support GTest::gtest_main cograsp_warnings)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES PROPERTIES LABELS "${T_LABELS}")
endfunction()

add_library(cograsp_test_support INTERFACE)
target_include_directories(cograsp_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cograsp_test_support INTERFACE COGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(cograsp_test_support INTERFACE GTest::gtest)

cograsp_test(model_test
  SOURCES unit/model/kinematics_test.cpp unit/model/dynamics_test.cpp unit/model/lu_solve_test.cpp
          unit/model/fixed_model_test.cpp unit/model/scaling_plan_test.cpp
  LIBS cograsp_robot cograsp_firmware_model Eigen3::Eigen LABELS unit)
cograsp_test(io_test SOURCES unit/io/files_test.cpp unit/io/number_text_test.cpp LIBS cograsp_io LABELS unit)
cograsp_test(num_test
  SOURCES unit/num/fixed_arith_test.cpp unit/num/fixed_math_test.cpp unit/num/proven_intervals_test.cpp
  LIBS cograsp_firmware_headers LABELS unit)
cograsp_test(task_test
  SOURCES unit/task/grasp_test.cpp unit/task/path_test.cpp unit/task/task_model_test.cpp unit/task/scenario_errors_test.cpp
          unit/task/grasp_force_profile_test.cpp unit/task/contact_loop_test.cpp
  LIBS cograsp_task LABELS unit)
cograsp_test(planner_test
  SOURCES unit/planner/dp3_test.cpp unit/planner/paper_plan_test.cpp unit/planner/cubic_fan_test.cpp
          unit/planner/safety_ranking_test.cpp unit/planner/refine_test.cpp unit/planner/joint_trajectory_export_test.cpp
          unit/planner/path_fit_test.cpp unit/planner/joint_count_test.cpp unit/planner/time_scale_test.cpp
          unit/planner/grid_test.cpp unit/planner/smoothness_price_test.cpp unit/planner/huge_pages_test.cpp
          unit/planner/cruise_shapes_test.cpp unit/planner/joint_range_warnings_test.cpp
          unit/planner/segment_check_test.cpp unit/planner/phased_start_test.cpp
  LIBS cograsp_planner LABELS unit)
cograsp_test(tables_test
  SOURCES unit/tables/crc32_test.cpp unit/tables/table_reader_test.cpp unit/tables/plan_table_test.cpp
          unit/tables/table_envelope_test.cpp unit/tables/table_compiler_test.cpp
  LIBS cograsp_table_compiler LABELS unit)
cograsp_test(control_test
  SOURCES unit/control/admittance_test.cpp unit/control/replay_test.cpp unit/control/grasp_force_test.cpp unit/control/position_loop_test.cpp
          unit/control/admittance_auto_test.cpp
  LIBS cograsp_controller_setup cograsp_table_compiler cograsp_firmware_replay LABELS unit)
cograsp_test(sim_test
  SOURCES unit/sim/plant_test.cpp unit/sim/reduced_newton_solver_test.cpp unit/sim/stage_newton_solver_test.cpp unit/sim/campaign_test.cpp
  LIBS cograsp_sil cograsp_campaign LABELS unit)
cograsp_test(hal_test
  SOURCES unit/hal/bus_time_test.cpp unit/hal/cia402_test.cpp unit/hal/sdo_test.cpp unit/hal/pdo_test.cpp
          unit/hal/cia402_master_test.cpp unit/hal/can_ft_sensor_test.cpp unit/hal/cia301_wire_test.cpp
          unit/hal/strict_drive_test.cpp unit/hal/eds_test.cpp
  LIBS cograsp_can_budget cograsp_can_sim LABELS unit)
cograsp_test(robot_test
  SOURCES unit/robot/puma560_reference_test.cpp unit/robot/panda_reference_test.cpp unit/robot/urdf_loading_test.cpp unit/robot/drive_file_test.cpp
          unit/robot/fixed_model_hash_test.cpp unit/robot/rigid_body_test.cpp
  LIBS cograsp_robot LABELS unit)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_subdirectory(cli)
# The bad-input campaign (issue 22) against the sanitizer build: a few hundred mutated inputs and
# arguments, each held to the contract (tests/robustness/campaign.py); its verdicts on both sides.
if(COGRASP_SANITIZE)
  add_test(NAME robustness.campaign
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/robustness/campaign.py --cograsp $<TARGET_FILE:cograsp>
                   --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/robustness --jobs 2
                   --report ${CMAKE_CURRENT_BINARY_DIR}/robustness/report.json)
  set_tests_properties(robustness.campaign PROPERTIES LABELS robustness TIMEOUT 900 PROCESSORS 2)
endif()
add_test(NAME robustness.judge COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/robustness/judge_test.py)
set_tests_properties(robustness.judge PROPERTIES LABELS robustness)
add_subdirectory(compile)
if(COGRASP_CROSS)
  add_subdirectory(firmware)
endif()
if(NOT COGRASP_SANITIZE)  # benchmarks are measured in the release tree; the sanitizer tree only tests
  add_subdirectory(bench)
endif()
if(NOT COGRASP_SANITIZE)  # the fuzzer has its own sanitizers; once is enough
  add_subdirectory(fuzz)
endif()

if(NOT COGRASP_SANITIZE)  # once is enough: in the release tree
  add_test(NAME format.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
  set_tests_properties(format.clang_format PROPERTIES LABELS unit)
  # The folder layering of README.md's Layers table, and the check's refusals on two small trees.
  set(layering ${PROJECT_SOURCE_DIR}/scripts/check_layering.py)
  add_test(NAME layering.includes COMMAND Python3::Interpreter ${layering} ${PROJECT_SOURCE_DIR})
  foreach(tree upward_include cyclic_table)
    add_test(NAME layering.refuses_${tree}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=${Python3_EXECUTABLE} "-DARGS=${layering}|${CMAKE_CURRENT_SOURCE_DIR}/data/layering/${tree}"
                     -DEXPECT_EXIT=1 -DEXPECT_OUTPUT=may -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake)
  endforeach()
  # Long algorithms are cut into named phases: no function of the planner, the SIL bench, its
  # campaigns or the Python module is longer than 80 lines; the check refuses one of 85.
  set(length ${PROJECT_SOURCE_DIR}/scripts/check_function_length.py)
  add_test(NAME layering.function_length
           COMMAND Python3::Interpreter ${length} --max-lines 80 ${PROJECT_SOURCE_DIR}/planner_host/planner
                   ${PROJECT_SOURCE_DIR}/sim/bench ${PROJECT_SOURCE_DIR}/sim/campaign ${PROJECT_SOURCE_DIR}/python)
  add_test(NAME layering.refuses_a_long_function
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=${Python3_EXECUTABLE}
                   "-DARGS=${length}|--max-lines|80|${CMAKE_CURRENT_SOURCE_DIR}/data/function_length"
                   "-DEXPECT_OUTPUT=long_function is 85 lines" -DEXPECT_EXIT=1 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_exit.cmake)
  set_tests_properties(layering.includes layering.refuses_upward_include layering.refuses_cyclic_table
                       layering.function_length layering.refuses_a_long_function PROPERTIES LABELS unit)
endif()

# The controller on a whole paper plan and its table (made by the CLI tests' fixtures). One fixture
# only: gtest_discover_tests splits a list value of PROPERTIES, and table_moderate requires
# plan_moderate itself.
add_executable(control_replay_test unit/control/fixed_vs_double_test.cpp unit/control/supervisor_test.cpp
                                   unit/control/control_over_can_test.cpp unit/sim/sil_test.cpp)
target_link_libraries(control_replay_test PRIVATE cograsp_controller_setup cograsp_table_compiler cograsp_sil cograsp_can_sim cograsp_test_support
                      GTest::gtest_main cograsp_warnings)
gtest_discover_tests(control_replay_test DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES
  PROPERTIES LABELS integration ENVIRONMENT COGRASP_PLAN_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/plan_moderate
             FIXTURES_REQUIRED table_moderate)

# verify held against the moderate plan with one limit tightened at a time, and the model hash
# against edited scenarios (the plan and its table made by the CLI tests' fixtures).
add_executable(plan_checks_test unit/planner/verify_limits_test.cpp unit/tables/model_hash_test.cpp
                                unit/tables/gear_deflection_test.cpp)
target_link_libraries(plan_checks_test PRIVATE cograsp_planner cograsp_table_compiler cograsp_controller_setup
                      cograsp_test_support GTest::gtest_main cograsp_warnings)
gtest_discover_tests(plan_checks_test DISCOVERY_MODE PRE_TEST NO_PRETTY_VALUES
  PROPERTIES LABELS integration ENVIRONMENT COGRASP_PLAN_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/plan_moderate
             FIXTURES_REQUIRED table_moderate)

# The CAN HAL end to end on a real Linux CAN stack: a qemu-x86_64 guest with Debian's kernel (this
# machine's own kernel has no CAN). In the release tree only: once is enough.
if(NOT COGRASP_SANITIZE)
  add_executable(can_e2e vm/can_e2e.cpp)
  target_link_libraries(can_e2e PRIVATE cograsp_can_sim cograsp_warnings)
  add_test(NAME vm.can_end_to_end COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vm/run_can_vm.sh $<TARGET_FILE:can_e2e>
                                          ${CMAKE_CURRENT_BINARY_DIR}/vm $<TARGET_FILE:cograsp>)
  set_tests_properties(vm.can_end_to_end PROPERTIES LABELS vm TIMEOUT 200)
endif()

# The Python module with pytest (python3-pytest): against the CLI, the model and its own stub.
if(COGRASP_PYTHON)
  foreach(suite robot joint_plan grasp stub examples install)
    add_test(NAME python.${suite}
             COMMAND ${COGRASP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES LABELS integration ENVIRONMENT
                         "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;COGRASP_CLI=$<TARGET_FILE:cograsp>;COGRASP_BUILD_DIR=${PROJECT_BINARY_DIR};CMAKE_COMMAND=${CMAKE_COMMAND}")
  endforeach()
endif()
