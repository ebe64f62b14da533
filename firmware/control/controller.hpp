// The controller of both robots: one cycle every 400 µs in a fixed order — read sensors, supervisor,
// both robots' admittance (eq. 10) and position loops, write drives. Written once over the scalar
// policy P (FixedControl in the image, DoubleControl as the host reference) and over the reference
// source R (the table interpolator, or an adapter of it).
//
// Every cycle runs the same arithmetic whatever the mode: the mode only selects what is integrated,
// which sample is read and which torque limit applies, so the instruction count hardly varies.
#pragma once

#include <cstdint>

#include "firmware/control/faults.hpp"
#include "firmware/control/grasp_force.hpp"
#include "firmware/control/position_loop.hpp"
#include "hal/cycle_clock.hpp"
#include "hal/drive.hpp"
#include "hal/ft_sensor.hpp"
#include "tables/reader/table_error.hpp"

namespace cograsp::control {

// F/T bias: the mean over 2^6 cycles (below the 2^7 at which 400 N per sample could saturate the sum).
inline constexpr int kTareCyclesLog2 = 6;

template <class P>
struct CycleInputs {
  using H = typename P::Hal;
  hal::CycleTiming timing;
  hal::DriveFeedback<H> drives[kRobots][kJoints];
  hal::FtSample<H> ft[kRobots];
};

template <class P>
struct CycleOutputs {
  hal::DriveCommand<typename P::Hal> drives[kRobots][kJoints];
};

// One robot's state, public for logging and tests.
template <class P>
struct RobotState {
  using Q = typename P::Model;
  AdmittanceState<P> admittance;
  AdmittanceResult<P> result;
  JointMeasurement<P> measured;
  model::ToolWrench<Q> wrench;  // measured, bias removed: exerted by the tool, contact frame
  model::ToolWrench<Q> bias;    // of the raw wrench, from the tare
  model::ToolWrench<Q> bias_sum;
  model::ToolWrench<Q> feed_forward_wrench;  // the last wrench that passed the sensor checks
  typename Q::Force normal_force;            // measured f_N = -f_x (the pad pushes along -x)
  PositionLoopOutput<P> loop;
  std::uint32_t ft_counter = 0;
  std::uint32_t ft_unchanged = 0;           // cycles the F/T counter stood still
  std::uint32_t drive_stale[kJoints] = {};  // cycles without fresh feedback per drive
};

template <class P, class R>
class Controller {
 public:
  using Q = typename P::Model;
  using H = typename P::Hal;
  using Inputs = CycleInputs<P>;
  using Outputs = CycleOutputs<P>;

  Controller(const ControllerConfig<P>& config, const R& references) : config_(&config), references_(&references) {}

  // The table check's result, before the first cycle: anything but ok keeps the drives disabled.
  void boot(tables::TableError table) {
    mode_ = Mode::enabling;
    mode_cycles_ = UINT32_MAX;  // the first step makes it 0
    if (table != tables::TableError::ok) {
      latch(Fault::table_refused, 0, 0);
      fault_.table_error = static_cast<std::uint8_t>(table);
    }
  }

  void step(const CycleInputs<P>& in, CycleOutputs<P>& out) {
    measure(in);
    supervise(in);
    tables::RobotReferenceT<Q> ref[kRobots];
    references_->at(sample_, ref);
    regulate_grasp_force(ref);
    control(ref, out);
    ++cycle_;
  }

  Mode mode() const { return mode_; }
  const FaultRecord& fault() const { return fault_; }
  std::uint32_t sample() const { return sample_; }
  std::uint32_t cycle() const { return cycle_; }
  const RobotState<P>& robot(int r) const { return robots_[r]; }
  const GraspForceState<P>& grasp_force(int r) const { return grasp_force_[r]; }

 private:
  using Force = typename Q::Force;
  using Torque = typename Q::Torque;
  using Real = typename Q::Real;

