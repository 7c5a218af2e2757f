// Cost of the core rotation maps and the quintic profile, the per-sample work of a trajectory
// block and of every platform IK call.
#include <benchmark/benchmark.h>

#include "mechsim/core/quintic_profile.hpp"
#include "mechsim/core/rotations.hpp"

namespace {

using namespace mechsim::core;

const Eigen::Vector3d kAngles(0.3, 1.1, -0.7), kRates(0.2, -0.5, 0.9), kAccelerations(-0.1, 0.4, 0.3);

void BM_ZyzToMatrix(benchmark::State& state) {
  Eigen::Vector3d zyz = kAngles;
  for (auto _ : state) {
    benchmark::DoNotOptimize(zyz);
    benchmark::DoNotOptimize(zyzToMatrix(zyz));
  }
}
BENCHMARK(BM_ZyzToMatrix);

void BM_MatrixToZyz(benchmark::State& state) {
  Eigen::Matrix3d R = zyzToMatrix(kAngles);
  for (auto _ : state) {
    benchmark::DoNotOptimize(R);
    benchmark::DoNotOptimize(matrixToZyz(R));
  }
}
BENCHMARK(BM_MatrixToZyz);

void BM_ZyzToQuaternion(benchmark::State& state) {
  Eigen::Vector3d zyz = kAngles;
  for (auto _ : state) {
    benchmark::DoNotOptimize(zyz);
    benchmark::DoNotOptimize(zyzToQuaternion(zyz));
  }
}
BENCHMARK(BM_ZyzToQuaternion);

void BM_ZyzRatesToAngularVelocity(benchmark::State& state) {
  Eigen::Vector3d zyz = kAngles;
  for (auto _ : state) {
    benchmark::DoNotOptimize(zyz);
    benchmark::DoNotOptimize(zyzRatesToAngularVelocity(zyz, kRates));
  }
}
BENCHMARK(BM_ZyzRatesToAngularVelocity);

void BM_ZyzToAngularAcceleration(benchmark::State& state) {
  Eigen::Vector3d zyz = kAngles;
  for (auto _ : state) {
    benchmark::DoNotOptimize(zyz);
    benchmark::DoNotOptimize(zyzToAngularAcceleration(zyz, kRates, kAccelerations));
  }
}
BENCHMARK(BM_ZyzToAngularAcceleration);

void BM_AngularVelocityToZyzRates(benchmark::State& state) {
  Eigen::Vector3d zyz = kAngles;
  const Eigen::Vector3d omega = zyzRatesToAngularVelocity(kAngles, kRates);
  for (auto _ : state) {
    benchmark::DoNotOptimize(zyz);
    benchmark::DoNotOptimize(angularVelocityToZyzRates(zyz, omega));
  }
}
BENCHMARK(BM_AngularVelocityToZyzRates);

void BM_QuinticProfile(benchmark::State& state) {
  double t = 3.7;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t);
    benchmark::DoNotOptimize(quinticProfile(0.0, 1.0, 0.0, 10.0, t));
  }
}
BENCHMARK(BM_QuinticProfile);

}  // namespace
