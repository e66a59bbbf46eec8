#pragma once
// Sweep axes: which deck key a case changes and the values it takes. A key axis sets one key of
// the base deck; a gradation axis moves one sieve's percent passing of a passing array, keeping
// the gradation monotone (seed Table 6-1 varies one sieve at a time the same way).
#include "host/sweep/key_path.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mixdem::sweep {

// What an axis gives one case: a number, or one of a list of strings (`choices`).
struct AxisValue {
  double number = 0;
  std::optional<std::string> text;
};
std::string to_string(const AxisValue& v); // shortest text that reads back to the same double

struct AxisRange {
  double from = 0, to = 0;
  bool log = false;
  // Factorial levels: `count` points from `from` to `to`, both ends included.
  std::size_t count = 0;
  double at(double u) const; // the point a fraction u in [0, 1] of the way, linear or log
};

struct GradationMove {
  std::size_t sieve = 0; // index in the passing array
  double opening_mm = 0;
  std::vector<double> openings_mm; // of every entry of the passing array
  bool offsets = false;            // values are points added to the base deck's passing
  std::optional<double> min, max;  // bounds of the passing a case may have; outside: invalid
};

struct Axis {
  std::string name; // the results column
  KeyPath key;      // key axes: the key set; gradation axes: the passing array
  std::optional<GradationMove> gradation;
  std::vector<AxisValue> levels; // values / choices, or the range's points
  std::optional<AxisRange> range;
  bool integer = false; // the base deck's value is an integer: values are written as integers
};

// Full factorial: every combination, the first axis varying slowest.
std::vector<std::vector<AxisValue>> factorial_cases(const std::vector<Axis>& axes);

// One at a time: every axis's first level is the base point (case 0); then each other level of
// each axis in turn, the other axes at their first level (seed Figure 9-14's sensitivity study,
// Figure 9-16's gradations moving one sieve each). 1 + sum (levels - 1) cases.
std::vector<std::vector<AxisValue>> one_at_a_time_cases(const std::vector<Axis>& axes);
// The axis case `index` of that plan varies; none for the base point.
std::optional<std::size_t> one_at_a_time_axis(const std::vector<Axis>& axes, std::size_t index);

// Latin hypercube (McKay, Beckman and Conover 1979): `samples` cases, each axis cut into
// `samples` equal strata visited once each in a random order, a uniform point inside the stratum
// (ranges; log ranges in log space) or the list entry the point falls on. The generator is
// splitmix64 with explicit arithmetic, so a seed gives the same cases on every platform.
std::vector<std::vector<AxisValue>> latin_hypercube_cases(const std::vector<Axis>& axes,
                                                          std::size_t samples, std::uint64_t seed);

} // namespace mixdem::sweep
