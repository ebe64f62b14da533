// Every fault the supervisor knows, injected into a controller running the moderate paper plan: the
// expected mode and reason code in the very cycle the condition holds, and outputs that stay within
// the drive limits whatever the inputs (full-scale and garbage sensor values, huge following errors).
#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "firmware/app/control_cycle.hpp"
#include "tests/support/control_replay.hpp"

namespace cograsp::test {
namespace {

using control::Fault;
using control::Mode;

class Supervisor : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const char* d = std::getenv("COGRASP_PLAN_DIR");
    if (d) replay_ = new ControlReplay(d);
  }
  static void TearDownTestSuite() {
    delete replay_;
    replay_ = nullptr;
  }
  void SetUp() override {
    if (!replay_) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
    ASSERT_EQ(replay_->table_status, tables::TableError::ok);
    config_ = replay_->fixed_config;
    controller_ = std::make_unique<control::FixedController>(config_, *replay_->interpolator);
    controller_->boot(tables::TableError::ok);
  }

  // Nominal cycles until the controller is in `mode` (and `extra` cycles more).
  void run_until(Mode mode, int extra = 0) {
    for (int n = 0; n < 20000 && controller_->mode() != mode; ++n) step(replay_->inputs(*controller_));
    ASSERT_EQ(controller_->mode(), mode);
    for (int n = 0; n < extra; ++n) step(replay_->inputs(*controller_));
    ASSERT_EQ(controller_->fault().fault, Fault::none);
  }

  control::FixedCycleOutputs step(const control::FixedCycleInputs& in) {
    control::FixedCycleOutputs out{};
    controller_->step(in, out);
    // Whatever happened: every torque within its drive's limit, zero when not powered.
    for (int r = 0; r < 2; ++r)
      for (int j = 0; j < 6; ++j) {
        const auto t = out.drives[r][j].torque, lim = config_.robots[r].motor_torque_limit[j];
        EXPECT_LE(t, lim);
        EXPECT_GE(t, -lim);
      }
    return out;
  }

  // One cycle with the nominal inputs changed by `edit`; returns its outputs.
  control::FixedCycleOutputs inject(const std::function<void(control::FixedCycleInputs&)>& edit) {
    control::FixedCycleInputs in = replay_->inputs(*controller_);
    edit(in);
    return step(in);
  }

  void expect(Mode mode, Fault fault, int robot = -1, int channel = -1) {
    EXPECT_EQ(controller_->mode(), mode) << control::describe(controller_->mode());
    EXPECT_EQ(controller_->fault().fault, fault) << control::describe(controller_->fault().fault);
    if (robot >= 0) {
      EXPECT_EQ(controller_->fault().robot, robot);
    }
    if (channel >= 0) {
      EXPECT_EQ(controller_->fault().channel, channel);
    }
    EXPECT_EQ(controller_->fault().cycle + 1, controller_->cycle()) << "latched in the last cycle";
  }

  static ControlReplay* replay_;
  control::FixedControllerConfig config_{};
  std::unique_ptr<control::FixedController> controller_;
};

ControlReplay* Supervisor::replay_ = nullptr;

using FixedForce = hal::FixedFormats::Force;
using FixedMoment = hal::FixedFormats::Torque;

TEST_F(Supervisor, RefusesATableForOtherRobotsAndNeverEnables) {
  control::FixedControllerConfig other = config_;
  other.model_hash ^= 1;
  tables::TableView view;
  const tables::TableError e = control::open_table(other, replay_->table.data(), replay_->table.size(), view);
  EXPECT_EQ(e, tables::TableError::model_mismatch);
  control::FixedController c(other, *replay_->interpolator);
  c.boot(e);
  control::FixedCycleOutputs out{};
  c.step(replay_->inputs(c), out);
  EXPECT_EQ(c.mode(), Mode::refused);
  EXPECT_EQ(c.fault().fault, Fault::table_refused);
  EXPECT_EQ(c.fault().table_error, static_cast<int>(tables::TableError::model_mismatch));
  for (int j = 0; j < 6; ++j) {
    EXPECT_FALSE(out.drives[0][j].enable);
    EXPECT_EQ(out.drives[0][j].torque.raw, 0);
  }
}

