# The SIL bench: the SUNDIALS plant and the lockstep loop around the firmware's controller.
find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS arkode nvecserial)
add_library(cograsp_sim_plant STATIC plant/plant.cpp plant/plant_dynamics.cpp plant/integrator.cpp plant/reduced_newton_solver.cpp
                                     plant/state_vector_ops.cpp plant/stage_newton_solver.cpp)
target_link_libraries(cograsp_sim_plant PUBLIC cograsp_firmware_headers SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
                      PRIVATE cograsp_warnings)
add_library(cograsp_sil STATIC bench/sil_bench.cpp bench/initial_state.cpp bench/sensor_models.cpp bench/sil_summary.cpp)
target_link_libraries(cograsp_sil PUBLIC cograsp_sim_plant cograsp_controller_setup cograsp_firmware_replay PRIVATE cograsp_warnings)

# Robustness campaigns: many seeded SIL runs of one plan, sharded, merged, summarised.
find_package(Threads REQUIRED)
add_library(cograsp_campaign STATIC campaign/uncertainties.cpp campaign/campaign.cpp campaign/campaign_files.cpp
                                    campaign/campaign_summary.cpp)
target_link_libraries(cograsp_campaign PUBLIC cograsp_sil Threads::Threads PRIVATE cograsp_warnings)
