// SPDX-License-Identifier: MIT
// The per-step fits: fit_point_pairs (paper Eq. 3–5, closed form) against
// Eigen::umeyama (SVD) on the same point sets, and fit_twist beside them.
// Prints the speed ratio (target >= 10x) and checks both agree within 1e-9.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "odomice/estimator.hpp"

using namespace odomice;

namespace {

struct Sets {
  std::vector<Vec2> p, q, d;
  Eigen::MatrixXd src, dst;
};

Sets make_sets(int k) {
  std::mt19937_64 rng(42 + k);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  std::normal_distribution<double> n(0.0, 1e-5);
  Sets s;
  const double w = 0.013, c = std::cos(w), sn = std::sin(w);
  s.src.resize(2, k);
  s.dst.resize(2, k);
  for (int i = 0; i < k; ++i) {
    const Vec2 p{u(rng), u(rng)};
    const Vec2 q{c * p.x - sn * p.y + 0.002 + n(rng), sn * p.x + c * p.y - 0.001 + n(rng)};
    s.p.push_back(p);
    s.q.push_back(q);
    s.d.push_back(Vec2{q.x - p.x, q.y - p.y});
    s.src.col(i) << p.x, p.y;
    s.dst.col(i) << q.x, q.y;
  }
  return s;
}

void BM_fit_point_pairs(benchmark::State& state) {
  const Sets s = make_sets(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(fit_point_pairs(s.p.data(), s.q.data(), s.p.size()));
}
void BM_umeyama(benchmark::State& state) {
  const Sets s = make_sets(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Eigen::MatrixXd t = Eigen::umeyama(s.src, s.dst, false);
    benchmark::DoNotOptimize(t.data());
  }
}
void BM_fit_twist(benchmark::State& state) {
  const Sets s = make_sets(static_cast<int>(state.range(0)));
  std::vector<double> w(s.p.size(), 1.0);
  for (auto _ : state) benchmark::DoNotOptimize(fit_twist(s.p.data(), s.d.data(), w.data(), s.p.size()));
}
BENCHMARK(BM_fit_point_pairs)->Arg(3)->Arg(4)->Arg(8);
BENCHMARK(BM_umeyama)->Arg(3)->Arg(4)->Arg(8);
BENCHMARK(BM_fit_twist)->Arg(3)->Arg(4)->Arg(8);

template <class F>
double ns_per_call(F&& f) {
  constexpr int n = 200000;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) f();
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / n;
}

}  // namespace

int main(int argc, char** argv) {
  int failures = 0;
  for (int k : {3, 4, 8}) {
    Sets s = make_sets(k);
    const RigidTransform2 r = fit_point_pairs(s.p.data(), s.q.data(), s.p.size());
    const Eigen::MatrixXd u = Eigen::umeyama(s.src, s.dst, false);
    const double dw = std::abs(std::atan2(u(1, 0), u(0, 0)) - r.omega_rad);
    const double dt = std::hypot(u(0, 2) - r.t_m.x, u(1, 2) - r.t_m.y);
    const bool same = dw < 1e-9 && dt < 1e-9;
    failures += !same;
    const double t_pp = ns_per_call([&] { benchmark::DoNotOptimize(fit_point_pairs(s.p.data(), s.q.data(), s.p.size())); });
    const double t_um = ns_per_call([&] {
      Eigen::MatrixXd t = Eigen::umeyama(s.src, s.dst, false);
      benchmark::DoNotOptimize(t.data());
    });
    std::vector<double> w(s.p.size(), 1.0);
    const double t_tw = ns_per_call([&] { benchmark::DoNotOptimize(fit_twist(s.p.data(), s.d.data(), w.data(), s.p.size())); });
    std::printf("k=%d: fit_point_pairs %.1f ns, Eigen::umeyama %.1f ns -> %.1fx faster (target >= 10x); "
                "fit_twist %.1f ns; agreement |dω| %.1e rad, |dT| %.1e m: %s\n",
                k, t_pp, t_um, t_um / t_pp, t_tw, dw, dt, same ? "same within 1e-9" : "DIFFERENT");
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return failures == 0 ? 0 : 1;
}