TEST_F(Supervisor, RunsThroughEveryModeWithoutAFault) {
  run_until(Mode::tare);
  run_until(Mode::press);
  run_until(Mode::follow);
  run_until(Mode::hold_end, 10);
}

TEST_F(Supervisor, DriveFaultQuickStops) {
  run_until(Mode::follow, 100);
  const auto out = inject([](auto& in) { in.drives[1][2].status = hal::DriveStatus::fault; });
  expect(Mode::quick_stop, Fault::drive_fault, 1, 2);
  for (int j = 0; j < 6; ++j) {
    EXPECT_TRUE(out.drives[0][j].quick_stop);
    EXPECT_EQ(out.drives[0][j].torque.raw, 0);
  }
}

TEST_F(Supervisor, DriveLeavingOperationEnabledQuickStops) {
  run_until(Mode::press, 5);
  inject([](auto& in) { in.drives[0][5].status = hal::DriveStatus::disabled; });
  expect(Mode::quick_stop, Fault::drive_fault, 0, 5);
}

TEST_F(Supervisor, DriveTimeoutAfterItsCycles) {
  run_until(Mode::follow, 10);
  for (std::uint32_t n = 1; n < config_.supervisor.drive_timeout_cycles; ++n) {
    inject([](auto& in) { in.drives[0][1].fresh = false; });
    ASSERT_EQ(controller_->mode(), Mode::follow) << n;
  }
  inject([](auto& in) { in.drives[0][1].fresh = false; });
  expect(Mode::quick_stop, Fault::drive_timeout, 0, 1);
}

TEST_F(Supervisor, DrivesThatNeverEnable) {
  for (std::uint32_t n = 0; n < config_.supervisor.enable_timeout_cycles; ++n) {
    inject([](auto& in) { in.drives[1][4].status = hal::DriveStatus::enabling; });
    ASSERT_EQ(controller_->mode(), Mode::enabling) << n;
  }
  inject([](auto& in) { in.drives[1][4].status = hal::DriveStatus::enabling; });
  expect(Mode::quick_stop, Fault::enable_timeout);
}

TEST_F(Supervisor, SensorErrorHolds) {
  run_until(Mode::follow, 50);
  inject([](auto& in) { in.ft[1].error = true; });
  expect(Mode::fault_hold, Fault::ft_error, 1, 0);
}

TEST_F(Supervisor, SensorSaturationHolds) {
  run_until(Mode::press, 3);
  inject([](auto& in) { in.ft[0].saturated = 1u << 4; });
  expect(Mode::fault_hold, Fault::ft_saturated, 0, 4);
}

TEST_F(Supervisor, StaleSensorHolds) {
  run_until(Mode::follow, 20);
  const std::uint32_t frozen = replay_->inputs(*controller_).ft[1].counter - 1;  // the last one seen
  for (std::uint32_t n = 0; n < config_.supervisor.ft_stale_cycles; ++n) {
    inject([&](auto& in) { in.ft[1].counter = frozen; });
    if (n + 1 < config_.supervisor.ft_stale_cycles) {
      ASSERT_EQ(controller_->mode(), Mode::follow) << n;
    }
  }
  expect(Mode::fault_hold, Fault::ft_stale, 1, 0);
}

TEST_F(Supervisor, GarbageSensorBitPatternsAreOutOfRange) {
  run_until(Mode::follow, 20);
  inject([](auto& in) { in.ft[0].force.y = FixedForce::from_raw(INT32_MIN); });
  expect(Mode::fault_hold, Fault::ft_out_of_range, 0, 1);
  // Held: q_c stands still and the torque limit is halved, whatever the sensor says next.
  const auto q_c = controller_->robot(0).admittance.q_c;
  const auto out = inject([](auto& in) {
    in.ft[0].force.x = FixedForce::from_raw(INT32_MAX);
    in.ft[0].moment.z = FixedMoment::from_raw(INT32_MIN);
  });
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(controller_->robot(0).admittance.q_c[j], q_c[j]);
    const auto half = num::shift_down(config_.robots[0].motor_torque_limit[j], 1);
    EXPECT_LE(out.drives[0][j].torque, half);
    EXPECT_GE(out.drives[0][j].torque, -half);
  }
}

