# The command line as a user meets it: exit codes and messages.
# cograsp_cli_test(<name> EXIT <code> [OUTPUT <regex>] ARGS ...): runs `cograsp ARGS`, expects the
# exit code and (if given) the regex in stdout+stderr.
function(cograsp_cli_test name)
  cmake_parse_arguments(T "" "EXIT;OUTPUT" "ARGS" ${ARGN})
  list(JOIN T_ARGS "|" args)  # ctest would split a ;-list
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:cograsp> "-DARGS=${args}" -DEXPECT_EXIT=${T_EXIT}
                   "-DEXPECT_OUTPUT=${T_OUTPUT}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS integration)
endfunction()

set(robots ${PROJECT_SOURCE_DIR}/examples/robots)
set(qn 0,0.7853981633974483,3.141592653589793,0,0.7853981633974483,0)
cograsp_cli_test(version EXIT 0 OUTPUT "cograsp ${PROJECT_VERSION}" ARGS --version)
cograsp_cli_test(help EXIT 0 OUTPUT "model" ARGS --help)
cograsp_cli_test(no_subcommand EXIT 2 ARGS)
cograsp_cli_test(model_puma_gravity EXIT 0 OUTPUT "\"gravity\": \\[[^]]*31\\.6398"
                 ARGS model ${robots}/puma560.urdf --base base_link --tip flange --q ${qn})
cograsp_cli_test(model_racer3_drives EXIT 0 OUTPUT "\"drives\": true"
                 ARGS model ${robots}/racer3.urdf --base base_link --tip flange --q 0,0.1,0.2,0.3,0.4,0.5
                      --qd 1,1,1,1,1,1 --qdd 1,2,3,4,5,6 --drives ${robots}/racer3.drives.yaml)
cograsp_cli_test(model_missing_file EXIT 2 OUTPUT "nothere.urdf: cannot open"
                 ARGS model nothere.urdf --base a --tip b --q 0)
cograsp_cli_test(model_bad_tip EXIT 2 OUTPUT "<link name=\"hand\">: tip link not found"
                 ARGS model ${robots}/puma560.urdf --base base_link --tip hand --q ${qn})
cograsp_cli_test(model_wrong_q_length EXIT 2 OUTPUT "--q: expected 6 comma-separated values"
                 ARGS model ${robots}/puma560.urdf --base base_link --tip flange --q 0,1)
cograsp_cli_test(model_bad_drive_file EXIT 2 OUTPUT "racer3.drives.yaml.*for robot 'racer3'"
                 ARGS model ${robots}/puma560.urdf --base base_link --tip flange --q ${qn} --drives ${robots}/racer3.drives.yaml)
set(data ${PROJECT_SOURCE_DIR}/tests/data)
cograsp_cli_test(model_malformed_xml EXIT 2 OUTPUT "malformed.urdf:[0-9:]* not a valid URDF"
                 ARGS model ${data}/malformed.urdf --base a --tip a --q 0)
cograsp_cli_test(model_not_one_chain EXIT 2 OUTPUT "tip link is not below base link 'link_3'"
                 ARGS model ${robots}/puma560.urdf --base link_3 --tip link_2 --q 0)
cograsp_cli_test(model_unsupported_joint EXIT 2 OUTPUT "<joint name=\"rail\">: unsupported joint type 'prismatic'"
                 ARGS model ${data}/prismatic.urdf --base base --tip carriage --q 0)
cograsp_cli_test(model_non_positive_drive_value EXIT 2
                 OUTPUT "puma560_zero_inertia.drives.yaml:6: joints.joint_3.rotor_inertia_kg_m2: must be > 0"
                 ARGS model ${robots}/puma560.urdf --base base_link --tip flange --q ${qn}
                      --drives ${data}/puma560_zero_inertia.drives.yaml)
cograsp_cli_test(check_paper_moderate EXIT 0 OUTPUT "scenario paper_moderate .*: OK.*robot left: reachable"
                 ARGS check ${PROJECT_SOURCE_DIR}/examples/paper_moderate.yaml)
cograsp_cli_test(check_paper_fast_json EXIT 0 OUTPUT "\"max_condition_number\""
                 ARGS check ${PROJECT_SOURCE_DIR}/examples/paper_fast.yaml --json)
cograsp_cli_test(check_missing_file EXIT 2 OUTPUT "nothere.yaml: cannot open file" ARGS check nothere.yaml)
cograsp_cli_test(check_not_a_scenario EXIT 2 OUTPUT "racer3.drives.yaml:[0-9]+: robot: unknown key"
                 ARGS check ${robots}/racer3.drives.yaml)
cograsp_cli_test(plan_paper_fast EXIT 0 OUTPUT "paper_fast: t_e = [0-9.]+ s \\(DP3 [0-9.]+ s\\), second-order bound"
                 ARGS plan ${PROJECT_SOURCE_DIR}/examples/paper_fast.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/plan_fast --no-plots)
cograsp_cli_test(plan_missing_scenario EXIT 2 OUTPUT "nothere.yaml: cannot open file"
                 ARGS plan nothere.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/plan_none)
cograsp_cli_test(plan_infeasible EXIT 3 OUTPUT "infeasible: .*at s = 0, cannot leave rest: friction cone at the contact of robot .[a-z]+. \\([0-9.]+ times its limit even at the least demanding speed\\)"
                 ARGS plan ${data}/slippery.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/plan_slippery --no-plots)
# verify re-checks the plan written by plan_paper_fast (ctest runs them in order: FIXTURES).
cograsp_cli_test(verify_paper_fast EXIT 0 OUTPUT "worst use of a limit: [0-9.]+ -> PASS"
                 ARGS verify ${CMAKE_CURRENT_BINARY_DIR}/plan_fast)
set_tests_properties(cli.plan_paper_fast PROPERTIES FIXTURES_SETUP plan_fast)
set_tests_properties(cli.verify_paper_fast PROPERTIES FIXTURES_REQUIRED plan_fast)
# A plan made with jerk limits 1000 times the scenario's breaks the scenario's jerk limits.
cograsp_cli_test(plan_without_jerk_limits EXIT 0 OUTPUT "jerk limits cost"
                 ARGS plan ${PROJECT_SOURCE_DIR}/examples/paper_moderate.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/plan_nojerk
                      --jerk-scale 1000 --no-plots)
cograsp_cli_test(verify_catches_jerk EXIT 1 OUTPUT "jerk of robot .*EXCEEDED.*FAIL"
                 ARGS verify ${CMAKE_CURRENT_BINARY_DIR}/plan_nojerk)
set_tests_properties(cli.plan_without_jerk_limits PROPERTIES FIXTURES_SETUP plan_nojerk)
set_tests_properties(cli.verify_catches_jerk PROPERTIES FIXTURES_REQUIRED plan_nojerk)
cograsp_cli_test(verify_not_a_plan EXIT 2 OUTPUT "plan.json: cannot open" ARGS verify ${data})
cograsp_cli_test(plan_joint_line EXIT 0 OUTPUT "joint_line: t_e = "
                 ARGS plan ${PROJECT_SOURCE_DIR}/examples/joint_line.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/plan_joint --no-plots)
cograsp_cli_test(verify_joint_line EXIT 0 OUTPUT "-> PASS" ARGS verify ${CMAKE_CURRENT_BINARY_DIR}/plan_joint)
cograsp_cli_test(plan_joint_line_slowed EXIT 0 OUTPUT "joint_line: written 4 times slower \\(--time-scale\\): [0-9.]+ s"
                 ARGS plan ${PROJECT_SOURCE_DIR}/examples/joint_line.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/plan_joint_slowed
                      --time-scale 4 --no-plots)
set_tests_properties(cli.plan_joint_line PROPERTIES FIXTURES_SETUP plan_joint)
set_tests_properties(cli.verify_joint_line PROPERTIES FIXTURES_REQUIRED plan_joint)

