#include "host/lab/strength_run.hpp"

#include "host/io/atomic_file.hpp"
#include "host/io/line_plot.hpp"
#include "host/lab/fahrenheit.hpp"
#include "host/lab/loading_model.hpp"
#include "host/lab/results_table.hpp"
#include "host/lab/specimen_run.hpp"
#include "host/lab/test_fingerprint.hpp"
#include "math/error.hpp"
#include "math/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace mixdem::lab {

namespace {

using Clock = std::chrono::steady_clock;

std::string label(const StrengthCondition& c) {
  return fmt::format("{:g}F_{:g}mm_min", std::round(fahrenheit(c.temperature_k) * 100.0) / 100.0,
                     c.rate_mm_min);
}

// The bond with its dashpots divided by s (the exact map t -> t / s, masses kept).
dem::PairLaw scaled_bond(const MasticBond& m, double s) {
  dem::BurgersSofteningLaw::Pair p = m.bond;
  for (dem::BurgersElement* e : {&p.normal, &p.shear}) {
    e->maxwell_viscosity /= s;
    e->kelvin_viscosity /= s;
  }
  dem::PairLaw law;
  law.law = dem::ContactLaw::BurgersSoftening;
  law.bonding_gap = m.bonding_gap;
  law.parameters = p;
  return law;
}

// GDR MiDi's inertial number I = eps_dot d sqrt(rho / sigma): the time of a grain's
// rearrangement under the stress over that of the imposed deformation.
double inertial_number(double strain_rate, double diameter, double density, double stress) {
  return strain_rate * diameter * std::sqrt(density / std::max(stress, 1.0));
}

struct Grains {
  double diameter = 0.0; // mean pebble diameter, m
  double density = 0.0;  // aggregate, kg/m3
};

Grains grains_of(const dem::Simulation& specimen, int aggregate) {
  const dem::ParticleSet p = specimen.particles();
  Grains g;
  for (double r : p.radius)
    g.diameter += 2.0 * r / static_cast<double>(p.size());
  g.density = specimen.model().materials[aggregate].density;
  return g;
}

// The mean stress on the two platens (compression positive).
double platen_stress(const dem::Simulation& sim, double area) {
  const std::vector<math::Vec3> w = sim.wall_forces();
  return 0.5 * (w[top_platen].z - w[bottom_platen].z) / area;
}

// Backs the top platen off, 1e-4 of the gap per 100 steps, until the platens carry no more than
// `stress`, then holds it for 1000 steps; NumericalError after 5 % of the gap.
void back_off(dem::Simulation& sim, double area, double stress, const std::string& what) {
  const double height = platen_gap(sim.walls());
  const long chunk = 100;
  const double speed = 1e-4 * height / (static_cast<double>(chunk) * sim.time_step());
  sim.cycle(chunk);
  while (platen_stress(sim, area) > stress) {
    if (platen_gap(sim.walls()) - height > 0.05 * height)
      throw NumericalError(fmt::format("{}: the top platen backed off 5 % of the height and still "
                                       "carries {:.3g} kPa (seating stress {:g} kPa)",
                                       what, platen_stress(sim, area) * 1e-3, stress * 1e-3));
    sim.set_wall_velocity(top_platen, {0, 0, speed});
    sim.cycle(chunk);
  }
  sim.set_wall_velocity(top_platen, {0, 0, 0});
  sim.cycle(10 * chunk);
}

// The specimen unloaded to the seating stress on the compaction's own contacts (whose overlaps
// it was compacted with), so the test's bonds form on an unloaded specimen with no prestress
// left from the compaction.
dem::Simulation seated_specimen(const dem::Simulation& specimen, double area, double seating_stress,
                                const std::string& what) {
  dem::Model m = specimen.model();
  m.walls = specimen.walls();
  for (dem::Wall& w : m.walls)
    w.velocity = {0, 0, 0};
  m.gravity = {0, 0, 0};
  dem::ParticleSet particles = specimen.particles();
  for (dem::ClumpBody& b : particles.clumps)
    b.velocity = b.angular_velocity = {0, 0, 0};
  dem::Simulation sim(m, particles);
  back_off(sim, area, seating_stress, what);
  return sim;
}

StrengthResult run_at_scale(const dem::Simulation& specimen, const StrengthDeck& deck,
                            const StrengthCondition& c, double s) {
  const StrengthSpec& spec = deck.strength;
  const MasticBond& bond = bond_at(spec, c.temperature_k, "--temperature");
  const int aggregate = deck.specimen.specimen.aggregate_material;
  const double area = specimen_prism(deck.specimen.specimen).area();
  const dem::Simulation seat = seated_specimen(specimen, area, spec.seating_stress, label(c));
  dem::ParticleSet particles = seat.particles();
  for (dem::ClumpBody& b : particles.clumps)
    b.velocity = b.angular_velocity = {0, 0, 0};
  const std::vector<dem::Wall> walls = seat.walls();
  dem::Simulation sim(loading_model(specimen.model(), aggregate, scaled_bond(bond, s), walls,
                                    spec.side_material, spec.aggregate_modulus),
                      particles);
  StrengthResult r;
  r.condition = c;
  r.time_scale = s;
  r.time_step = sim.time_step();
  const double speed = s * c.rate_mm_min * 1e-3 / 60.0; // scaled platen closing speed, m/s
  const auto stresses = [&]() {
    const std::vector<math::Vec3> w = sim.wall_forces();
    return std::pair{w[top_platen].z / area, -w[bottom_platen].z / area};
  };
  const Clock::time_point start = Clock::now();
  // The bonds form stress-free at the first cycle; the stiff aggregate-wall springs take over the
  // seated overlaps, and the platen backs off again, with local damping, to the seating stress.
  sim.set_local_damping(0.7);
  back_off(sim, area, spec.seating_stress, label(c));
  const double seated = platen_gap(sim.walls());
  const long chunk =
      std::max(1L, std::lround(spec.sample_strain * seated / (speed * sim.time_step())));
  sim.set_local_damping(0.0);
  r.seating_stress = platen_stress(sim, area);
  const double t0 = sim.time();
  // Loading: both platens close at half the speed each, constant; no damping.
  sim.set_wall_velocity(top_platen, {0, 0, -0.5 * speed});
  sim.set_wall_velocity(bottom_platen, {0, 0, 0.5 * speed});
  std::size_t peak = 0;
  double peak_stress = -1e300;
  for (;;) {
    sim.cycle(chunk);
    const auto [top, bottom] = stresses();
    const double strain = (seated - platen_gap(sim.walls())) / seated;
    r.curve.time.push_back((sim.time() - t0) * s);
    r.curve.strain.push_back(strain);
    r.curve.stress_top.push_back(top);
    r.curve.stress_bottom.push_back(bottom);
    const double now = 0.5 * (top + bottom);
    if (now > peak_stress) peak = r.curve.strain.size() - 1, peak_stress = now;
    if (peak_stress > spec.seating_stress && now <= spec.stop_fraction * peak_stress) {
      r.reached_stop = true;
      break;
    }
    if (strain >= spec.max_strain) break;
  }
  r.peak_stress = peak_stress;
  r.peak_force = r.peak_stress * area;
  r.strain_at_peak = r.curve.strain[peak];
  r.platen_mismatch = std::fabs(r.curve.stress_top[peak] - r.curve.stress_bottom[peak]) /
                      std::max(std::fabs(r.peak_stress), 1e-30);
  const Grains g = grains_of(specimen, aggregate);
  r.inertial_number = inertial_number(speed / seated, g.diameter, g.density, r.peak_stress);
  const dem::BondCounts bonds = sim.bond_counts();
  r.bonds_made = bonds.made;
  r.bonds_broken = bonds.broken;
  r.steps = sim.cycle_count();
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  r.particle_steps_per_s =
      static_cast<double>(particles.size()) * static_cast<double>(r.steps) / std::max(wall, 1e-9);
  return r;
}

// s for a target inertial number at `stress` (at least 1: never slower than the real test).
double time_scale_for(const StrengthSpec& spec, const Grains& g, double height, double rate,
                      double stress) {
  const double real = inertial_number(rate * 1e-3 / 60.0 / height, g.diameter, g.density, stress);
  return std::max(1.0, spec.inertial_number / real);
}

} // namespace