TEST_F(Supervisor, FullScaleMomentIsOutOfRange) {
  run_until(Mode::press, 2);
  inject([&](auto& in) {
    in.ft[1].moment.y = num::to_fixed_as<FixedMoment>(num::to_double(config_.supervisor.ft_moment_range));
  });
  expect(Mode::fault_hold, Fault::ft_out_of_range, 1, 4);
}

TEST_F(Supervisor, HugeFollowingErrorHolds) {
  run_until(Mode::follow, 30);
  inject([](auto& in) { in.drives[0][2].position = hal::FixedFormats::MotorAngle::from_raw(INT32_MAX); });
  expect(Mode::fault_hold, Fault::following_error, 0, 2);
}

TEST_F(Supervisor, FollowingErrorJustBeyondTheLimit) {
  run_until(Mode::follow, 30);
  const double G = 1 / replay_->double_config.robots[1].inverse_gear[3];
  const double limit = replay_->double_config.supervisor.following_error_limit;
  inject([&](auto& in) {
    const double q = num::to_double(controller_->robot(1).admittance.q_c[3]);
    in.drives[1][3].position = num::to_fixed_as<hal::FixedFormats::MotorAngle>((q - 1.02 * limit) * G);
  });
  expect(Mode::fault_hold, Fault::following_error, 1, 3);
}

TEST_F(Supervisor, GraspForceBelowTheSafetyBand) {
  run_until(Mode::follow, 100);
  inject([](auto& in) { in.ft[0].force.x = num::to_fixed_as<FixedForce>(1.5 + 5.0); });  // 5 N after the bias
  expect(Mode::fault_hold, Fault::grasp_force_low, 0, 0);
}

TEST_F(Supervisor, GraspForceAboveTheSafetyBand) {
  run_until(Mode::hold_end);
  inject([](auto& in) { in.ft[1].force.x = num::to_fixed_as<FixedForce>(300.0); });
  expect(Mode::fault_hold, Fault::grasp_force_high, 1, 0);
}

TEST_F(Supervisor, CycleOverrunHolds) {
  run_until(Mode::follow, 5);
  inject([](auto& in) { in.timing.overrun = true; });
  expect(Mode::fault_hold, Fault::cycle_overrun);
}

// The paper's law (no regulation): only the press timeout ends a press that does not settle.
TEST_F(Supervisor, PressThatNeverReachesTheGraspForce) {
  config_.grasp_force.gain = control::FixedControl::ForceCorrectionGain{0};
  run_until(Mode::press);
  for (std::uint32_t n = 1; n < config_.supervisor.press_timeout_cycles; ++n) {
    inject([](auto& in) { in.ft[0].force.x = num::to_fixed_as<FixedForce>(40.0); });
    ASSERT_EQ(controller_->mode(), Mode::press) << n;
  }
  inject([](auto& in) { in.ft[0].force.x = num::to_fixed_as<FixedForce>(40.0); });
  expect(Mode::fault_hold, Fault::press_timeout);
}

