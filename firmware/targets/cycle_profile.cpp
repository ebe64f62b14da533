// Where the controller cycle's instructions go, measured in the image (qemu -icount, SysTick): the
// SIL recording is replayed up to the middle of the follow phase, then each part of one robot's
// cycle is timed on that state. Prints '# part <name> instructions <n>' lines.
#include <cstdint>

#include "firmware/app/replay.hpp"
#include "firmware/app/text.hpp"
#include "firmware/control/position_loop.hpp"
#include "firmware/num/fixed_math.hpp"
#include "firmware/targets/mps2/calibration.hpp"
#include "firmware/targets/mps2/semihosting.hpp"
#include "firmware/targets/mps2/systick.hpp"

extern "C" {
extern const std::uint8_t cograsp_table_begin[], cograsp_table_end[];
extern const std::uint8_t cograsp_recording_begin[], cograsp_recording_end[];
int app_main();
}

namespace {

using namespace cograsp;
using target::semihost_write;
using target::SysTick;
namespace text = app::text;
using P = control::FixedControl;
using Q = P::Model;

app::ReplayView recording;
control::FixedControllerConfig config;
tables::TableView table;

// Results land in globals the compiler must assume are read.
model::ChainKinematics<Q, 6> kinematics;
model::Jacobian<Q, 6> J;
num::Matrix<P::JacobianEntry, 6, 6> Jinv;
num::Matrix<P::JacobianEntry, 6, 1> b;
model::JointMatrix<Q::Inertia, 6> M;
model::JointVector<Q::Torque, 6> tau;
control::AdmittanceResult<P> admittance;
control::PositionLoopOutput<P> loop;
tables::RobotReference refs[2];
control::FixedCycleOutputs outputs;

std::uint32_t ticks_per_10000 = 1;

template <class F>
void part(const char* name, F&& f) {
  std::uint32_t best = UINT32_MAX;
  for (int k = 0; k < 3; ++k) {  // the same work each time; the minimum drops a stray wrap
    const std::uint32_t t0 = SysTick::now();
    f();
    asm volatile("" ::: "memory");
    const std::uint32_t t = SysTick::elapsed(t0, SysTick::now());
    best = t < best ? t : best;
  }
  char line[120];
  char* at = text::put(line, "# part ");
  at = text::put(at, name);
  at = text::put(at, " instructions ");
  at = text::put_decimal(at, static_cast<std::uint32_t>(static_cast<std::uint64_t>(best) * 10000u / ticks_per_10000));
  *text::put(at, "\n") = '\0';
  semihost_write(line);
}

}  // namespace

extern "C" int app_main() {
  if (recording.open(cograsp_recording_begin,
                     static_cast<std::size_t>(cograsp_recording_end - cograsp_recording_begin)) != app::ReplayError::ok)
    return 2;
  recording.config(config);
  const tables::TableError status = control::open_table(
      config, cograsp_table_begin, static_cast<std::size_t>(cograsp_table_end - cograsp_table_begin), table);
  static const tables::TableInterpolator interpolator(table);
  static control::FixedController controller(config, interpolator);
  controller.boot(status);
  static control::FixedCycleInputs in;
  std::uint32_t n = 0;
  for (; n < recording.cycles() && !(controller.mode() == control::Mode::follow && controller.sample() >= 400); ++n) {
    recording.inputs(n, in);
    controller.step(in, outputs);
  }
  SysTick::start();
  ticks_per_10000 = target::ticks_per_10000_instructions();
  const control::RobotConfig<P>& c = config.robots[0];
  const control::RobotState<P>& s = controller.robot(0);
  part("forward_kinematics", [&] { model::forward_kinematics(c.chain, s.admittance.q_c, kinematics); });
  part("jacobian", [&] { model::jacobian(c.chain, kinematics, J); });
  part("jdot_qdot", [&] {
    const auto a = model::jdot_qdot(kinematics, J.angular, s.admittance.dq_c);
    tau[0] = num::narrow<Q::Torque>(a.linear.x);
  });
  part("solve_jacobian", [&] {
    b = num::Matrix<P::JacobianEntry, 6, 1>{};
    b(0, 0) = P::JacobianEntry::from_raw(1 << 21);
    model::solve_jacobian(model::jacobian_matrix<P::JacobianEntry>(J), b);
  });
  part("jacobian_matrix", [&] { Jinv = model::jacobian_matrix<P::JacobianEntry>(J); });
  part("one_division", [&] { b(1, 0) = num::divide<P::JacobianEntry>(b(0, 0), Jinv(2, 2)); });
  part("mass_matrix", [&] { model::mass_matrix(c.chain, kinematics.local, M); });
  part("rnea", [&] {
    model::RneaInput<Q, 6> rin{s.admittance.q_c, s.admittance.dq_c, s.result.ddq_c, c.gravity, s.wrench};
    model::rnea(c.chain, kinematics.local, rin, tau);
  });
  part("admittance_step",
       [&] { control::admittance_step(c, refs[0], s.admittance, s.wrench, Q::Length{}, admittance); });
  part("position_loop", [&] {
    control::position_loop(c, s.admittance, s.result.ddq_c, s.result.kinematics, s.measured, s.wrench, refs[0], true, 0,
                           loop);
  });
  part("table_both_robots", [&] { interpolator.at(controller.sample(), refs); });
  recording.inputs(n, in);
  part("controller_step_both_robots", [&] { controller.step(in, outputs); });
  return 0;
}
