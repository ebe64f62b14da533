// Speed of the double-precision robot model for 6 joints (Racer 3 with drives).
// Target (issue 2): RNEA <= 1 µs on the development machine.
#include <benchmark/benchmark.h>

#include <random>

#include "tests/support/chain_eval.hpp"

namespace cograsp::test {
namespace {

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

}  // namespace
}  // namespace cograsp::test

BENCHMARK_MAIN();