// With the regulation the same press deepens the penetration step by step (each step g e, at most
// the rate limit, recomputed here) until the correction reaches its bound; the next cycle holds.
TEST_F(Supervisor, PressThatNeverReachesTheGraspForceEndsAtTheCorrectionLimit) {
  const auto& g = config_.grasp_force;
  ASSERT_GT(g.gain.raw, 0);
  run_until(Mode::press);
  const double limit = num::to_double(g.correction_max), step_max = num::to_double(g.step_max);
  double delta = num::to_double(controller_->grasp_force(0).penetration_correction);
  int cycles = 0;
  while (delta < limit) {
    ASSERT_EQ(controller_->mode(), Mode::press) << cycles;
    inject([](auto& in) { in.ft[0].force.x = num::to_fixed_as<FixedForce>(40.0); });
    const double e = num::to_double(controller_->grasp_force(0).force_error);
    const double expected = std::min(limit, delta + std::min(num::to_double(g.gain) * e, step_max));
    const double now = num::to_double(controller_->grasp_force(0).penetration_correction);
    ASSERT_NEAR(now, expected, 1e-8) << cycles;
    delta = now;
    ++cycles;
  }
  EXPECT_EQ(controller_->fault().fault, Fault::none) << "at the bound, not yet beyond";
  EXPECT_GT(cycles, 100);  // 20 mm at most 0.1 mm per cycle
  inject([](auto& in) { in.ft[0].force.x = num::to_fixed_as<FixedForce>(40.0); });
  expect(Mode::fault_hold, Fault::grasp_correction_limit, 0, 0);
}

TEST_F(Supervisor, SingularJacobianHolds) {
  config_.supervisor.singular_pivot_min = num::to_fixed_as<control::FixedControl::Model::Real>(1.9);
  run_until(Mode::tare);
  run_until(Mode::press);
  inject([](auto&) {});
  expect(Mode::fault_hold, Fault::singular);
}

// A threshold at its edge: one fresh run gets `inside` for a cycle and must not fault, another gets
// `outside` and must latch `fault` in that very cycle.
struct Edge {
  Mode mode;  // where the edge is probed, after 20 nominal cycles there
  std::function<void(control::FixedCycleInputs&)> inside, outside;
  Fault fault;
  int robot, channel;
};

class SupervisorEdges : public Supervisor {
 protected:
  void probe(const Edge& e) {
    for (const bool out : {false, true}) {
      controller_ = std::make_unique<control::FixedController>(config_, *replay_->interpolator);
      controller_->boot(tables::TableError::ok);
      run_until(e.mode, 20);
      inject(out ? e.outside : e.inside);
      if (out) {
        expect(control::reaction(e.fault), e.fault, e.robot, e.channel);
      } else {
        EXPECT_EQ(controller_->fault().fault, Fault::none) << control::describe(controller_->fault().fault);
        EXPECT_EQ(controller_->mode(), e.mode);
      }
    }
  }
  // The F/T force along x that the controller reads as normal force f_N (the tare took 1.5 N of
  // bias from the replay's sensor).
  static FixedForce reads_as_normal_force(double f_N) { return num::to_fixed_as<FixedForce>(1.5 + f_N); }
};

TEST_F(SupervisorEdges, GraspForceBandLow) {
  const double lo = num::to_double(config_.supervisor.grasp_force_min);
  probe({Mode::follow, [&](auto& in) { in.ft[0].force.x = reads_as_normal_force(lo + 0.01); },
         [&](auto& in) { in.ft[0].force.x = reads_as_normal_force(lo - 0.01); }, Fault::grasp_force_low, 0, 0});
}

TEST_F(SupervisorEdges, GraspForceBandHigh) {
  const double hi = num::to_double(config_.supervisor.grasp_force_max);
  probe({Mode::follow, [&](auto& in) { in.ft[1].force.x = reads_as_normal_force(hi - 0.01); },
         [&](auto& in) { in.ft[1].force.x = reads_as_normal_force(hi + 0.01); }, Fault::grasp_force_high, 1, 0});
}

TEST_F(SupervisorEdges, FollowingError) {
  const double G = 1 / replay_->double_config.robots[1].inverse_gear[3];
  const double limit = replay_->double_config.supervisor.following_error_limit;
  auto off_by = [&](double e) {
    return [this, G, e](control::FixedCycleInputs& in) {
      const double q = num::to_double(controller_->robot(1).admittance.q_c[3]);
      in.drives[1][3].position = num::to_fixed_as<hal::FixedFormats::MotorAngle>((q - e) * G);
    };
  };
  probe({Mode::follow, off_by(0.99 * limit), off_by(1.01 * limit), Fault::following_error, 1, 3});
}

