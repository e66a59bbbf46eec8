// Math-layer benchmarks: the regression fit every |E*| master curve needs, and the closed-form
// principal values that stress post-processing calls per particle or per contact.
#include "bench/bench_context.hpp"
#include "math/least_squares.hpp"
#include "math/sym_tensor.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// Sigmoidal master curve log|E*| = delta + alpha / (1 + exp(beta + gamma log t_r)), 40 reduced
// frequencies over 12 decades with 2% deterministic noise: the size of a typical |E*| data set.
struct Sigmoid {
  VectorXd log_tr = VectorXd::LinSpaced(40, -6.0, 6.0);
  VectorXd y;
  Sigmoid() : y(40) {
    const VectorXd truth = (VectorXd(4) << 0.8, 3.5, -1.0, -0.5).finished();
    y = model(truth);
    for (Eigen::Index i = 0; i < y.size(); ++i)
      y[i] *= 1.0 + 0.02 * std::sin(7.3 * static_cast<double>(i));
  }
  VectorXd model(const VectorXd& p) const {
    return (p[0] + p[1] / (1.0 + (p[2] + p[3] * log_tr.array()).exp())).matrix();
  }
  MatrixXd jacobian(const VectorXd& p) const {
    const Eigen::ArrayXd e = (p[2] + p[3] * log_tr.array()).exp();
    const Eigen::ArrayXd d = -p[1] * e / ((1.0 + e) * (1.0 + e));
    MatrixXd J(log_tr.size(), 4);
    J.col(0).setOnes();
    J.col(1) = (1.0 / (1.0 + e)).matrix();
    J.col(2) = d.matrix();
    J.col(3) = (d * log_tr.array()).matrix();
    return J;
  }
};

void fit_sigmoid(benchmark::State& state, bool analytic) {
  const Sigmoid s;
  const double inf = std::numeric_limits<double>::infinity();
  const VectorXd x0 = (VectorXd(4) << 0.0, 3.0, 0.0, -1.0).finished();
  const VectorXd lower = (VectorXd(4) << -inf, 0.0, -inf, -inf).finished();
  const VectorXd upper = VectorXd::Constant(4, inf);
  auto residuals = [&](const VectorXd& p) { return VectorXd(s.model(p) - s.y); };
  std::function<MatrixXd(const VectorXd&)> jac;
  if (analytic) jac = [&](const VectorXd& p) { return s.jacobian(p); };
  int iterations = 0;
  for (auto _ : state) {
    const auto r = mixdem::math::levenberg_marquardt(residuals, x0, lower, upper, {}, jac);
    if (!r.converged) state.SkipWithError("fit did not converge");
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.x.data());
  }
  state.counters["fits/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["lm_iterations"] = iterations;
}

void BM_SigmoidFitNumericalJacobian(benchmark::State& state) {
  fit_sigmoid(state, false);
}
void BM_SigmoidFitAnalyticJacobian(benchmark::State& state) {
  fit_sigmoid(state, true);
}

void BM_PrincipalValues(benchmark::State& state) {
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  std::vector<mixdem::math::SymTensor3> tensors(4096);
  for (auto& t : tensors)
    t = {u(gen), u(gen), u(gen), u(gen), u(gen), u(gen)};
  for (auto _ : state)
    for (const auto& t : tensors)
      benchmark::DoNotOptimize(mixdem::math::principal_values(t));
  state.counters["tensors/s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * tensors.size()), benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(BM_SigmoidFitNumericalJacobian)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SigmoidFitAnalyticJacobian)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PrincipalValues)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
  // Math layer only: no Kokkos here, so the context is the build, not an execution space.
  mixdem::bench::add_build_context();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
