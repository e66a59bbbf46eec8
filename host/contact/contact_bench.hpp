#pragma once
// The single-contact bench behind `mixdem contact`: two balls, one contact, driven through a
// prescribed normal force, normal displacement or shear displacement history (step, ramp or
// sine), recording the response of any registered law as the force pass would see it (normal
// +z, b moving relative to a). No inertia: the balls follow the prescribed kinematics, so
// damping ratios of the linear laws have no effect here.
#include "host/contact/law_reader.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mixdem::contact {

enum class Control { normal_force, normal_displacement, shear_displacement };
enum class History { step, ramp, sine };

struct LoadSpec {
  Control control = Control::normal_displacement;
  History history = History::step;
  double amplitude = 0.0;       // N for normal_force, m otherwise
  double frequency = 0.0;       // Hz, sine only
  double duration = 0.0;        // s
  double time_step = 0.0;       // s
  double initial_overlap = 0.0; // m: where the contact is made (negative: a gap, for bonds)
};

struct BenchSpec {
  ContactLawSpec law;
  double radius_a = 0.0, radius_b = 0.0; // m
  LoadSpec load;
};

// Reads [contact] (law, radius_a, radius_b and the law's parameters) and [load]; rejects
// unknown keys, bad values and a time step above the law's stable step (InputError, key named).
BenchSpec read_bench_deck(const io::DeckTable& root);

// Fitted steady state of a sine history over its last whole periods (the second half of the
// run): force amplitude over displacement amplitude (N/m, the contact's |E*|) and the angle by
// which the displacement lags the force (the contact's phase angle, eq. 9.6).
struct SteadyState {
  double amplitude_ratio = 0.0;
  double phase_angle_deg = 0.0;
  int periods = 0;
};

struct BenchResult {
  std::vector<double> time_s, normal_displacement_m, normal_force_n, shear_displacement_m,
      shear_force_n; // decimated to at most kMaxPoints
  long steps = 0;
  long stride = 1;
  std::optional<SteadyState> steady;
  std::optional<double> bond_broken_at_s;
  std::optional<double> force_control_lost_at_s; // the law could not carry the force (past peak)
};

constexpr long kMaxPoints = 10000;
constexpr long kMaxSteps = 20000000;
// A sine history needs this many steps a period for its amplitude and phase fit.
constexpr int kMinStepsPerPeriod = 20;

BenchResult run_bench(const BenchSpec& spec);

} // namespace mixdem::contact
