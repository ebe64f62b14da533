# Benchmarks are built with the host build and run by hand or by `cograsp bench`, never by ctest.
add_executable(model_bench model_bench.cpp)
target_link_libraries(model_bench PRIVATE cograsp_robot cograsp_firmware_model cograsp_test_support benchmark::benchmark cograsp_warnings)
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE cograsp_planner cograsp_test_support benchmark::benchmark cograsp_warnings)
add_executable(table_bench table_bench.cpp)
target_link_libraries(table_bench PRIVATE cograsp_table_compiler cograsp_test_support benchmark::benchmark cograsp_warnings)
add_executable(controller_bench controller_bench.cpp)
target_link_libraries(controller_bench PRIVATE cograsp_controller_setup cograsp_table_compiler cograsp_test_support benchmark::benchmark cograsp_warnings)
