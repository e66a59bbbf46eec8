#include "host/sweep/axis.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <numeric>

namespace mixdem::sweep {

std::string to_string(const AxisValue& v) {
  return v.text ? *v.text : fmt::format("{}", v.number);
}

double AxisRange::at(double u) const {
  if (log) return std::exp(std::log(from) + u * (std::log(to) - std::log(from)));
  return from + u * (to - from);
}

std::vector<std::vector<AxisValue>> factorial_cases(const std::vector<Axis>& axes) {
  std::size_t total = 1;
  for (const Axis& a : axes)
    total *= a.levels.size();
  std::vector<std::vector<AxisValue>> cases(total, std::vector<AxisValue>(axes.size()));
  for (std::size_t c = 0; c < total; ++c) {
    std::size_t rest = c;
    for (std::size_t k = axes.size(); k-- > 0;) {
      cases[c][k] = axes[k].levels[rest % axes[k].levels.size()];
      rest /= axes[k].levels.size();
    }
  }
  return cases;
}

std::vector<std::vector<AxisValue>> one_at_a_time_cases(const std::vector<Axis>& axes) {
  std::vector<AxisValue> base;
  for (const Axis& a : axes)
    base.push_back(a.levels.front());
  std::vector<std::vector<AxisValue>> cases{base};
  for (std::size_t k = 0; k < axes.size(); ++k)
    for (std::size_t j = 1; j < axes[k].levels.size(); ++j) {
      cases.push_back(base);
      cases.back()[k] = axes[k].levels[j];
    }
  return cases;
}

std::optional<std::size_t> one_at_a_time_axis(const std::vector<Axis>& axes, std::size_t index) {
  if (index == 0) return std::nullopt;
  std::size_t first = 1;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    first += axes[k].levels.size() - 1;
    if (index < first) return k;
  }
  return std::nullopt;
}

namespace {
// splitmix64 (Steele, Lea and Flood 2014): fixed integer arithmetic, portable bit for bit.
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; } // [0, 1)
};
} // namespace

std::vector<std::vector<AxisValue>> latin_hypercube_cases(const std::vector<Axis>& axes,
                                                          std::size_t samples, std::uint64_t seed) {
  SplitMix64 rng{seed};
  std::vector<std::vector<AxisValue>> cases(samples, std::vector<AxisValue>(axes.size()));
  for (std::size_t k = 0; k < axes.size(); ++k) {
    std::vector<std::size_t> strata(samples);
    std::iota(strata.begin(), strata.end(), std::size_t{0});
    for (std::size_t i = samples; i > 1; --i) // Fisher-Yates
      std::swap(strata[i - 1], strata[rng.next() % i]);
    const Axis& a = axes[k];
    for (std::size_t c = 0; c < samples; ++c) {
      const double u =
          (static_cast<double>(strata[c]) + rng.uniform()) / static_cast<double>(samples);
      if (a.range) {
        AxisValue v{a.range->at(u), std::nullopt};
        if (a.integer) v.number = std::round(v.number);
        cases[c][k] = v;
      } else {
        const auto n = a.levels.size();
        cases[c][k] =
            a.levels[std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)))];
      }
    }
  }
  return cases;
}

} // namespace mixdem::sweep