  // Joint values from the drives; the wrench from the F/T sensor, in the contact frame, as the tool
  // exerts it: h = -(R_TS f_S, R_TS m_S + p_TS x R_TS f_S), minus the bias.
  void measure(const CycleInputs<P>& in) {
    for (int r = 0; r < kRobots; ++r) {
      const RobotConfig<P>& c = config_->robots[r];
      RobotState<P>& s = robots_[r];
      for (int j = 0; j < kJoints; ++j) {
        const hal::DriveFeedback<H>& d = in.drives[r][j];
        s.measured.q[j] = num::narrow<typename Q::Angle>(d.position * c.inverse_gear[j]);
        s.measured.dq[j] = num::narrow<typename Q::AngularVelocity>(d.velocity * c.inverse_gear[j]);
        s.drive_stale[j] = d.fresh ? 0u : saturating_increment(s.drive_stale[j]);
      }
      const hal::FtSample<H>& ft = in.ft[r];
      const num::Vec3<Force> f_s{num::narrow<Force>(ft.force.x), num::narrow<Force>(ft.force.y),
                                 num::narrow<Force>(ft.force.z)};
      const num::Vec3<Torque> m_s{num::narrow<Torque>(ft.moment.x), num::narrow<Torque>(ft.moment.y),
                                  num::narrow<Torque>(ft.moment.z)};
      const num::Vec3<Force> f_t = num::narrow_v<Force>(c.sensor_rotation * f_s);
      const num::Vec3<Torque> m_t =
          num::narrow_v<Torque>(c.sensor_rotation * m_s) + num::narrow_v<Torque>(num::cross(c.sensor_origin, f_t));
      raw_wrench_[r] = {-f_t, -m_t};
      s.wrench = {raw_wrench_[r].force - s.bias.force, raw_wrench_[r].moment - s.bias.moment};
      s.normal_force = -s.wrench.force.x;
      s.ft_unchanged = ft.counter == s.ft_counter ? saturating_increment(s.ft_unchanged) : 0u;
      s.ft_counter = ft.counter;
    }
  }

