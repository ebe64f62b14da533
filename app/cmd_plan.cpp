#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/plots.hpp"
#include "planner_host/planner/joint_check_report.hpp"
#include "planner_host/planner/plan.hpp"
#include "planner_host/scenario/joint_scenario.hpp"
#include "planner_host/scenario/scenario.hpp"

namespace cograsp::cli {

void add_plan_command(CLI::App& app, Commands& commands) {
  struct Options {
    std::string scenario, out;
    planner::PlanOptions plan;
    bool plots = true;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("plan", "Time-optimal jerk-limited motion (DP3) for a scenario, into a plan directory");
  cmd->add_option("SCENARIO", o->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--out", o->out, "Plan directory (plan.json, trajectory.csv, plots)")->required();
  const scenario::GridLimits& g = scenario::kGrid;
  cmd->add_option("--N_s", o->plan.N_s, "Path grid points (default: the scenario's)")
      ->check(CLI::Range(g.N_s_min, g.N_s_max));
  cmd->add_option("--N_z", o->plan.N_z,
                  "Values of z per grid point (default: the scenario's, in its proportion to N_s when --N_s is given)")
      ->check(CLI::Range(g.N_z_min, g.N_z_max));
  cmd->add_option("--N_ch", o->plan.N_ch, "Checkpoints per segment (default: the scenario's)")
      ->check(CLI::Range(g.N_ch_min, g.N_ch_max));
  cmd->add_option("--threads", o->plan.threads, "Threads for DP3")->capture_default_str()->check(CLI::Range(1, 256));
  cmd->add_option("--jerk-scale", o->plan.jerk_scale, "Multiply every jerk limit (for studies)")
      ->capture_default_str()
      ->check(positive());
  cmd->add_option("--time-scale", o->plan.time_scale,
                  "Slow the optimal motion down this many times (a speed override of 1/F: a first run on a new cell)")
      ->capture_default_str()
      ->check(finite_number([](double f) { return f >= 1 && f <= planner::kMaxTimeScale; },
                            "from 1 to " + std::to_string(static_cast<int>(planner::kMaxTimeScale))));
  cmd->add_option("--smoothness", o->plan.smoothness_weight,
                  "The refinement's price on the path jerk's variation: the fraction of t_e it may spend to remove "
                  "all of DP3's (never slower than DP3; 1 gives the smoothest, fewer jerk jumps, smaller tables)")
      ->capture_default_str()
      ->check(finite_number([](double w) { return w >= 0 && w <= planner::kMaxSmoothnessWeight; },
                            "from 0 to " + std::to_string(static_cast<int>(planner::kMaxSmoothnessWeight))));
  cmd->add_option("--time-limit", o->plan.time_limit_s,
                  "Seconds DP3 and its refinement may take before they give up (exit 2)")
      ->capture_default_str()
      ->check(positive());
  cmd->add_flag("!--no-refine", o->plan.refine, "Keep DP3's own profile (no refinement after it)");
  cmd->add_flag("!--no-plots", o->plots, "Skip the PNG plots");
  cmd->add_option_function<std::string>(
         "--export", [o](const std::string&) { o->plan.export_joint_trajectory = true; },
         "Also write trajectory.json: joint_trajectory, one ROS trajectory_msgs/JointTrajectory per robot")
      ->check(CLI::IsMember({"joint_trajectory"}));
  cmd->callback([&commands, o] {
    commands.action = [o] {
      o->plan.progress = [](const std::string& m) { std::cerr << "plan: " << m << '\n'; };
      require_output_directory(o->out, {"plan.json", "trajectory.csv", "trajectory.json", "plan.png", "speed.png"},
                               {o->scenario});
      auto task = planner::load_plan_task(o->scenario);
      // A path that leaves a joint's range between its waypoints still plans (the planner limits
      // speeds and torques, not positions); `check` fails it, and so will `verify`.
      if (scenario::scenario_mode(o->scenario) == "joint_space")
        for (const std::string& w :
             planner::joint_range_warnings(planner::joint_check_report(scenario::load_joint_scenario(o->scenario))))
          std::cerr << "plan: warning: the path leaves a joint's range: " << w << '\n';
      try {
        const planner::PlanResult r = planner::make_plan(*task, o->plan);
        const auto plan = planner::write_plan(o->out, *task, r, o->plan);
        if (o->plots && !write_plan_plots(o->out)) std::cerr << "plan: warning: plots not written\n";
        if (plan.contains("admittance") && plan["admittance"]["chosen_by"] == "planner") {
          const nlohmann::json& a = plan["admittance"];
          const nlohmann::json& pole = a["contact_loop"]["least_damped_moved_pole"];
          std::fprintf(stderr, "plan: admittance: auto: k_M,1 = %g", a["k_M"][0].get<double>());
          if (!pole.is_null())
            std::fprintf(stderr, " (the contact loop's least damped pole it moves: %.3f at %.1f Hz)",
                         pole["damping_ratio"].get<double>(), pole["frequency_hz"].get<double>());
          std::fprintf(stderr, "\n");
        }
        std::printf(
            "%s: t_e = %.4f s (DP3 %.4f s), second-order bound %.4f s, jerk limits cost %.1f %%; solve %.3f s "
            "(refinement %.3f s, %d steps), %ld transitions -> %s\n",
            task->name().c_str(), r.profile.duration_s, r.refine.dp3_duration_s, r.bound.duration_s,
            plan["jerk_price_percent"].get<double>(), r.solve_time_s, r.refine.time_s, r.refine.steps_taken,
            r.transitions, o->out.c_str());
        if (o->plan.smoothness_weight != planner::PlanOptions{}.smoothness_weight)
          std::printf(
              "%s: the refinement's smoothness price %g (--smoothness): the joints' jerk varies by %.1f "
              "limits (DP3 %.1f)\n",
              task->name().c_str(), o->plan.smoothness_weight,
              plan["smoothness"]["plan"]["jerk_variation_in_limits"].get<double>(),
              plan["smoothness"]["dp3"]["jerk_variation_in_limits"].get<double>());
        if (o->plan.time_scale != 1)
          std::printf("%s: written %g times slower (--time-scale): %.4f s\n", task->name().c_str(), o->plan.time_scale,
                      plan["duration_s"].get<double>());
        return 0;
      } catch (const planner::Infeasibility& e) {
        std::cerr << "cograsp: infeasible: " << o->scenario << ": " << e.what() << '\n';
        return 3;
      }
    };
  });
}

}  // namespace cograsp::cli