# Tables: plan -> table -> the firmware reader's interpolation against the plan at every sample,
# for both paper scenarios and the joint-space example.
cograsp_cli_test(plan_paper_moderate EXIT 0 OUTPUT "paper_moderate: t_e = "
                 ARGS plan ${PROJECT_SOURCE_DIR}/examples/paper_moderate.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate --no-plots)
set_tests_properties(cli.plan_paper_moderate PROPERTIES FIXTURES_SETUP plan_moderate)
foreach(p "fast;plan_fast" "moderate;plan_moderate" "joint;plan_joint")
  list(GET p 0 name)
  list(GET p 1 fixture)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${fixture})
  cograsp_cli_test(table_compile_${name} EXIT 0
                   OUTPUT "table: [0-9]+ bytes \\([0-9.]+ kB per second of motion\\), [0-9]+ knots 1..[0-9]+ samples apart.*-> .*table.bin"
                   ARGS table compile ${dir})
  cograsp_cli_test(table_verify_${name} EXIT 0 OUTPUT "integrity ok.*at every controller sample.*PASS"
                   ARGS table verify ${dir}/table.bin --plan ${dir})
  set_tests_properties(cli.table_compile_${name} PROPERTIES FIXTURES_REQUIRED ${fixture} FIXTURES_SETUP table_${name})
  set_tests_properties(cli.table_verify_${name} PROPERTIES FIXTURES_REQUIRED "${fixture};table_${name}")
endforeach()
cograsp_cli_test(table_inspect EXIT 0
                 OUTPUT "robots 2, joints 6, contact signals yes, controller period 400 us.*knot gaps \\(samples\\): 1: [0-9]+, 2-3: [0-9]+.*32-63: [0-9]+, 64: [0-9]+.*joint_position"
                 ARGS table inspect ${CMAKE_CURRENT_BINARY_DIR}/plan_fast/table.bin)
set_tests_properties(cli.table_inspect PROPERTIES FIXTURES_REQUIRED table_fast)
# A table checked against another plan's robots, a file that is no table, a directory without a plan.
cograsp_cli_test(table_verify_other_robots EXIT 1 OUTPUT "FAIL: made for other robots \\(model hash mismatch\\)"
                 ARGS table verify ${CMAKE_CURRENT_BINARY_DIR}/plan_fast/table.bin --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_joint)
set_tests_properties(cli.table_verify_other_robots PROPERTIES FIXTURES_REQUIRED "table_fast;plan_joint")
cograsp_cli_test(table_inspect_not_a_table EXIT 1 OUTPUT "slippery.yaml: refused: not a cograsp table \\(magic is not CGTB\\)"
                 ARGS table inspect ${data}/slippery.yaml)
cograsp_cli_test(table_verify_missing EXIT 2 OUTPUT "nothere.bin: cannot open" ARGS table verify nothere.bin)
cograsp_cli_test(table_compile_not_a_plan EXIT 2 OUTPUT "plan.json: cannot open" ARGS table compile ${data})
# --smoothness: a smoother plan, said on the terminal (a bad price: see the bad-input table below).
cograsp_cli_test(plan_smoother EXIT 0 OUTPUT "joint_line: t_e = .*refinement's smoothness price 1"
                 ARGS plan ${PROJECT_SOURCE_DIR}/examples/joint_line.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/plan_smoother
                      --no-plots --smoothness 1)
# --max-gap 1: a knot at every sample, which the controller reads in place; a gap outside 1..64 is
# refused before anything is read.
cograsp_cli_test(table_compile_every_sample EXIT 0 OUTPUT "[0-9]+ knots 1..1 samples apart.*-> .*table.bin"
                 ARGS table compile ${CMAKE_CURRENT_BINARY_DIR}/plan_joint --max-gap 1)
set_tests_properties(cli.table_compile_every_sample PROPERTIES FIXTURES_REQUIRED plan_joint)
cograsp_cli_test(bad_table_max_gap EXIT 2 OUTPUT "--max-gap: Value 65 not in range 1 to 64"
                 ARGS table compile ${CMAKE_CURRENT_BINARY_DIR}/plan_joint --max-gap 65)
cograsp_cli_test(table_compile_too_tight EXIT 1
                 OUTPUT "no choice of knots 1..64 samples apart reproduces the plan within the tolerances"
                 ARGS table compile ${CMAKE_CURRENT_BINARY_DIR}/plan_joint --acceleration-tol 1e-9)
set_tests_properties(cli.table_compile_too_tight PROPERTIES FIXTURES_REQUIRED plan_joint)

# The SIL bench on the moderate plan: exit 0 only if the grasp held.
cograsp_cli_test(sil_paper_moderate EXIT 0 OUTPUT "\"grasp_held\": true"
                 ARGS sil ${PROJECT_SOURCE_DIR}/examples/paper_moderate.yaml --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate
                      --out ${CMAKE_CURRENT_BINARY_DIR}/sil_moderate --no-plots)
set_tests_properties(cli.sil_paper_moderate PROPERTIES FIXTURES_REQUIRED "plan_moderate;table_moderate")
cograsp_cli_test(sil_without_table EXIT 2 OUTPUT "table.bin: cannot open"
                 ARGS sil ${PROJECT_SOURCE_DIR}/examples/paper_moderate.yaml --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_nojerk
                      --out ${CMAKE_CURRENT_BINARY_DIR}/sil_none)
set_tests_properties(cli.sil_without_table PROPERTIES FIXTURES_REQUIRED plan_nojerk)
# ... and exit 1 where it cannot hold, with the reason in the summary: a slippery contact, an object
# too heavy for the band (12 kg: 2 μ f_N < m g at the band's top), a drive that faults mid-motion.
set(moderate ${PROJECT_SOURCE_DIR}/examples/paper_moderate.yaml)
set(sil_fails slippery_contact "--friction|0.05" "\"dropped\": true.*\"grasp_held\": false"
              object_too_heavy "--object-mass|12" "\"dropped\": true.*\"grasp_held\": false"
              drive_fault_mid_motion "--drive-fault|2|3|0.3"
              "\"fault\": \"drive fault\".*\"final_mode\": \"quick_stop\".*\"grasp_held\": false")
while(sil_fails)
  list(POP_FRONT sil_fails name what expected)
  cograsp_cli_test(sil_${name} EXIT 1 OUTPUT "${expected}"
                   ARGS sil ${moderate} --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate
                        --out ${CMAKE_CURRENT_BINARY_DIR}/sil_${name} ${what} --no-plots)
  set_tests_properties(cli.sil_${name} PROPERTIES FIXTURES_REQUIRED "plan_moderate;table_moderate")
endwhile()
cograsp_cli_test(sil_other_scenario EXIT 2 OUTPUT "slippery.yaml: is not the scenario the plan was made for"
                 ARGS sil ${data}/slippery.yaml --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate
                      --out ${CMAKE_CURRENT_BINARY_DIR}/sil_other --no-plots)
cograsp_cli_test(sil_drive_fault_no_such_joint EXIT 2 OUTPUT "--drive-fault: JOINT: must be a joint 1 to 6"
                 ARGS sil ${moderate} --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate
                      --out ${CMAKE_CURRENT_BINARY_DIR}/sil_other --drive-fault 1 7 0.3 --no-plots)
set_tests_properties(cli.sil_other_scenario cli.sil_drive_fault_no_such_joint
                     PROPERTIES FIXTURES_REQUIRED "plan_moderate;table_moderate")