StrengthResult run_strength_condition(const dem::Simulation& specimen, const StrengthDeck& deck,
                                      const StrengthCondition& c) {
  const StrengthSpec& spec = deck.strength;
  if (spec.time_scale) return run_at_scale(specimen, deck, c, *spec.time_scale);
  const Grains g = grains_of(specimen, deck.specimen.specimen.aggregate_material);
  const double height = platen_gap(specimen.walls());
  StrengthResult r = run_at_scale(
      specimen, deck, c, time_scale_for(spec, g, height, c.rate_mm_min, spec.reference_stress));
  // The reference stress is a guess; when the peak is well below it, the test was faster than
  // the target: once more with s from the measured peak.
  if (r.inertial_number > 2.0 * spec.inertial_number)
    r = run_at_scale(specimen, deck, c,
                     time_scale_for(spec, g, height, c.rate_mm_min, r.peak_stress));
  return r;
}

namespace {

nlohmann::json result_json(const StrengthResult& r) {
  return {{"temperature_f", fahrenheit(r.condition.temperature_k)},
          {"rate_mm_min", r.condition.rate_mm_min},
          {"peak_force_n", r.peak_force},
          {"peak_stress_kpa", r.peak_stress * 1e-3},
          {"strain_at_peak", r.strain_at_peak},
          {"reached_stop_fraction", r.reached_stop},
          {"final_strain", r.curve.strain.back()},
          {"platen_force_mismatch", r.platen_mismatch},
          {"seating_stress_kpa", r.seating_stress * 1e-3},
          {"time_scale", r.time_scale},
          {"mass_scaling", r.time_scale * r.time_scale},
          {"inertial_number", r.inertial_number},
          {"bonds_made", r.bonds_made},
          {"bonds_broken", r.bonds_broken},
          {"steps", r.steps},
          {"time_step_s", r.time_step},
          {"particle_steps_per_s", r.particle_steps_per_s}};
}

std::string curve_csv(const StrengthResult& r) {
  std::string t = "time_s,strain,stress_kpa,stress_top_kpa,stress_bottom_kpa\n";
  const std::vector<double> mean = r.curve.stress();
  for (std::size_t i = 0; i < mean.size(); ++i)
    t += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", r.curve.time[i], r.curve.strain[i],
                     mean[i] * 1e-3, r.curve.stress_top[i] * 1e-3, r.curve.stress_bottom[i] * 1e-3);
  return t;
}

