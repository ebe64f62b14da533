# Host side: input files, the robot description, the task model, the planner, the controller setup.
add_library(cograsp_io STATIC io/yaml_reader.cpp io/files.cpp io/number_text.cpp)
target_link_libraries(cograsp_io PUBLIC cograsp_firmware_headers yaml-cpp PRIVATE cograsp_warnings)

add_library(cograsp_robot STATIC robot/load_urdf.cpp robot/drive_file.cpp robot/robot_description.cpp
                                 robot/rigid_body.cpp robot/model_report.cpp robot/any_chain.cpp robot/urdf_syntax.cpp)
target_link_libraries(cograsp_robot PUBLIC cograsp_io cograsp_firmware_headers nlohmann_json::nlohmann_json Eigen3::Eigen
                                    PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge tinyxml cograsp_warnings)

add_library(cograsp_task STATIC math/so3.cpp path/quintic_spline.cpp path/object_path.cpp scenario/load_scenario.cpp scenario/fields.cpp scenario/robot_setup.cpp scenario/joint_scenario.cpp scenario/joint_limits.cpp scenario/waypoints_file.cpp
                                task/grasp.cpp task/robot_kinematics.cpp task/coefficients.cpp task/task_model.cpp task/check_report.cpp task/task_inertia.cpp task/grasp_force_profile.cpp
                                task/contact_loop.cpp task/admittance_choice.cpp)
target_link_libraries(cograsp_task PUBLIC cograsp_robot Eigen3::Eigen PRIVATE cograsp_warnings)

add_library(cograsp_planner STATIC planner/problem.cpp planner/segment.cpp planner/segment_cruise.cpp planner/segment_phased_start.cpp planner/jerk_phases.cpp planner/segment_check.cpp planner/cubic_fan.cpp
                                   planner/safety_ranking.cpp planner/dp3.cpp planner/task_problem.cpp
                                   planner/reachability.cpp planner/joint_problem.cpp planner/path_fit.cpp planner/plan_task.cpp
                                   planner/plan.cpp planner/plan_dir.cpp planner/verify.cpp planner/robot_limits.cpp
                                   planner/joint_check_report.cpp planner/refine.cpp
                                   planner/refine_step.cpp planner/refine_ends.cpp planner/smoothness.cpp planner/sampled_trajectory.cpp planner/joint_trajectory_export.cpp planner/plan_grasp_force.cpp planner/plan_admittance.cpp
                                   planner/freed_memory.cpp
                                   planner/huge_pages.cpp)
target_link_libraries(cograsp_planner PUBLIC cograsp_task nlohmann_json::nlohmann_json PRIVATE PkgConfig::CLP cograsp_warnings)

# The controller's configuration from a scenario (host): for tests, the SIL bench and the image.
add_library(cograsp_controller_setup STATIC control/controller_setup.cpp control/table_refusal.cpp)
target_link_libraries(cograsp_controller_setup PUBLIC cograsp_planner cograsp_firmware_control PRIVATE cograsp_warnings)