  // Faults first (the first latched is recorded, the most severe reaction rules), then the
  // transitions; mode_cycles_ is the index of this cycle within the current mode (0 on a mode's
  // first cycle).
  void supervise(const CycleInputs<P>& in) {
    const SupervisorConfig<P>& sc = config_->supervisor;
    mode_cycles_ = mode_cycles_ == UINT32_MAX ? 0 : mode_cycles_ + 1;
    const bool active = mode_ == Mode::tare || mode_ == Mode::press || mode_ == Mode::follow || mode_ == Mode::hold_end;
    const bool moving = mode_ == Mode::press || mode_ == Mode::follow || mode_ == Mode::hold_end;
    const bool carrying = mode_ == Mode::follow || mode_ == Mode::hold_end;
    const bool running = mode_ != Mode::refused && mode_ != Mode::quick_stop;
    bool all_enabled = true;
    for (int r = 0; r < kRobots; ++r) {
      const RobotState<P>& s = robots_[r];
      const hal::FtSample<H>& ft = in.ft[r];
      for (int j = 0; j < kJoints; ++j) {
        const hal::DriveStatus st = in.drives[r][j].status;
        all_enabled = all_enabled && st == hal::DriveStatus::enabled;
        if (running && (st == hal::DriveStatus::fault || (active && st != hal::DriveStatus::enabled)))
          latch(Fault::drive_fault, r, j);
        if (running && s.drive_stale[j] >= sc.drive_timeout_cycles) latch(Fault::drive_timeout, r, j);
      }
      if (active && ft.error) latch(Fault::ft_error, r, 0);
      for (int i = 0; i < 6; ++i)
        if (active && ((ft.saturated >> i) & 1u)) latch(Fault::ft_saturated, r, i);
      if (active && s.ft_unchanged >= sc.ft_stale_cycles) latch(Fault::ft_stale, r, 0);
      for (int i = 0; i < 3; ++i) {
        const Force f = num::narrow<Force>(ft.force[i]);
        const Torque m = num::narrow<Torque>(ft.moment[i]);
        if (active && (f >= sc.ft_force_range || f <= -sc.ft_force_range)) latch(Fault::ft_out_of_range, r, i);
        if (active && (m >= sc.ft_moment_range || m <= -sc.ft_moment_range)) latch(Fault::ft_out_of_range, r, i + 3);
      }
      for (int j = 0; j < kJoints; ++j) {
        const typename Q::Angle e = s.admittance.q_c[j] - s.measured.q[j];
        if (moving && (e > sc.following_error_limit || e < -sc.following_error_limit))
          latch(Fault::following_error, r, j);
      }
      if (moving && s.result.pivot_min < num::narrow<typename P::JacobianEntry>(sc.singular_pivot_min))
        latch(Fault::singular, r, 0);
      if (carrying && s.normal_force < sc.grasp_force_min) latch(Fault::grasp_force_low, r, 0);
      if (carrying && s.normal_force > sc.grasp_force_max) latch(Fault::grasp_force_high, r, 0);
      const typename Q::Length delta = grasp_force_[r].penetration_correction;
      const typename Q::Length delta_max = config_->grasp_force.correction_max;
      if (moving && (delta >= delta_max || delta <= -delta_max)) latch(Fault::grasp_correction_limit, r, 0);
    }
    if (running && mode_ != Mode::enabling && in.timing.overrun) latch(Fault::cycle_overrun, 0, 0);

    // Transitions of the modes without a fault.
    const std::uint32_t last = references_->sample_count() - 1;
    switch (mode_) {
      case Mode::enabling:
        if (all_enabled)
          enter(Mode::tare);
        else if (mode_cycles_ >= sc.enable_timeout_cycles)
          latch(Fault::enable_timeout, 0, 0);
        break;
      case Mode::tare:
        if (mode_cycles_ >= (1u << kTareCyclesLog2)) enter(Mode::press);
        break;
      case Mode::press: {
        // In the band, and (with the regulation) on the planned force: f_N* − f_N of the last cycle,
        // low-passed.
        const Force tolerance = config_->grasp_force.settle_tolerance;
        bool settled = true;
        for (int r = 0; r < kRobots; ++r) {
          const Force f = robots_[r].normal_force, e = grasp_force_[r].settle_error;
          settled = settled && f > sc.press_force_min && f < sc.press_force_max && e < tolerance && e > -tolerance;
        }
        settled_cycles_ = settled ? settled_cycles_ + 1 : 0;
        if (settled_cycles_ >= sc.press_settle_cycles)
          enter(Mode::follow);
        else if (mode_cycles_ >= sc.press_timeout_cycles)
          latch(Fault::press_timeout, 0, 0);
        break;
      }
      case Mode::follow:
        if (mode_cycles_ >= last) enter(Mode::hold_end);
        break;
      default:
        break;
    }
    // The sample: 0 until following, one per cycle while following, the last one at the end; a
    // fault holds the sample it met.
    if (mode_ == Mode::follow)
      sample_ = mode_cycles_;
    else if (mode_ == Mode::hold_end)
      sample_ = last;
    else if (mode_ != Mode::fault_hold && mode_ != Mode::quick_stop)
      sample_ = 0;
  }

  // The penetration correction δ of both robots (grasp_force.hpp), towards the planned f_N of the
  // sample in use.
  void regulate_grasp_force(const tables::RobotReferenceT<Q> (&ref)[kRobots]) {
    const Force planned[kRobots] = {ref[0].normal_force, ref[1].normal_force};
    const Force measured[kRobots] = {robots_[0].normal_force, robots_[1].normal_force};
    grasp_force_step(config_->grasp_force, mode_ == Mode::press, mode_ == Mode::follow || mode_ == Mode::hold_end,
                     planned, measured, grasp_force_);
  }