# The fast plan on robots 10 mm off their model (the paper's uncalibrated robots): the grasp holds
# but the normal force leaves the 80…120 N band (issue 8; the summary says by how much and how long).
cograsp_cli_test(sil_paper_fast_geometric_error EXIT 0
                 OUTPUT "\"fN_out_of_bounds_s\": (0\\.0*[1-9]|[1-9]).*\"geometric_error_m\": 0\\.01.*\"grasp_held\": true"
                 ARGS sil ${PROJECT_SOURCE_DIR}/examples/paper_fast.yaml --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_fast
                      --out ${CMAKE_CURRENT_BINARY_DIR}/sil_fast_error --geometric-error 0.01 --grasp-control paper
                      --no-plots)
set_tests_properties(cli.sil_paper_fast_geometric_error PROPERTIES FIXTURES_REQUIRED "plan_fast;table_fast")
# Robots 5 mm off their model (seed 8), the moderate plan: the paper's constant penetration presses
# up to 151 N, out of the band for more than half a second; the grasp-force regulation (the default)
# keeps both contacts inside 80…120 N all the way (issue 20).
set(seed8 --geometric-error 0.005 --error-seed 8 --no-plots)
cograsp_cli_test(sil_moderate_error_paper_law_leaves_band EXIT 0
                 OUTPUT "\"fN_band_N\".*\"fN_out_of_bounds_s\": 0\\.[5-9].*\"law\": \"paper\".*\"grasp_held\": true"
                 ARGS sil ${moderate} --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate
                      --out ${CMAKE_CURRENT_BINARY_DIR}/sil_seed8_paper --grasp-control paper ${seed8})
cograsp_cli_test(sil_moderate_error_regulated_stays_in_band EXIT 0
                 OUTPUT "\"fN_band_N\".*\"fN_out_of_bounds_s\": 0\\.0,.*\"law\": \"regulated\".*\"grasp_held\": true"
                 ARGS sil ${moderate} --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate
                      --out ${CMAKE_CURRENT_BINARY_DIR}/sil_seed8_regulated ${seed8})
cograsp_cli_test(sil_bad_grasp_control EXIT 2 OUTPUT "--grasp-control: careful not in .paper,regulated."
                 ARGS sil ${moderate} --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate
                      --out ${CMAKE_CURRENT_BINARY_DIR}/sil_bad_law --grasp-control careful --no-plots)
# The realistic plant (a cycle of latency, 800 Hz torque loops, elastic gears): the moderate plan
# still holds; an unknown plant is refused.
cograsp_cli_test(sil_moderate_realistic_plant EXIT 0
                 OUTPUT "\"grasp_held\": true.*\"model\": \"realistic\""
                 ARGS sil ${moderate} --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate
                      --out ${CMAKE_CURRENT_BINARY_DIR}/sil_realistic --plant realistic --no-plots)
cograsp_cli_test(sil_bad_plant EXIT 2 OUTPUT "--plant: rigid not in .ideal,realistic."
                 ARGS sil ${moderate} --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate
                      --out ${CMAKE_CURRENT_BINARY_DIR}/sil_bad_plant --plant rigid --no-plots)
cograsp_cli_test(sil_bad_integration_tolerance EXIT 2 OUTPUT "--integration-tolerance: 0.01: must be a finite number from 1e-12 to 1e-4"
                 ARGS sil ${moderate} --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate
                      --out ${CMAKE_CURRENT_BINARY_DIR}/sil_bad_tolerance --integration-tolerance 0.01 --no-plots)
set_tests_properties(cli.sil_moderate_realistic_plant cli.sil_bad_plant cli.sil_bad_integration_tolerance
                     PROPERTIES FIXTURES_REQUIRED "plan_moderate;table_moderate")
set_tests_properties(cli.sil_moderate_error_paper_law_leaves_band cli.sil_moderate_error_regulated_stays_in_band
                     cli.sil_bad_grasp_control PROPERTIES FIXTURES_REQUIRED "plan_moderate;table_moderate")
# --error-seed draws the errors' directions: the same seed gives the same run bit for bit (sil.csv
# byte for byte), another seed other robots (another sil.csv); the summary records the seed.
set(seed_run "'$<TARGET_FILE:cograsp>' sil '${PROJECT_SOURCE_DIR}/examples/paper_fast.yaml' --plan '${CMAKE_CURRENT_BINARY_DIR}/plan_fast' --geometric-error 0.01 --no-plots")
add_test(NAME cli.sil_error_seed_repeats
         COMMAND sh -c "d='${CMAKE_CURRENT_BINARY_DIR}/sil_seed' && rm -rf \"$d\"* && (${seed_run} --error-seed 7 --out \"$d\"_a >/dev/null; [ $? -le 1 ]) && (${seed_run} --error-seed 7 --out \"$d\"_b >/dev/null; [ $? -le 1 ]) && (${seed_run} --error-seed 8 --out \"$d\"_c >/dev/null; [ $? -le 1 ]) && cmp \"$d\"_a/sil.csv \"$d\"_b/sil.csv && ! cmp -s \"$d\"_a/sil.csv \"$d\"_c/sil.csv && grep -q '\"error_seed\": 7' \"$d\"_a/summary.json")
set_tests_properties(cli.sil_error_seed_repeats PROPERTIES LABELS integration FIXTURES_REQUIRED table_fast)
cograsp_cli_test(bad_sil_error_seed EXIT 2 OUTPUT "--error-seed: -1: must be a finite number >= 0"
                 ARGS sil ${PROJECT_SOURCE_DIR}/examples/paper_fast.yaml --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_fast
                      --out ${CMAKE_CURRENT_BINARY_DIR}/sil_bad_seed --error-seed -1 --no-plots)
set_tests_properties(cli.bad_sil_error_seed PROPERTIES FIXTURES_REQUIRED table_fast)

# The CAN bus budget: the examples (one that does not fit, one that does) and bad configurations.
set(bus ${PROJECT_SOURCE_DIR}/examples/bus)
cograsp_cli_test(bus_budget_one_classic_bus EXIT 1
                 OUTPUT "can0 +55 +5165\\.0 .*DOES NOT FIT; shortest cycle that fits: 6456\\.2 us"
                 ARGS bus-budget ${bus}/one_classic_bus.yaml)
cograsp_cli_test(bus_budget_fd_bus_per_device EXIT 0 OUTPUT "cycle 400 us with 20 % margin: fits"
                 ARGS bus-budget ${bus}/fd_bus_per_device.yaml --explore)
cograsp_cli_test(bus_budget_bad_kind EXIT 2 OUTPUT "bad_kind.yaml:3: buses\\[0\\]\\.kind: must be classic or fd, not 'ethercat'"
                 ARGS bus-budget ${data}/bus/bad_kind.yaml)
cograsp_cli_test(bus_budget_too_fast EXIT 2 OUTPUT "too_fast.yaml:3: buses\\[0\\]\\.bit_rate: must be a bit rate in"
                 ARGS bus-budget ${data}/bus/too_fast.yaml)
cograsp_cli_test(bus_budget_data_rate_on_classic EXIT 2 OUTPUT "only a CAN FD bus has a data bit rate"
                 ARGS bus-budget ${data}/bus/data_rate_on_classic.yaml)
cograsp_cli_test(bus_budget_missing EXIT 2 OUTPUT "nothere.yaml: cannot open" ARGS bus-budget nothere.yaml)
# cograsp replay refuses what is not a recording, naming the file.
cograsp_cli_test(replay_not_a_recording EXIT 2 OUTPUT "not_a_recording.bin: not a replay recording"
                 ARGS replay ${data}/not_a_recording.bin --table ${data}/not_a_recording.bin)