TEST_F(SupervisorEdges, ForceSensorRange) {
  const double range = num::to_double(config_.supervisor.ft_force_range);
  probe({Mode::follow, [&](auto& in) { in.ft[0].force.y = num::to_fixed_as<FixedForce>(-(range - 0.01)); },
         [&](auto& in) { in.ft[0].force.y = num::to_fixed_as<FixedForce>(-range); }, Fault::ft_out_of_range, 0, 1});
}

TEST_F(SupervisorEdges, MomentSensorRange) {
  const double range = num::to_double(config_.supervisor.ft_moment_range);
  probe({Mode::press, [&](auto& in) { in.ft[1].moment.z = num::to_fixed_as<FixedMoment>(range - 0.001); },
         [&](auto& in) { in.ft[1].moment.z = num::to_fixed_as<FixedMoment>(range); }, Fault::ft_out_of_range, 1, 5});
}

// A fault of either class, injected over the cycles it needs.
struct Injection {
  const char* name;
  Fault fault;
  Mode reaction;
  std::function<void(control::FixedCycleInputs&)> edit;
  std::uint32_t cycles;
};

// Every drive of both robots: held (enabled, torque within half its limit) or quick-stopped.
void expect_all_drives(const control::FixedCycleOutputs& out, const control::FixedControllerConfig& config, Mode mode,
                       const std::string& what) {
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) {
      const auto& d = out.drives[r][j];
      if (mode == Mode::quick_stop) {
        EXPECT_TRUE(d.quick_stop) << what << ", robot " << r << " joint " << j;
        EXPECT_FALSE(d.enable) << what << ", robot " << r << " joint " << j;
        EXPECT_EQ(d.torque.raw, 0) << what << ", robot " << r << " joint " << j;
      } else {
        const auto half = num::shift_down(config.robots[r].motor_torque_limit[j], 1);
        EXPECT_FALSE(d.quick_stop) << what << ", robot " << r << " joint " << j;
        EXPECT_TRUE(d.enable) << what << ", robot " << r << " joint " << j;
        EXPECT_LE(d.torque, half) << what << ", robot " << r << " joint " << j;
        EXPECT_GE(d.torque, -half) << what << ", robot " << r << " joint " << j;
      }
    }
}

// The first fault's record stays; the reaction is the most severe seen: a drive fault or timeout
// while holding stops every drive, and a hold-class fault after a quick stop leaves it stopped.
TEST_F(Supervisor, TheReactionEscalatesToTheMostSevereFaultSeenInEitherOrder) {
  const std::vector<Injection> hold = {
      {"F/T error", Fault::ft_error, Mode::fault_hold, [](auto& in) { in.ft[1].error = true; }, 1},
      {"cycle overrun", Fault::cycle_overrun, Mode::fault_hold, [](auto& in) { in.timing.overrun = true; }, 1},
      {"grasp force low", Fault::grasp_force_low, Mode::fault_hold,
       [](auto& in) { in.ft[0].force.x = num::to_fixed_as<FixedForce>(1.5 + 5.0); }, 1},
      {"following error", Fault::following_error, Mode::fault_hold,
       [](auto& in) { in.drives[0][2].position = hal::FixedFormats::MotorAngle::from_raw(INT32_MAX); }, 1}};
  const std::vector<Injection> stop = {
      {"drive fault", Fault::drive_fault, Mode::quick_stop,
       [](auto& in) { in.drives[1][5].status = hal::DriveStatus::fault; }, 1},
      {"drive timeout", Fault::drive_timeout, Mode::quick_stop, [](auto& in) { in.drives[0][1].fresh = false; },
       config_.supervisor.drive_timeout_cycles}};
  for (const Injection& h : hold)
    for (const Injection& q : stop)
      for (const bool hold_first : {true, false}) {
        const Injection& first = hold_first ? h : q;
        const Injection& second = hold_first ? q : h;
        const std::string what = std::string(first.name) + " then " + second.name;
        controller_ = std::make_unique<control::FixedController>(config_, *replay_->interpolator);
        controller_->boot(tables::TableError::ok);
        run_until(Mode::follow, 10);
        control::FixedCycleOutputs out{};
        for (std::uint32_t n = 0; n < first.cycles; ++n) out = inject(first.edit);
        ASSERT_EQ(controller_->mode(), first.reaction) << what;
        ASSERT_EQ(controller_->fault().fault, first.fault) << what;
        expect_all_drives(out, config_, first.reaction, what + ", after the first");
        for (std::uint32_t n = 0; n < second.cycles; ++n) out = inject(second.edit);
        EXPECT_EQ(controller_->mode(), Mode::quick_stop) << what;
        EXPECT_EQ(controller_->fault().fault, first.fault) << what << ": the first record stays";
        expect_all_drives(out, config_, Mode::quick_stop, what + ", after the second");
        for (int n = 0; n < 3; ++n) out = step(replay_->inputs(*controller_));
        EXPECT_EQ(controller_->mode(), Mode::quick_stop) << what << ": never back";
        expect_all_drives(out, config_, Mode::quick_stop, what + ", later");
      }
}

}  // namespace
}  // namespace cograsp::test

