# The `cograsp` program: one subcommand per job, each a thin layer over the libraries below. It
# stands above every other folder, and nothing includes it.
add_executable(cograsp main.cpp cmd_model.cpp cmd_check.cpp cmd_plan.cpp cmd_verify.cpp cmd_table.cpp cmd_sil.cpp cmd_sweep.cpp
                       cmd_replay.cpp cmd_bus_budget.cpp cmd_can_sim.cpp cmd_bus.cpp bus_description.cpp plots.cpp bus_config.cpp replay_check.cpp
                       error_boundary.cpp output_directory.cpp)
target_link_libraries(cograsp PRIVATE cograsp_planner cograsp_table_compiler cograsp_sil cograsp_campaign cograsp_can_budget cograsp_can_sim
                      CLI11::CLI11 yaml-cpp cograsp_warnings)
target_compile_definitions(cograsp PRIVATE COGRASP_VERSION="${PROJECT_VERSION}"
                                           COGRASP_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
set_target_properties(cograsp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