# ... and replays a recording against a table the controller refuses to its end (it hung before):
# every cycle differs from the recording, exit 1.
if(COGRASP_CROSS)
  cograsp_cli_test(replay_refused_table EXIT 1
                   OUTPUT "refuses the table: .*replaying its refusal.*[1-9][0-9]* cycles, [1-9][0-9]* differ"
                   ARGS replay ${PROJECT_BINARY_DIR}/replay/sil/replay.bin --table ${data}/not_a_recording.bin
                        --out ${CMAKE_CURRENT_BINARY_DIR}/replay_refused.txt)
endif()
# can-sim on this machine, whose kernel has no CAN: a clear error naming the interface, exit 2
# (tests/vm runs the simulated nodes on a real CAN stack).
cograsp_cli_test(can_sim_no_such_interface EXIT 2 OUTPUT "--interface nocan0: SocketCAN nocan0: "
                 ARGS can-sim --interface nocan0 --drives 1,2 --duration 0.01)
cograsp_cli_test(can_sim_bad_node EXIT 2 OUTPUT "--drives: '200' is not a CANopen node id"
                 ARGS can-sim --interface vcan0 --drives 1,200)

# Bad input gets a clear error naming the file and key, exit 2, never an abort (issue 22's examples).
set(bad ${data}/robustness)
cograsp_cli_test(bad_repeated_waypoint EXIT 2 OUTPUT "repeated_waypoint.yaml:[0-9]+: path.waypoints\\[2\\]: the same pose as waypoint 1"
                 ARGS check ${bad}/repeated_waypoint.yaml)
cograsp_cli_test(bad_duplicate_key EXIT 2 OUTPUT "duplicate_key.yaml:[0-9]+: power_W: given twice \\(first on line [0-9]+\\)"
                 ARGS check ${bad}/duplicate_key.yaml)
cograsp_cli_test(bad_map_as_key EXIT 2 OUTPUT "map_as_key.yaml:[0-9]+: a key must be a plain name"
                 ARGS check ${bad}/map_as_key.yaml)
cograsp_cli_test(bad_empty_drive_file EXIT 2 OUTPUT "empty.drives.yaml: is empty" ARGS check ${bad}/empty_drive_file.yaml)
cograsp_cli_test(bad_directory_as_drive_file EXIT 2 OUTPUT "robustness/?: is a directory, not a file"
                 ARGS check ${bad}/directory_as_drive_file.yaml)
cograsp_cli_test(bad_negative_checkpoints EXIT 2 OUTPUT "--N_ch: Value -1 not in range 1 to 100"
                 ARGS plan ${moderate} --out ${CMAKE_CURRENT_BINARY_DIR}/bad_plan --N_ch -1)
cograsp_cli_test(bad_grid_too_large EXIT 2 OUTPUT "needs about [0-9.]+ GB, more than the 4 GB allowed"
                 ARGS plan ${moderate} --out ${CMAKE_CURRENT_BINARY_DIR}/bad_plan --N_s 20000 --N_z 100000)
# N_z taken along with --N_s alone: the same refusal says so and how to choose it.
cograsp_cli_test(bad_grid_too_large_along EXIT 2
                 OUTPUT "N_z 100000, N_ch 10 needs about [0-9.]+ GB.*N_z grew with N_s in the scenario's proportion: give --N_z"
                 ARGS plan ${moderate} --out ${CMAKE_CURRENT_BINARY_DIR}/bad_plan --N_s 20000)
cograsp_cli_test(bad_out_is_a_file EXIT 2 OUTPUT "paper_moderate.yaml: exists and is not a directory"
                 ARGS plan ${moderate} --out ${moderate})
cograsp_cli_test(bad_sil_joint_space EXIT 2 OUTPUT "sil needs a cooperative-grasping scenario"
                 ARGS sil ${PROJECT_SOURCE_DIR}/examples/joint_line.yaml --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_joint
                      --out ${CMAKE_CURRENT_BINARY_DIR}/bad_sil)
set_tests_properties(cli.bad_sil_joint_space PROPERTIES FIXTURES_REQUIRED plan_joint)
cograsp_cli_test(bad_sil_negative_hold EXIT 2 OUTPUT "--hold: -1: must be a finite number >= 0"
                 ARGS sil ${moderate} --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate --out ${CMAKE_CURRENT_BINARY_DIR}/bad_sil
                      --hold -1)
cograsp_cli_test(bad_sil_nan_error EXIT 2 OUTPUT "--geometric-error: nan: must be a finite number >= 0"
                 ARGS sil ${moderate} --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate --out ${CMAKE_CURRENT_BINARY_DIR}/bad_sil
                      --geometric-error nan)
cograsp_cli_test(bad_replay_timing_cycles EXIT 2 OUTPUT "--timing-cycles: Value 4000000000000000000 not in range"
                 ARGS replay ${data}/not_a_recording.bin --table ${data}/not_a_recording.bin
                      --timing-cycles 4000000000000000000)
# check reads joint-space scenarios too (it refused the shipped example), and fails a spline that
# leaves a joint's range between waypoints inside it.
cograsp_cli_test(check_joint_line EXIT 0 OUTPUT "joint space\\): OK" ARGS check ${PROJECT_SOURCE_DIR}/examples/joint_line.yaml)
cograsp_cli_test(check_spline_leaves_range EXIT 1 OUTPUT "FAIL: a joint leaves its range.*joint_2 .*LEAVES IT"
                 ARGS check ${bad}/spline_leaves_range.yaml)
# plan plans it (it limits speeds and torques), and warns first.
cograsp_cli_test(plan_warns_of_a_joint_range EXIT 0
                 OUTPUT "plan: warning: the path leaves a joint.s range: joint_2 goes .* first at s = 0.297"
                 ARGS plan ${bad}/spline_leaves_range.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/plan_leaves_range --no-plots)
# A URDF whose joints form a cycle is refused (the walk up from the tip ran for ever).
cograsp_cli_test(bad_cyclic_urdf EXIT 2 OUTPUT "cyclic.urdf: <joint name=\"a_to_b\">: the joints form a cycle"
                 ARGS model ${bad}/cyclic.urdf --base base_link --tip b --q 0,0)