// Stress against strain (seed Figure 9-18).
void write_curve_plot(const std::filesystem::path& stem, const StrengthResult& r) {
  io::PlotSeries s;
  s.label = label(r.condition);
  const std::vector<double> mean = r.curve.stress();
  for (std::size_t i = 0; i < mean.size(); ++i) {
    s.x.push_back(r.curve.strain[i] * 100.0);
    s.y.push_back(mean[i] * 1e-3);
  }
  io::LinePlot p;
  p.title = "Uniaxial compression, " + s.label;
  p.x_label = "axial strain (%)";
  p.y_label = "axial stress (kPa)";
  p.series.push_back(s);
  io::write_line_plot(p, stem);
}

std::string results_csv(const nlohmann::json& results) {
  std::string t = "temperature_f,rate_mm_min,peak_force_n,peak_stress_kpa,strain_at_peak,"
                  "reached_stop_fraction,time_scale,inertial_number\n";
  for (const nlohmann::json& r : results)
    t += fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{:.6g},{:.6g}\n",
                     r["temperature_f"].get<double>(), r["rate_mm_min"].get<double>(),
                     r["peak_force_n"].get<double>(), r["peak_stress_kpa"].get<double>(),
                     r["strain_at_peak"].get<double>(),
                     r["reached_stop_fraction"].get<bool>() ? "true" : "false",
                     r["time_scale"].get<double>(), r["inertial_number"].get<double>());
  return t;
}

// What `mixdem strength` writes in its folder: the results table and each condition's curve.
bool is_strength_output(const std::string& f) {
  return f == "results.json" || f == "results.csv" || f.rfind("curve_", 0) == 0;
}

} // namespace

StrengthRun run_strength(const StrengthDeck& deck, const StrengthRunOptions& options) {
  std::vector<StrengthCondition> conditions = options.conditions;
  if (conditions.empty())
    for (const MasticBond& m : deck.strength.temperatures)
      for (double v : deck.strength.rates_mm_min)
        conditions.push_back({m.temperature_k, v});
  for (const StrengthCondition& c : conditions) { // refused before anything runs
    bond_at(deck.strength, c.temperature_k, "--temperature");
    check_rate(c.rate_mm_min, "--rate");
  }
  namespace fs = std::filesystem;
  const fs::path dir = specimen_output_directory(deck.specimen, {options.output_directory});
  const TestSpecimen made = test_specimen(deck.specimen, dir);
  ResultsTable table(dir, deck.specimen, made.checkpoint, results_csv,
                     {"strength", is_strength_output}, test_fingerprint(deck.specimen.text, ""));
  std::string report;
  for (const StrengthCondition& c : conditions) {
    if (table.has(fahrenheit(c.temperature_k), "rate_mm_min", c.rate_mm_min)) {
      report += label(c) + ": kept from an earlier run\n";
      continue;
    }
    const StrengthResult r = run_strength_condition(made.simulation, deck, c);
    io::write_file_atomically((dir / ("curve_" + label(c) + ".csv")).string(), curve_csv(r));
    write_curve_plot(dir / ("curve_" + label(c)), r);
    table.add(result_json(r));
    report += fmt::format(
        "{}: peak {:.5g} kPa ({:.5g} N) at strain {:.4g}{}; inertial number {:.2e} (s = {:.4g}, "
        "mass scaling {:.3g}); bonds {} made, {} broken\n",
        label(c), r.peak_stress * 1e-3, r.peak_force, r.strain_at_peak,
        r.reached_stop ? ""
                       : fmt::format(" (load still above {:g} % of the peak at strain {:.3g})",
                                     100.0 * deck.strength.stop_fraction, r.curve.strain.back()),
        r.inertial_number, r.time_scale, r.time_scale * r.time_scale, r.bonds_made, r.bonds_broken);
  }
  table.write();
  StrengthRun out;
  out.results = table.json();
  out.report = report + fmt::format("outputs in {}\n", dir.string());
  return out;
}

} // namespace mixdem::lab