namespace cograsp::test {
namespace {

using H = hal::FixedFormats;

// A loopback HAL: drives that are where they were commanded to hold (the replay's ideal position
// loop), an F/T sensor that reads what the test sets, a clock that counts.
struct LoopbackDrive : hal::Drive<H> {
  hal::DriveFeedback<H> next{};
  hal::DriveCommand<H> last{};
  int commands = 0;
  virtual ~LoopbackDrive() = default;
  hal::DriveFeedback<H> feedback() override { return next; }
  void command(const hal::DriveCommand<H>& c) override { last = c, ++commands; }
};
struct LoopbackFt : hal::FtSensor<H> {
  hal::FtSample<H> next{};
  virtual ~LoopbackFt() = default;
  hal::FtSample<H> sample() override { return next; }
};
struct CountingClock : hal::CycleClock {
  std::uint32_t cycle = 0;
  virtual ~CountingClock() = default;
  hal::CycleTiming wait_for_next_cycle() override { return {cycle++, false}; }
};

TEST(ControlCycle, ReadsEveryDeviceStepsAndWritesEveryDrive) {
  const char* d = std::getenv("COGRASP_PLAN_DIR");
  if (!d) GTEST_SKIP() << "COGRASP_PLAN_DIR not set (ctest sets it)";
  const ControlReplay replay(d);
  control::FixedController c(replay.fixed_config, *replay.interpolator);
  c.boot(replay.table_status);
  LoopbackDrive drives[2][6];
  LoopbackFt ft[2];
  CountingClock clock;
  app::Hardware<control::FixedControl> hw{&clock, {}, {&ft[0], &ft[1]}};
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) hw.drives[r][j] = &drives[r][j];
  for (int n = 0; n < 200; ++n) {
    const control::FixedCycleInputs in = replay.inputs(c);
    for (int r = 0; r < 2; ++r) {
      for (int j = 0; j < 6; ++j) drives[r][j].next = in.drives[r][j];
      ft[r].next = in.ft[r];
    }
    app::run_cycle(hw, c);
  }
  EXPECT_EQ(clock.cycle, 200u);
  EXPECT_EQ(c.mode(), Mode::press);  // enabled, tared, pressing
  for (int r = 0; r < 2; ++r)
    for (int j = 0; j < 6; ++j) {
      EXPECT_EQ(drives[r][j].commands, 200);
      EXPECT_TRUE(drives[r][j].last.enable);
      EXPECT_EQ(drives[r][j].last.torque, c.robot(r).loop.motor_torque[j]);
      EXPECT_EQ(c.robot(r).measured.q[j],
                num::narrow<model::FixedQuantities::Angle>(drives[r][j].next.position *
                                                           replay.fixed_config.robots[r].inverse_gear[j]));
    }
}

}  // namespace
}  // namespace cograsp::test