  void control(const tables::RobotReferenceT<Q> (&ref)[kRobots], CycleOutputs<P>& out) {
    const bool tracking = mode_ == Mode::enabling || mode_ == Mode::tare || mode_ == Mode::refused ||
                          mode_ == Mode::quick_stop;  // q_c follows the measured q
    const bool integrating = mode_ == Mode::press || mode_ == Mode::follow || mode_ == Mode::hold_end;
    const bool frozen = mode_ == Mode::fault_hold;
    const bool taring = mode_ == Mode::tare;
    const bool powered = mode_ != Mode::refused && mode_ != Mode::quick_stop;
    const int shift = frozen ? config_->supervisor.hold_torque_shift : 0;
    const typename Q::AngularAcceleration zero_acc = num::zero<typename Q::AngularAcceleration>();
    for (int r = 0; r < kRobots; ++r) {
      const RobotConfig<P>& c = config_->robots[r];
      RobotState<P>& s = robots_[r];
      // The wrench for the feed-forward: the measured one while the sensor is trusted.
      const bool sensor_ok = fault_.fault == Fault::none;
      s.feed_forward_wrench = sensor_ok ? s.wrench : s.feed_forward_wrench;
      // The penetration beyond the table's constant Δx0: the plan's motion-aware offset and δ.
      const typename Q::Length offset = num::select(config_->grasp_force.penetration_profile, ref[r].penetration_offset,
                                                    num::zero<typename Q::Length>());
      admittance_step(c, ref[r], s.admittance, s.feed_forward_wrench, grasp_force_[r].penetration_correction + offset,
                      s.result);
      // Integrated while pressing and following; frozen on a fault; the measured q while not yet
      // pressing (the compliant motion starts where the robot is).
      model::JointVector<typename Q::AngularAcceleration, kJoints> ddq{};
      for (int j = 0; j < kJoints; ++j) {
        ddq[j] = num::select(integrating, s.result.ddq_c[j], zero_acc);
        s.admittance.dq_c[j] =
            num::select(tracking || frozen, num::zero<typename Q::AngularVelocity>(), s.admittance.dq_c[j]);
      }
      integrate(s.admittance, ddq, config_->period);
      for (int j = 0; j < kJoints; ++j)
        s.admittance.q_c[j] = num::select(tracking, s.measured.q[j], s.admittance.q_c[j]);
      position_loop<P>(c, s.admittance, ddq, s.result.kinematics, s.measured, s.feed_forward_wrench, ref[r], !tracking,
                       shift, s.loop);
      for (int j = 0; j < kJoints; ++j) {
        hal::DriveCommand<H>& d = out.drives[r][j];
        d.enable = powered;
        d.quick_stop = mode_ == Mode::quick_stop;
        d.torque = num::select(powered, s.loop.motor_torque[j], num::zero<typename H::MotorTorque>());
      }
      // The tare sums the raw wrench; its last cycle sets the bias.
      for (int i = 0; i < 3; ++i) {
        s.bias_sum.force[i] = num::select(taring, s.bias_sum.force[i] + raw_wrench_[r].force[i], s.bias_sum.force[i]);
        s.bias_sum.moment[i] =
            num::select(taring, s.bias_sum.moment[i] + raw_wrench_[r].moment[i], s.bias_sum.moment[i]);
      }
      const bool tare_done = taring && mode_cycles_ + 1 == (1u << kTareCyclesLog2);
      for (int i = 0; i < 3; ++i) {
        s.bias.force[i] =
            num::select(tare_done, num::shift_down(s.bias_sum.force[i], kTareCyclesLog2), s.bias.force[i]);
        s.bias.moment[i] =
            num::select(tare_done, num::shift_down(s.bias_sum.moment[i], kTareCyclesLog2), s.bias.moment[i]);
      }
    }
  }

  void enter(Mode m) {
    mode_ = m;
    mode_cycles_ = 0;
    settled_cycles_ = 0;
  }

  // The first fault's record stays latched; the reaction escalates to the most severe one seen (a
  // drive fault while holding stops the drives), never back. Out of line: a cycle without a fault
  // only tests the conditions.
  [[gnu::noinline, gnu::cold]] void latch(Fault f, int robot, int channel) {
    if (fault_.fault == Fault::none)
      fault_ = {f, cycle_, static_cast<std::uint8_t>(robot), static_cast<std::uint8_t>(channel), 0};
    const Mode m = more_severe(mode_, reaction(f));
    mode_cycles_ = m == mode_ ? mode_cycles_ : 0;
    mode_ = m;
  }

  static std::uint32_t saturating_increment(std::uint32_t x) { return x == UINT32_MAX ? x : x + 1; }

  const ControllerConfig<P>* config_;
  const R* references_;
  RobotState<P> robots_[kRobots]{};
  GraspForceState<P> grasp_force_[kRobots]{};
  model::ToolWrench<Q> raw_wrench_[kRobots]{};
  Mode mode_ = Mode::refused;
  FaultRecord fault_{};
  std::uint32_t cycle_ = 0;
  std::uint32_t mode_cycles_ = 0;
  std::uint32_t settled_cycles_ = 0;
  std::uint32_t sample_ = 0;
};

}  // namespace cograsp::control