set_tests_properties(cli.bad_cyclic_urdf PROPERTIES TIMEOUT 20)
# sil refuses a table older than its plan's trajectory (compiled from an earlier plan).
add_test(NAME cli.stale_table_setup
         COMMAND sh -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/plan_stale' && cp -r '${CMAKE_CURRENT_BINARY_DIR}/plan_moderate' '${CMAKE_CURRENT_BINARY_DIR}/plan_stale' && sleep 0.05 && touch '${CMAKE_CURRENT_BINARY_DIR}/plan_stale/trajectory.csv'")
set_tests_properties(cli.stale_table_setup PROPERTIES FIXTURES_SETUP plan_stale FIXTURES_REQUIRED "plan_moderate;table_moderate"
                     LABELS integration)
cograsp_cli_test(sil_stale_table EXIT 2 OUTPUT "plan_stale/table.bin: is older than the plan's trajectory.csv"
                 ARGS sil ${moderate} --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_stale --out ${CMAKE_CURRENT_BINARY_DIR}/sil_stale
                      --no-plots)
set_tests_properties(cli.sil_stale_table PROPERTIES FIXTURES_REQUIRED plan_stale)
cograsp_cli_test(bad_friction_twice EXIT 2 OUTPUT "friction_twice.yaml:[0-9]+: contact.friction: give exactly one of coefficient or"
                 ARGS check ${bad}/friction_twice.yaml)

# More of issue 22's examples, each on a variant of a shipped input made at configure time: the
# example's text replaced in a copy beside a copy of the robots (so relative paths still hold).
set(variants ${CMAKE_CURRENT_BINARY_DIR}/variants)
file(COPY ${PROJECT_SOURCE_DIR}/examples/robots DESTINATION ${variants})
function(cograsp_variant name source from to)
  file(READ ${source} text)
  string(FIND "${text}" "${from}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "variant ${name}: '${from}' not found in ${source}")
  endif()
  string(REPLACE "${from}" "${to}" text "${text}")
  file(WRITE ${variants}/${name} "${text}")
endfunction()
set(joint ${PROJECT_SOURCE_DIR}/examples/joint_line.yaml)
set(urdf ${PROJECT_SOURCE_DIR}/examples/robots/racer3.urdf)
cograsp_variant(joint_repeated.yaml ${joint} "- [60, 35, -40, 90, -30, 120]" "- [-60, 10, -70, 0, 40, 0]")
cograsp_variant(far_waypoint.yaml ${moderate} "- {xyz_m: [0.0, 0.10, 0.62]" "- {xyz_m: [0.0, 1e308, 0.62]")
cograsp_variant(tiny_period.yaml ${joint} "N_ch: 10}" "N_ch: 10, period_s: 1e-9}")
cograsp_variant(slow_joint.yaml ${joint} "velocity_deg_s: [396," "velocity_deg_s: [1e-9,")
cograsp_variant(jerk_scale_zero.yaml ${joint} "N_ch: 10}" "N_ch: 10, jerk_scale: 0}")
cograsp_variant(huge_bus.yaml ${PROJECT_SOURCE_DIR}/examples/bus/one_classic_bus.yaml "drives: 12" "drives: 2147483647")
cograsp_variant(bus_key_twice.yaml ${PROJECT_SOURCE_DIR}/examples/bus/one_classic_bus.yaml "margin: 0.2" "margin: 0.2\nmargin: 0.5")
cograsp_variant(robots/mass_abc.urdf ${urdf} "<mass value=\"6.612\"/>" "<mass value=\"6.612abc\"/>")
cograsp_variant(robots/mass_negative.urdf ${urdf} "<mass value=\"6.612\"/>" "<mass value=\"-6.612\"/>")
cograsp_variant(robots/origin_twice.urdf ${urdf} "<parent link=\"link_1\"/>" "<parent link=\"link_1\"/><parent link=\"link_1\"/>")
cograsp_variant(negative_inertia.yaml ${moderate} "inertia_kg_m2: [0.006, 0.002, 0.004]"
                "inertia_kg_m2: [[0.1, 0.2, 0], [0.2, 0.1, 0], [0, 0, 0.1]]")
set(v ${variants})
set(out ${CMAKE_CURRENT_BINARY_DIR}/bad_out)
set(bad_variants
    joint_repeated "plan|${v}/joint_repeated.yaml|--out|${out}|--no-plots" "joint_repeated.yaml:[0-9]+: path.waypoints_deg\\[1\\]"
    far_waypoint "check|${v}/far_waypoint.yaml" "far_waypoint.yaml:[0-9]+: path.waypoints\\[[0-9]\\]"
    tiny_period "plan|${v}/tiny_period.yaml|--out|${out}|--no-plots" "tiny_period.yaml:[0-9]+: planner.period_s"
    slow_joint "plan|${v}/slow_joint.yaml|--out|${out}|--no-plots" "slow_joint.yaml: the motion would take .* a velocity, acceleration or jerk limit is far too small"
    jerk_scale_zero "plan|${v}/jerk_scale_zero.yaml|--out|${out}|--no-plots" "jerk_scale_zero.yaml:[0-9]+: planner"
    huge_bus "bus-budget|${v}/huge_bus.yaml" "huge_bus.yaml:[0-9]+: buses\\[0\\]: a CANopen bus has at most 127 nodes"
    bus_key_twice "bus-budget|${v}/bus_key_twice.yaml" "bus_key_twice.yaml:[0-9]+: margin: given twice"
    mass_abc "model|${v}/robots/mass_abc.urdf|--base|base_link|--tip|flange|--q|0,0,0,0,0,0" "mass_abc.urdf:[0-9]+: <link name=\"link_1\">: <mass value=\"6.612abc\">: '6.612abc' is not a finite decimal number"
    mass_negative "model|${v}/robots/mass_negative.urdf|--base|base_link|--tip|flange|--q|0,0,0,0,0,0" "mass_negative.urdf:[0-9]+: <link name=\"link_1\">: <mass value>: must be a number of kg >= 0"
    element_twice "model|${v}/robots/origin_twice.urdf|--base|base_link|--tip|flange|--q|0,0,0,0,0,0" "origin_twice.urdf:[0-9]+: <joint name=\"joint_2\">: <parent> is given twice"
    negative_inertia "check|${v}/negative_inertia.yaml" "negative_inertia.yaml:[0-9]+: object.inertia_kg_m2: not a physical inertia: a principal moment is negative"
    model_nan_q "model|${robots}/racer3.urdf|--base|base_link|--tip|flange|--q|-nan,0,0,0,0,0" "--q: -nan"
    table_inspect_dev_zero "table|inspect|/dev/zero" "/dev/zero: is not a regular file"
    plan_n_s_huge "plan|${joint}|--out|${out}|--N_s|100000" "--N_s: Value 100000 not in range"
    plan_n_s_one "plan|${joint}|--out|${out}|--N_s|1" "--N_s: Value 1 not in range"
    plan_n_z_one "plan|${joint}|--out|${out}|--N_z|1" "--N_z: Value 1 not in range"
    plan_jerk_scale_zero "plan|${joint}|--out|${out}|--jerk-scale|0" "--jerk-scale: 0: must be a finite number > 0"
    plan_time_scale_half "plan|${joint}|--out|${out}|--time-scale|0.5" "--time-scale: 0.5: must be a finite number from 1 to 100"
    plan_time_scale_nan "plan|${joint}|--out|${out}|--time-scale|nan" "--time-scale: nan: must be a finite number from 1 to 100"
    plan_smoothness_negative "plan|${joint}|--out|${out}|--smoothness|-1" "--smoothness: -1: must be a finite number from 0 to 100"
    sil_missing_scenario "sil|/nonexistent.yaml|--plan|${CMAKE_CURRENT_BINARY_DIR}/plan_joint|--out|${out}" "/nonexistent.yaml: cannot open file"
    plan_out_unmakeable "plan|${joint}|--out|/proc/nonexistent/out" "/proc/nonexistent/out: cannot be made"
    can_sim_same_node "can-sim|--interface|vcan0|--drives|1,2|--ft|2" "--ft: node id 2 is given twice"
)
while(bad_variants)
  list(POP_FRONT bad_variants name args expected)
  string(REPLACE "|" ";" arglist "${args}")
  cograsp_cli_test(bad_${name} EXIT 2 OUTPUT "${expected}" ARGS ${arglist})
endwhile()
# The published Puma 560 set breaks the triangle inequality on links 1 and 3: a warning, not a refusal.
cograsp_cli_test(model_warns_of_the_triangle_inequality EXIT 0 OUTPUT "warning: .*puma560.urdf:40: <link name=\"link_3\">: <inertia>: .*triangle inequality\\); used as given"
                 ARGS model ${robots}/puma560.urdf --base base_link --tip flange --q ${qn})
# A name that is not UTF-8 (it reached the JSON writer and aborted there) is refused where it is read.
add_test(NAME cli.bad_non_utf8_name
         COMMAND sh -c "sed 's/scenario: joint_line/scenario: joint\\xff_line/' '${joint}' > '${v}/non_utf8_name.yaml' && '$<TARGET_FILE:cograsp>' check '${v}/non_utf8_name.yaml' 2>&1 | grep 'non_utf8_name.yaml:4: is not valid UTF-8'")
set_tests_properties(cli.bad_non_utf8_name PROPERTIES LABELS integration)
# check on a FIFO refuses at once (it waited for ever).
add_test(NAME cli.bad_check_fifo
         COMMAND sh -c "rm -f '${CMAKE_CURRENT_BINARY_DIR}/fifo' && mkfifo '${CMAKE_CURRENT_BINARY_DIR}/fifo' && '$<TARGET_FILE:cograsp>' check '${CMAKE_CURRENT_BINARY_DIR}/fifo' 2>&1 | grep 'fifo: is not a regular file'")
set_tests_properties(cli.bad_check_fifo PROPERTIES LABELS integration TIMEOUT 20)
# plan refuses to overwrite its own input; --hold 0 ends at the table's end with the grasp held.
cograsp_cli_test(bad_plan_over_its_input EXIT 2 OUTPUT "would be overwritten by the output"
                 ARGS plan ${CMAKE_CURRENT_BINARY_DIR}/plan_joint/plan.json --out ${CMAKE_CURRENT_BINARY_DIR}/plan_joint)
set_tests_properties(cli.bad_plan_over_its_input PROPERTIES FIXTURES_REQUIRED plan_joint)
cograsp_cli_test(sil_hold_zero EXIT 0 OUTPUT "\"grasp_held\": true"
                 ARGS sil ${moderate} --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate --out ${CMAKE_CURRENT_BINARY_DIR}/sil_hold_zero
                      --hold 0 --no-plots)
set_tests_properties(cli.sil_hold_zero PROPERTIES FIXTURES_REQUIRED "plan_moderate;table_moderate")
# trajectory.csv edited in a copy of the joint plan: verify and table compile refuse it, exit 2, naming
# line and column (they took -inf, hex floats, "1.5abc", swapped headers and missing rows).
function(cograsp_csv_test name command sed_script expected)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/csv_${name})
  add_test(NAME cli.bad_csv_${name}
           COMMAND sh -c "rm -rf '${dir}' && cp -r '${CMAKE_CURRENT_BINARY_DIR}/plan_joint' '${dir}' && rm -f '${dir}/table.bin' && sed -i '${sed_script}' '${dir}/trajectory.csv' && '${CMAKE_COMMAND}' -DPROGRAM=$<TARGET_FILE:cograsp> '-DARGS=${command}|${dir}' -DEXPECT_EXIT=2 '-DEXPECT_OUTPUT=${expected}' -P '${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake' && test ! -e '${dir}/table.bin'")
  set_tests_properties(cli.bad_csv_${name} PROPERTIES LABELS integration FIXTURES_REQUIRED plan_joint)
endfunction()
cograsp_csv_test(minus_inf_time "table|compile" "5s/^[^,]*,/-inf,/" "trajectory.csv:5: t: not a finite decimal number: .-inf.")
cograsp_csv_test(hex_time "table|compile" "7s/^[^,]*,/0x1p-11,/" "trajectory.csv:7: t: not a finite decimal number: .0x1p-11.")
cograsp_csv_test(trailing_letters "verify" "9s/,[^,]*,/,1.5abc,/" "trajectory.csv:9: s: not a finite decimal number: .1.5abc.")
cograsp_csv_test(nan_cell "verify" "11s/,[^,]*$/,nan/" "trajectory.csv:11: power: not a finite decimal number: .nan.")
cograsp_csv_test(swapped_header "verify" "1s/^t,s,/s,t,/" "trajectory.csv:1: column 1 is .s. where .t. was expected")
cograsp_csv_test(missing_row "table|compile" "20d" "trajectory.csv:20: t: [0-9.e-]+ s where sample 18 belongs at")
# A path of a thousand zig-zag waypoints is checked in well under a second (the spline's dense solve
# took minutes, without a word).
add_test(NAME cli.check_thousand_waypoints
         COMMAND sh -c "'${Python3_EXECUTABLE}' '${PROJECT_SOURCE_DIR}/tests/robustness/zigzag_scenario.py' '${PROJECT_SOURCE_DIR}' 1000 '${variants}/zigzag.yaml' && '$<TARGET_FILE:cograsp>' check '${variants}/zigzag.yaml' | grep 'scenario paper_moderate .*: OK'")
set_tests_properties(cli.check_thousand_waypoints PROPERTIES LABELS integration TIMEOUT 60)
# Infeasibility says which of its two cases it is, never "at best 0.2 times its limit": a limit broken
# even at the least demanding speed (the slippery contact above), or every limit holding at a
# constant speed while no change of speed gets through (a thousand wiggles on 102 grid points).
add_test(NAME cli.plan_infeasible_between_speeds
         COMMAND sh -c "'${Python3_EXECUTABLE}' '${PROJECT_SOURCE_DIR}/tests/robustness/zigzag_scenario.py' '${PROJECT_SOURCE_DIR}' 1000 '${variants}/zigzag_plan.yaml' && '${CMAKE_COMMAND}' -DPROGRAM=$<TARGET_FILE:cograsp> '-DARGS=plan|${variants}/zigzag_plan.yaml|--out|${out}_zigzag|--no-plots' -DEXPECT_EXIT=3 '-DEXPECT_OUTPUT=every limit holds at a constant speed here \\(the nearest, [^)]* at 0\\.[0-9]+ times its limit\\), but no change of speed the grid and the jerk limits allow gets through: a finer grid \\(N_s, N_z\\) or larger jerk limits may find one \\(without jerk limits a motion of [0-9.]+ s exists\\)' -P '${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake'")
set_tests_properties(cli.plan_infeasible_between_speeds PROPERTIES LABELS integration TIMEOUT 120)
# --time-limit: DP3 gives up when it is reached, exit 2 naming the option; the sil run too.
cograsp_cli_test(bad_plan_time_limit EXIT 2 OUTPUT "--time-limit: 1e-06 s reached at DP3 stage [0-9]+/101"
                 ARGS plan ${joint} --out ${out} --no-plots --time-limit 1e-6)
cograsp_cli_test(bad_sil_time_limit EXIT 2 OUTPUT "--time-limit: 1e-06 s reached at t = "
                 ARGS sil ${moderate} --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate --out ${out}_sil --no-plots
                      --time-limit 1e-6)
set_tests_properties(cli.bad_sil_time_limit PROPERTIES FIXTURES_REQUIRED "plan_moderate;table_moderate")
# A negative normal-force band, a pose given twice (quaternion and rpy), a map as a key in a drive
# file, and a corrupted table given to sil: each refused, exit 2.
cograsp_variant(negative_force.yaml ${moderate} "normal_force_N: {min: 80, max: 120}" "normal_force_N: {min: -50, max: 120}")
cograsp_variant(pose_twice.yaml ${moderate} "base_pose: {xyz_m: [-0.55, 0.0, 0.0], rpy_deg: [0, 0, 0]}"
                "base_pose: {xyz_m: [-0.55, 0.0, 0.0], rpy_deg: [0, 0, 0], quaternion_xyzw: [0, 0, 0, 1]}")
cograsp_variant(robots/map_key.drives.yaml ${robots}/racer3.drives.yaml "  joint_1:\n" "  {a: 1}:\n")
cograsp_cli_test(bad_negative_force EXIT 2 OUTPUT "negative_force.yaml:[0-9]+: contact.normal_force_N.min: must be > 0"
                 ARGS check ${v}/negative_force.yaml)
cograsp_cli_test(bad_pose_twice EXIT 2 OUTPUT "pose_twice.yaml:[0-9]+: robots\\[0\\].base_pose: give one rotation"
                 ARGS check ${v}/pose_twice.yaml)
cograsp_cli_test(bad_map_key_in_drive_file EXIT 2 OUTPUT "map_key.drives.yaml:[0-9]+: joints: a key must be a plain name"
                 ARGS model ${robots}/racer3.urdf --base base_link --tip flange --q 0,0,0,0,0,0 --drives ${v}/robots/map_key.drives.yaml)
add_test(NAME cli.bad_sil_corrupt_table
         COMMAND sh -c "rm -rf '${out}_corrupt' && cp -r '${CMAKE_CURRENT_BINARY_DIR}/plan_moderate' '${out}_corrupt' && printf 'X' | dd of='${out}_corrupt/table.bin' bs=1 seek=100 conv=notrunc 2>/dev/null && '${CMAKE_COMMAND}' -DPROGRAM=$<TARGET_FILE:cograsp> '-DARGS=sil|${moderate}|--plan|${out}_corrupt|--out|${out}_corrupt_sil|--no-plots' -DEXPECT_EXIT=2 '-DEXPECT_OUTPUT=table.bin: the controller refuses the table: CRC-32 mismatch' -P '${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake'")
set_tests_properties(cli.bad_sil_corrupt_table PROPERTIES LABELS integration FIXTURES_REQUIRED "plan_moderate;table_moderate")

# cograsp bus check / bus up: the bus file and the EDS files it names, checked before anything is
# sent. The faulty EDS files are the shipped one with one thing changed, written at configure time.
set(bus_work ${CMAKE_CURRENT_BINARY_DIR}/bus_files)
file(READ ${bus}/cograsp_sim_drive.eds shipped_eds)
string(REPLACE "[6072]\nParameterName=Max torque\nObjectType=0x7\nDataType=0x0006\nAccessType=rw"
               "[6072]\nParameterName=Max torque\nObjectType=0x7\nDataType=0x0006\nAccessType=ro" ro_eds "${shipped_eds}")
file(WRITE ${bus_work}/read_only_max_torque.eds "${ro_eds}")
string(REPLACE "[6072]\nParameterName=Max torque\nObjectType=0x7\nDataType=0x0006"
               "[6072]\nParameterName=Max torque\nObjectType=0x7\nDataType=0x0007" wide_eds "${shipped_eds}")
file(WRITE ${bus_work}/wide_max_torque.eds "${wide_eds}")
string(REPLACE "[6502]\nParameterName=Supported drive modes\nObjectType=0x7"
               "[6502]\nParameterName=Supported drive modes\nObjectType" broken_eds "${shipped_eds}")
file(WRITE ${bus_work}/broken.eds "${broken_eds}")
foreach(eds read_only_max_torque wide_max_torque broken)
  file(WRITE ${bus_work}/${eds}.yml "master: {sync_period: 4000}\ndefaults: {dcf: ${eds}.eds}\nnodes:\n  joint_1: {node_id: 1}\n")
endforeach()
file(WRITE ${bus_work}/twice.yml
     "options: {dcf_path: ${bus}}\nmaster: {sync_period: 4000}\ndefaults: {dcf: cograsp_sim_drive.eds}\nnodes:\n"
     "  joint_1: {node_id: 1}\n  joint_2: {node_id: 1}\n")
file(WRITE ${bus_work}/no_such_object.yml
     "options: {dcf_path: ${bus}}\nmaster: {sync_period: 4000}\ndefaults: {dcf: cograsp_sim_drive.eds}\nnodes:\n"
     "  joint_1: {node_id: 1, sdo: [{index: 0x2100, sub_index: 1, value: 5}]}\n")
file(WRITE ${bus_work}/odd_cycle.yml
     "options: {dcf_path: ${bus}}\nmaster: {sync_period: 333}\ndefaults: {dcf: cograsp_sim_drive.eds}\nnodes:\n"
     "  joint_1: {node_id: 1}\n")
file(WRITE ${bus_work}/unknown_key.yml
     "options: {dcf_path: ${bus}}\nmaster: {sync_period: 4000}\nnodes:\n  joint_1: {node_id: 1, dcf: cograsp_sim_drive.eds, gear: 2}\n")
file(WRITE ${bus_work}/bad_polarity.yml
     "options: {dcf_path: ${bus}}\nmaster: {sync_period: 4000}\ndefaults: {dcf: cograsp_sim_drive.eds, polarity: 2}\nnodes:\n  joint_1: {node_id: 1}\n")
cograsp_cli_test(bus_check_example EXIT 0 OUTPUT "6 drive\\(s\\), 1 F/T sensor\\(s\\); every configuration step is in its EDS.*of the 4000 us cycle, 20 % kept free: fits"
                 ARGS bus check ${bus}/sim_bus.yml)
file(WRITE ${bus_work}/too_fast.yml
     "options: {dcf_path: ${bus}}\nmaster: {sync_period: 250}\ndefaults: {dcf: cograsp_sim_drive.eds}\nnodes:\n"
     "  joint_1: {node_id: 1}\n  joint_2: {node_id: 2}\n  joint_3: {node_id: 3}\n")
cograsp_cli_test(bus_check_too_fast EXIT 1 OUTPUT "of the 250 us cycle, 20 % kept free: does not fit"
                 ARGS bus check ${bus_work}/too_fast.yml)
cograsp_cli_test(bus_check_read_only EXIT 2
                 OUTPUT "read_only_max_torque.yml:4: node joint_1 \\(id 1\\): the configuration writes 0x6072:0x00, which is ro in .*read_only_max_torque.eds:615"
                 ARGS bus check ${bus_work}/read_only_max_torque.yml)
cograsp_cli_test(bus_check_wrong_size EXIT 2
                 OUTPUT "the configuration writes 2 bytes to 0x6072:0x00, which has 4 in .*wide_max_torque.eds:615"
                 ARGS bus check ${bus_work}/wide_max_torque.yml)
cograsp_cli_test(bus_check_broken_eds EXIT 2 OUTPUT "broken.eds:[0-9]+: expected \\[section\\], key=value or a ;comment, got 'ObjectType'"
                 ARGS bus check ${bus_work}/broken.yml)
cograsp_cli_test(bus_check_node_twice EXIT 2 OUTPUT "twice.yml:6: nodes.joint_2.node_id: node id 1 is given twice"
                 ARGS bus check ${bus_work}/twice.yml)
cograsp_cli_test(bus_check_no_such_object EXIT 2 OUTPUT "no_such_object.yml:5: nodes.joint_1.sdo\\[0\\]: 0x2100:0x01 is not in .*cograsp_sim_drive.eds"
                 ARGS bus check ${bus_work}/no_such_object.yml)
cograsp_cli_test(bus_check_odd_cycle EXIT 2 OUTPUT "odd_cycle.yml:2: master.sync_period: has no interpolation time period"
                 ARGS bus check ${bus_work}/odd_cycle.yml)
cograsp_cli_test(bus_check_unknown_key EXIT 2 OUTPUT "unknown_key.yml:4: .*gear"
                 ARGS bus check ${bus_work}/unknown_key.yml)
cograsp_cli_test(bus_check_bad_polarity EXIT 2 OUTPUT "bad_polarity.yml:3: defaults.polarity: must be 1 or -1, got '2'"
                 ARGS bus check ${bus_work}/bad_polarity.yml)
cograsp_cli_test(bus_up_no_interface EXIT 2 OUTPUT "--interface nosuchcan0"
                 ARGS bus up ${bus}/sim_bus.yml --interface nosuchcan0)

cograsp_cli_test(plan_export_unknown EXIT 2 OUTPUT "--export: .*joint_trajectory"
                 ARGS plan ${PROJECT_SOURCE_DIR}/examples/joint_line.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/export_unknown
                      --export trajectory_msgs)

# Limits from the URDF and a MoveIt joint_limits.yaml, with their sources; a limit found nowhere is
# refused naming the joint.
cograsp_cli_test(check_urdf_only_sources EXIT 0
                 OUTPUT "acceleration_rad_s2 +8 rad/s\\^2 from .*puma560.joint_limits.yaml:6.*torque_N_m +100 N m +from URDF"
                 ARGS check ${PROJECT_SOURCE_DIR}/examples/joint_line_urdf_only.yaml)
cograsp_cli_test(plan_urdf_only EXIT 0 OUTPUT "joint_line_urdf_only: t_e = "
                 ARGS plan ${PROJECT_SOURCE_DIR}/examples/joint_line_urdf_only.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/urdf_only
                      --no-plots --N_s 52 --N_z 510)
cograsp_cli_test(check_no_acceleration_limit EXIT 2
                 OUTPUT "urdf_only_no_acceleration.yaml:10: robot.limits: no acceleration limit for joint_1: give limits.acceleration_rad_s2"
                 ARGS check ${data}/urdf_only_no_acceleration.yaml)
cograsp_cli_test(check_moveit_limit_missing EXIT 2
                 OUTPUT "moveit_limits_without_max.yaml:4: joint_limits.joint_2.max_jerk: missing"
                 ARGS check ${data}/urdf_only_bad_moveit.yaml)

# Joint paths from CSV files: the header names the joints in any order with their unit.
cograsp_cli_test(check_path_csv_deg EXIT 0 OUTPUT "joint_5 +0.349 \\.\\. +0.698 rad.*joint_6 +0.000 \\.\\. +0.175 rad"
                 ARGS check ${data}/path_deg.yaml)
cograsp_cli_test(check_path_csv_no_unit EXIT 2 OUTPUT "path_no_unit.csv:1: column 6: 'joint_6': state the unit"
                 ARGS check ${data}/path_no_unit.yaml)
cograsp_cli_test(check_path_csv_unknown_joint EXIT 2 OUTPUT "path_unknown_joint.csv:1: column 6: 'elbow' is no joint of the chain base_link -> flange"
                 ARGS check ${data}/path_unknown_joint.yaml)
cograsp_cli_test(check_path_csv_short_row EXIT 2 OUTPUT "path_short_row.csv:3: 5 values, the header has 6"
                 ARGS check ${data}/path_short_row.yaml)
cograsp_cli_test(check_path_csv_mixed_units EXIT 2 OUTPUT "path_mixed_units.csv:1: column 6: mixes rad and deg"
                 ARGS check ${data}/path_mixed_units.yaml)
cograsp_cli_test(check_path_csv_bad_number EXIT 2 OUTPUT "path_bad_number.csv:3: column 3: 'nan' is not a finite number"
                 ARGS check ${data}/path_bad_number.yaml)
cograsp_cli_test(check_dense_csv_fit EXIT 0 OUTPUT "fit: [0-9]+ of the 2000 waypoints as knots, within 0.0001 rad"
                 ARGS check ${PROJECT_SOURCE_DIR}/examples/joint_path_from_csv.yaml)

# Every report also as JSON on stdout (--json): the verdict the same as the text's.
cograsp_cli_test(verify_json EXIT 0 OUTPUT "\"passed\": true.*\"uses\": .*\"constraint\": \"acceleration of robot"
                 ARGS verify ${CMAKE_CURRENT_BINARY_DIR}/plan_joint --json)
cograsp_cli_test(verify_json_fails EXIT 1 OUTPUT "\"passed\": false"
                 ARGS verify ${CMAKE_CURRENT_BINARY_DIR}/plan_nojerk --json)
set_tests_properties(cli.verify_json PROPERTIES FIXTURES_REQUIRED plan_joint)
set_tests_properties(cli.verify_json_fails PROPERTIES FIXTURES_REQUIRED plan_nojerk)
cograsp_cli_test(table_inspect_json EXIT 0 OUTPUT "\"contact_signals\": true.*\"knot_gaps\": {.*\"knot_samples\": .*\"q_format\": \"Q"
                 ARGS table inspect ${CMAKE_CURRENT_BINARY_DIR}/plan_fast/table.bin --json)
set_tests_properties(cli.table_inspect_json PROPERTIES FIXTURES_REQUIRED table_fast)
cograsp_cli_test(table_verify_json EXIT 0 OUTPUT "\"integrity\": \"ok\".*\"within_tolerances\": true"
                 ARGS table verify ${CMAKE_CURRENT_BINARY_DIR}/plan_joint/table.bin --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_joint --json)
set_tests_properties(cli.table_verify_json PROPERTIES FIXTURES_REQUIRED "plan_joint;table_joint")
cograsp_cli_test(table_verify_json_other_robots EXIT 1 OUTPUT "\"failure\": \"made for other robots"
                 ARGS table verify ${CMAKE_CURRENT_BINARY_DIR}/plan_fast/table.bin --plan ${CMAKE_CURRENT_BINARY_DIR}/plan_joint --json)
set_tests_properties(cli.table_verify_json_other_robots PROPERTIES FIXTURES_REQUIRED "table_fast;plan_joint")
cograsp_cli_test(bus_budget_json EXIT 1 OUTPUT "\"fits\": false"
                 ARGS bus-budget ${bus}/one_classic_bus.yaml --json)

# A 7-joint arm (the Panda, from its URDF and MoveIt limits): check shows its seven joints with the
# limits' sources, it plans with the ROS export, and the controller's table refuses it (2 x 6).
cograsp_cli_test(check_panda EXIT 0
                 OUTPUT "panda_joint7 .*jerk_rad_s3 +10000 rad/s\\^3 from .*panda.joint_limits.yaml:38.*torque_N_m +12 N m +from URDF"
                 ARGS check ${PROJECT_SOURCE_DIR}/examples/panda_joint_line.yaml)
cograsp_cli_test(plan_panda EXIT 0 OUTPUT "panda_joint_line: t_e = "
                 ARGS plan ${PROJECT_SOURCE_DIR}/examples/panda_joint_line.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/panda
                      --no-plots --N_s 52 --N_z 510 --export joint_trajectory)
cograsp_cli_test(table_refuses_panda EXIT 2
                 OUTPUT "panda_joint_line.yaml: robot: has 7 joints; the controller and its tables take robots of 6"
                 ARGS table compile ${CMAKE_CURRENT_BINARY_DIR}/panda)
set_tests_properties(cli.plan_panda PROPERTIES FIXTURES_SETUP plan_panda)
set_tests_properties(cli.table_refuses_panda PROPERTIES FIXTURES_REQUIRED plan_panda)

# Robustness campaigns: shards merge into the single run's bytes, a run reproduces alone, bad input
# exits 2 (tests/cli/sweep_test.py).
add_test(NAME cli.sweep_shards_and_runs
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.py $<TARGET_FILE:cograsp>
                 ${PROJECT_SOURCE_DIR}/examples/paper_moderate.yaml ${CMAKE_CURRENT_BINARY_DIR}/plan_moderate
                 ${CMAKE_CURRENT_BINARY_DIR}/sweep)
set_tests_properties(cli.sweep_shards_and_runs PROPERTIES LABELS integration FIXTURES_REQUIRED table_moderate)
# check reads a scenario's sweep block as sweep does: a bad distribution exits 2 before any run.
file(READ ${PROJECT_SOURCE_DIR}/examples/paper_moderate.yaml moderate_text)
string(REPLACE "robots/" "${PROJECT_SOURCE_DIR}/examples/robots/" moderate_text "${moderate_text}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_sweep_block.yaml "${moderate_text}\nsweep:\n  friction_coefficient: {normal: [0.5, -0.1]}\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/good_sweep_block.yaml "${moderate_text}\nsweep:\n  friction_coefficient: {normal: [0.5, 0.1]}\n")
cograsp_cli_test(check_bad_sweep_block EXIT 2 OUTPUT "bad_sweep_block.yaml:[0-9]+: sweep.friction_coefficient.normal.1.: a standard deviation must be >= 0"
                 ARGS check ${CMAKE_CURRENT_BINARY_DIR}/bad_sweep_block.yaml)
cograsp_cli_test(check_good_sweep_block EXIT 0 OUTPUT "paper_moderate"
                 ARGS check ${CMAKE_CURRENT_BINARY_DIR}/good_sweep_block.yaml)
