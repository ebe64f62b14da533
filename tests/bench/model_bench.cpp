// Speed of the robot model for 6 joints (Racer 3 with drives), double and fixed point.
// Target (issue 2): double RNEA <= 1 µs on the development machine.
#include <benchmark/benchmark.h>

#include <random>

#include "firmware/model/fixed_model.hpp"
#include "planner_host/robot/fixed_chain.hpp"
#include "tests/support/chain_eval.hpp"

namespace cograsp::test {
namespace {

using namespace cograsp::robot;  // the chain conversions

struct Fixture {
  Chain6 chain = robot::make_chain<6>(racer3(), robot::DriveModel::with_drives);
  std::vector<Vec6> q, qd, qdd;
  Fixture() {
    std::mt19937 rng(1);
    const auto r = racer3();
    for (int i = 0; i < 256; ++i) {
      q.push_back(random_configuration(rng, r));
      qd.push_back(random_vector(rng, 5));
      qdd.push_back(random_vector(rng, 50));
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_Rnea(benchmark::State& state) {
  const Fixture& f = fixture();
  std::size_t i = 0;
  Vec6 tau{};
  for (auto _ : state) {
    model::rnea(f.chain, model::RneaInput<Q, 6>{f.q[i], f.qd[i], f.qdd[i], {0, 0, -9.81}, {V3::zero(), V3::zero()}},
                tau);
    benchmark::DoNotOptimize(tau);
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_Rnea);

void BM_MassMatrix(benchmark::State& state) {
  const Fixture& f = fixture();
  std::size_t i = 0;
  Mat6 M{};
  for (auto _ : state) {
    model::Array<model::Pose<Q>, 6> local{};
    model::joint_transforms(f.chain, f.q[i], local);
    model::mass_matrix(f.chain, local, M);
    benchmark::DoNotOptimize(M);
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_MassMatrix);

void BM_ForwardKinematicsAndJacobian(benchmark::State& state) {
  const Fixture& f = fixture();
  std::size_t i = 0;
  model::ChainKinematics<Q, 6> k{};
  model::Jacobian<Q, 6> J{};
  for (auto _ : state) {
    model::forward_kinematics(f.chain, f.q[i], k);
    model::jacobian(f.chain, k, J);
    benchmark::DoNotOptimize(J);
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_ForwardKinematicsAndJacobian);

void BM_JdotQdot(benchmark::State& state) {
  const Fixture& f = fixture();
  std::size_t i = 0;
  model::ChainKinematics<Q, 6> k{};
  model::forward_kinematics(f.chain, f.q[0], k);
  for (auto _ : state) {
    auto a = model::jdot_qdot(f.chain, k, f.qd[i]);
    benchmark::DoNotOptimize(a);
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_JdotQdot);

struct FixedFixture {
  model::FixedChain6 chain;
  std::vector<model::JointVector<FQ::Angle, 6>> q;
  std::vector<model::JointVector<FQ::AngularVelocity, 6>> qd;
  std::vector<model::JointVector<FQ::AngularAcceleration, 6>> qdd;
  FixedFixture() : chain(to_fixed_chain(fixture().chain)) {
    const Fixture& f = fixture();
    for (std::size_t i = 0; i < f.q.size(); ++i) {
      model::JointVector<FQ::Angle, 6> a{};
      model::JointVector<FQ::AngularVelocity, 6> v{};
      model::JointVector<FQ::AngularAcceleration, 6> c{};
      for (int j = 0; j < 6; ++j) {
        a[j] = num::to_fixed_as<FQ::Angle>(f.q[i][j]);
        v[j] = num::to_fixed_as<FQ::AngularVelocity>(f.qd[i][j]);
        c[j] = num::to_fixed_as<FQ::AngularAcceleration>(f.qdd[i][j]);
      }
      q.push_back(a), qd.push_back(v), qdd.push_back(c);
    }
  }
};

const FixedFixture& fixed_fixture() {
  static const FixedFixture f;
  return f;
}

void BM_FixedRnea(benchmark::State& state) {
  const FixedFixture& f = fixed_fixture();
  const num::Vec3<FQ::LinearAcceleration> g{FQ::LinearAcceleration{0}, FQ::LinearAcceleration{0},
                                            num::fixed_constant<FQ::LinearAcceleration::fraction_bits>(-9.81)};
  std::size_t i = 0;
  model::JointVector<FQ::Torque, 6> tau{};
  for (auto _ : state) {
    model::Array<model::Pose<FQ>, 6> local{};
    model::joint_transforms(f.chain, f.q[i], local);
    model::rnea(f.chain, local, model::RneaInput<FQ, 6>{f.q[i], f.qd[i], f.qdd[i], g, {{}, {}}}, tau);
    benchmark::DoNotOptimize(tau);
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_FixedRnea);

void BM_FixedForwardKinematicsAndJacobian(benchmark::State& state) {
  const FixedFixture& f = fixed_fixture();
  std::size_t i = 0;
  model::FixedKinematics6 k{};
  model::FixedJacobian6 J{};
  for (auto _ : state) {
    model::forward_kinematics(f.chain, f.q[i], k);
    model::jacobian(f.chain, k, J);
    benchmark::DoNotOptimize(J);
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_FixedForwardKinematicsAndJacobian);

void BM_FixedMassMatrix(benchmark::State& state) {
  const FixedFixture& f = fixed_fixture();
  std::size_t i = 0;
  model::JointMatrix<FQ::Inertia, 6> M{};
  for (auto _ : state) {
    model::Array<model::Pose<FQ>, 6> local{};
    model::joint_transforms(f.chain, f.q[i], local);
    model::mass_matrix(f.chain, local, M);
    benchmark::DoNotOptimize(M);
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_FixedMassMatrix);

void BM_FixedInverseJacobian(benchmark::State& state) {
  const FixedFixture& f = fixed_fixture();
  std::size_t i = 0;
  model::FixedKinematics6 k{};
  model::FixedJacobian6 J{};
  std::vector<model::JacobianMatrix> Js;
  for (const auto& q : f.q) {
    model::forward_kinematics(f.chain, q, k);
    model::jacobian(f.chain, k, J);
    Js.push_back(model::jacobian_matrix<model::JacobianEntry>(J));
  }
  model::JacobianMatrix X{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(model::inverse_jacobian(Js[i], X));
    benchmark::DoNotOptimize(X);
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_FixedInverseJacobian);

}  // namespace
}  // namespace cograsp::test

BENCHMARK_MAIN();
