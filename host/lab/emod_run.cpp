#include "host/lab/emod_run.hpp"

#include "host/dem/clump_deck.hpp"
#include "host/io/hdf5_file.hpp"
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
#include <cstdio>

namespace mixdem::lab {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double pi = 3.14159265358979323846;

std::string label(const EmodCondition& c) {
  return fmt::format("{:g}F_{:g}Hz", std::round(fahrenheit(c.temperature_k) * 100.0) / 100.0,
                     c.frequency_hz);
}

dem::BurgersLaw::Pair scaled_dashpots(dem::BurgersLaw::Pair p, double s) {
  for (dem::BurgersElement* e : {&p.normal, &p.shear}) {
    e->maxwell_viscosity /= s;
    e->kelvin_viscosity /= s;
  }
  return p;
}

// An aggregate-wall contact that starts stress-free at the compaction's overlap and then acts as
// the PFC linear spring of the two entities in series at the mean pebble radius (linear_law.hpp:
// k_n = 4 E R per entity, k_s = k_n 2 (1 - nu) / (2 - nu)), with no tension (the platens are not
// glued): a Burger's element whose dashpots and Kelvin spring are too stiff to matter (their
// compliance is below 3e-9 of the spring's at 0.1 Hz), the incremental form giving the relaxed
// start. The specimen's ends then keep every pebble the compaction pressed against them,
// unstressed, as a saw-cut face seated on a platen.
dem::BurgersLaw::Pair relaxed_wall_spring(const dem::Material& aggregate, const dem::Material& wall,
                                          double aggregate_modulus, double r_mean) {
  const auto ratio = [](const dem::Material& m) {
    return 2.0 * (1.0 - m.poisson_ratio) / (2.0 - m.poisson_ratio);
  };
  const double kn = 4.0 * r_mean / (1.0 / aggregate_modulus + 1.0 / wall.young_modulus);
  const double ks =
      4.0 * r_mean /
      (1.0 / (aggregate_modulus * ratio(aggregate)) + 1.0 / (wall.young_modulus * ratio(wall)));
  const auto elastic = [](double k) {
    constexpr double stiff = 1e9, seconds = 1e9; // Kelvin spring 1e9 k; Maxwell dashpot 1e9 s k
    return dem::BurgersElement{k, k * seconds, k * stiff, k * stiff * 1e-3};
  };
  dem::BurgersLaw::Pair p;
  p.normal = elastic(kn);
  p.shear = elastic(ks);
  p.friction = std::min(aggregate.friction, wall.friction);
  p.tension = 0.0;
  return p;
}

// The mastic between aggregate pebbles: Burger's, dashpots divided by s; every contact, the
// mastic's and the walls' (relaxed_wall_spring, for every material but the aggregate: the
// specimen's balls are all aggregate), starts stress-free in the compacted geometry (the films
// bonded in the relaxed state), so the test starts at rest and the seating servo sets the mean
// stress; the rest is loading_model.hpp's (no gravity: the unstressed mastic would creep under the
// specimen's weight, a drift the AMPT does not see; no local damping, which would add to the phase
// angle; true masses).
dem::Model test_model(const dem::Model& specimen, int aggregate, const dem::BurgersLaw::Pair& p,
                      const std::vector<dem::Wall>& walls, const EmodSpec& e, double r_mean) {
  dem::PairLaw mastic;
  mastic.law = dem::ContactLaw::Burgers;
  mastic.parameters = p;
  std::vector<dem::PairLaw> wall_laws;
  for (int w = 0; w < static_cast<int>(specimen.materials.size()); ++w) {
    if (w == aggregate) continue;
    dem::PairLaw spring;
    spring.material_a = aggregate;
    spring.material_b = w;
    spring.law = dem::ContactLaw::Burgers;
    spring.parameters = relaxed_wall_spring(specimen.materials[aggregate], specimen.materials[w],
                                            e.aggregate_modulus, r_mean);
    wall_laws.push_back(spring);
  }
  dem::Model m = loading_model(specimen, aggregate, mastic, walls, e.side_material,
                               e.aggregate_modulus, wall_laws);
  if (e.time_step_safety) m.time_step_safety = *e.time_step_safety;
  return m;
}

// First axial mode of the specimen as a bar between its platens, c / (2 H), c = sqrt(E / rho) with
// the bulk density of the aggregate mass.
double natural_frequency(const dem::Model& m, const dem::ParticleSet& p, double height, double area,
                         double modulus) {
  const double density = dem::total_mass(m, p) / (area * height);
  return std::sqrt(modulus / density) / (2.0 * height);
}

// One test at time scale s (s = 0: the first estimate, from the instantaneous modulus K_mn / L
// of eq. (9.7a), L = twice the mean pebble radius).
ConditionResult run_at_scale(const dem::Simulation& specimen, const EmodDeck& deck,
                             const EmodCondition& c, double s, bool progress) {
  const EmodSpec& e = deck.emod;
  const MasticAtTemperature& mastic = mastic_at(e, c.temperature_k, "--temperature");
  const PolygonPrism prism = specimen_prism(deck.specimen.specimen);
  const double area = prism.area();
  dem::ParticleSet particles = specimen.particles();
  for (dem::ClumpBody& b : particles.clumps)
    b.velocity = b.angular_velocity = {0, 0, 0};
  const std::vector<dem::Wall> walls = specimen.walls();
  const double height = platen_gap(walls);
  double r_mean = 0.0;
  for (double x : particles.radius)
    r_mean += x / static_cast<double>(particles.size());

  ConditionResult r;
  r.condition = c;
  r.natural_frequency_hz =
      natural_frequency(specimen.model(), particles, height, area,
                        mastic.burgers.normal.maxwell_stiffness / (2.0 * r_mean));
  r.time_scale =
      s > 0.0 ? s
              : std::max(1.0, r.natural_frequency_hz / (e.quasi_static_margin * c.frequency_hz));
  const int aggregate = deck.specimen.specimen.aggregate_material;
  dem::Simulation sim(test_model(specimen.model(), aggregate,
                                 scaled_dashpots(mastic.burgers, r.time_scale), walls, e, r_mean),
                      particles);
  r.time_step = sim.time_step();
  const double f = c.frequency_hz * r.time_scale; // scaled loading frequency
  const double omega = 2.0 * pi * f;
  const long chunk = std::max(1L, std::lround(1.0 / (f * e.samples_per_cycle * sim.time_step())));
  const double chunk_time = static_cast<double>(chunk) * sim.time_step();
  const auto stresses = [&]() {
    const std::vector<math::Vec3> w = sim.wall_forces();
    return std::pair{w[top_platen].z / area, -w[bottom_platen].z / area};
  };
  // Both platens move by half the gap change.
  const auto drive = [&](double gap_target) {
    const double v = 0.5 * (platen_gap(sim.walls()) - gap_target) / chunk_time;
    sim.set_wall_velocity(top_platen, {0, 0, -v});
    sim.set_wall_velocity(bottom_platen, {0, 0, v});
    sim.cycle(chunk);
  };
  const Clock::time_point start = Clock::now();
  // Seating (seed 9.5: "a small contact load ... to ensure the loading plate had seated"): from
  // the relaxed start the platens close at the sinusoid's peak strain rate until they carry the
  // seating stress, then a servo holds it for one loading period while the mastic relaxes under
  // it, each chunk closing half the stress error over the closure's secant modulus (at most the
  // approach's step).
  const auto mean_stress = [&]() {
    const auto [top, bottom] = stresses();
    return 0.5 * (top + bottom);
  };
  const double rate = e.strain_amplitude * omega * height * chunk_time;
  while (mean_stress() < e.seating_stress) {
    if (height - platen_gap(sim.walls()) > 0.01 * height)
      throw NumericalError(fmt::format(
          "{}: the platens closed 1 % of the height without reaching the seating stress {:g} kPa "
          "(now {:.3g} kPa)",
          label(c), e.seating_stress * 1e-3, mean_stress() * 1e-3));
    drive(platen_gap(sim.walls()) - rate);
  }
  const double secant = mean_stress() * height / (height - platen_gap(sim.walls()));
  for (int k = 0; k < e.samples_per_cycle; ++k) {
    const double close = 0.5 * (e.seating_stress - mean_stress()) / secant * height;
    drive(platen_gap(sim.walls()) - std::clamp(close, -rate, rate));
  }
  r.seating_stress = mean_stress();
  const double seated = platen_gap(sim.walls());
  const double t0 = sim.time();
  const CycleCount n = cycles_at(e, c.frequency_hz);
  const long samples = static_cast<long>(n.cycles) * e.samples_per_cycle;
  double ke_max = 0.0;
  const double analysis_from = (n.cycles - n.analysed) / f;
  if (progress)
    std::fprintf(stderr, "emod %s: s = %.4g, dt = %.3g s, %ld steps of %zu pebbles to go\n",
                 label(c).c_str(), r.time_scale, sim.time_step(), samples * chunk,
                 particles.size());
  Clock::time_point shown = Clock::now();
  for (long k = 1; k <= samples; ++k) {
    const double t = static_cast<double>(k) * chunk_time;
    // Haversine strain, compressive throughout: eps0 (1 - cos omega t).
    drive(seated - height * e.strain_amplitude * (1.0 - std::cos(omega * t)));
    const auto [top, bottom] = stresses();
    r.history.time.push_back((sim.time() - t0) * r.time_scale);
    r.history.strain.push_back((height - platen_gap(sim.walls())) / height);
    r.history.stress_top.push_back(top);
    r.history.stress_bottom.push_back(bottom);
    if (sim.time() - t0 >= analysis_from) ke_max = std::max(ke_max, sim.kinetic_energy());
    if (progress && std::chrono::duration<double>(Clock::now() - shown).count() >= 30.0) {
      shown = Clock::now();
      std::fprintf(stderr, "emod %s: cycle %ld of %d, %.0f s\n", label(c).c_str(),
                   1 + (k - 1) / e.samples_per_cycle, n.cycles,
                   std::chrono::duration<double>(shown - start).count());
    }
  }
  r.steps = sim.cycle_count();
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  r.particle_steps_per_s =
      static_cast<double>(particles.size()) * static_cast<double>(r.steps) / std::max(wall, 1e-9);
  r.analysis = analyse_emod(r.history, c.frequency_hz, n.analysed);
  const double strain_energy =
      0.5 * r.analysis.stress_amplitude * r.analysis.strain_amplitude * area * height;
  r.kinetic_to_strain_energy = ke_max / strain_energy;
  // The first mode as the measured modulus gives it, for the next choice of s.
  r.natural_frequency_hz =
      natural_frequency(specimen.model(), particles, height, area, r.analysis.fit.e_star);
  return r;
}

} // namespace

ConditionResult run_condition(const dem::Simulation& specimen, const EmodDeck& deck,
                              const EmodCondition& c, bool progress) {
  const EmodSpec& e = deck.emod;
  if (e.time_scale) return run_at_scale(specimen, deck, c, *e.time_scale, progress);
  // The contacts' stiffness overstates the packing's modulus, so the first s is too large: the
  // measured |E*| gives f_n again, and the test reruns while s falls by more than 10 %.
  ConditionResult r = run_at_scale(specimen, deck, c, 0.0, progress);
  for (int k = 0; k < 3; ++k) {
    const double s =
        std::max(1.0, r.natural_frequency_hz / (e.quasi_static_margin * c.frequency_hz));
    if (s > 0.9 * r.time_scale) break;
    r = run_at_scale(specimen, deck, c, s, progress);
  }
  return r;
}

namespace {

nlohmann::json result_json(const ConditionResult& r) {
  const EmodAnalysis& a = r.analysis;
  return {{"temperature_f", fahrenheit(r.condition.temperature_k)},
          {"frequency_hz", r.condition.frequency_hz},
          {"e_star_mpa", a.fit.e_star * 1e-6},
          {"phase_angle_deg", a.fit.phase_deg},
          {"e_star_9_10_mpa", a.peaks.e_star * 1e-6},
          {"phase_angle_9_10_deg", a.peaks.phase_deg},
          {"stress_fit_r2", a.stress_r_squared},
          {"strain_fit_r2", a.strain_r_squared},
          {"platen_force_mismatch", a.platen_mismatch},
          {"stress_amplitude_kpa", a.stress_amplitude * 1e-3},
          {"strain_amplitude", a.strain_amplitude},
          {"seating_stress_kpa", r.seating_stress * 1e-3},
          {"time_scale", r.time_scale},
          {"natural_frequency_hz", r.natural_frequency_hz},
          {"kinetic_to_strain_energy_ratio", r.kinetic_to_strain_energy},
          {"analysed_cycles", a.cycles},
          {"steps", r.steps},
          {"time_step_s", r.time_step},
          {"particle_steps_per_s", r.particle_steps_per_s}};
}

void write_history(const std::filesystem::path& path, const ConditionResult& r,
                   const std::string& deck_text) {
  io::H5Writer h(path.string());
  h.provenance(deck_text);
  const std::size_t n = r.history.time.size();
  h.write("history/time_s", r.history.time, {n});
  h.write("history/strain", r.history.strain, {n});
  h.write("history/stress_top_pa", r.history.stress_top, {n});
  h.write("history/stress_bottom_pa", r.history.stress_bottom, {n});
  h.attribute("history", "time_scale", r.time_scale);
  h.attribute("history", "frequency_hz", r.condition.frequency_hz);
  h.commit();
}

// The last analysed cycle's stress against strain (seed Figure 9-11).
void write_hysteresis(const std::filesystem::path& stem, const ConditionResult& r) {
  io::PlotSeries s;
  s.label = label(r.condition);
  const double from = r.history.time.back() - 1.0 / r.condition.frequency_hz;
  const std::vector<double> stress = r.history.stress();
  for (std::size_t i = 0; i < r.history.time.size(); ++i)
    if (r.history.time[i] >= from) {
      s.x.push_back(r.history.strain[i] * 1e6);
      s.y.push_back(stress[i] * 1e-3);
    }
  io::LinePlot p;
  p.title = "Hysteresis loop, " + s.label;
  p.x_label = "axial strain (microstrain)";
  p.y_label = "axial stress (kPa)";
  p.series.push_back(s);
  io::write_line_plot(p, stem);
}

std::string csv_text(const nlohmann::json& results) {
  std::string t = "temperature_f,frequency_hz,e_star_mpa,phase_angle_deg,e_star_9_10_mpa,"
                  "phase_angle_9_10_deg,stress_fit_r2,strain_fit_r2,platen_force_mismatch,"
                  "time_scale,kinetic_to_strain_energy_ratio\n";
  for (const nlohmann::json& r : results)
    t += fmt::format(
        "{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n",
        r["temperature_f"].get<double>(), r["frequency_hz"].get<double>(),
        r["e_star_mpa"].get<double>(), r["phase_angle_deg"].get<double>(),
        r["e_star_9_10_mpa"].get<double>(), r["phase_angle_9_10_deg"].get<double>(),
        r["stress_fit_r2"].get<double>(), r["strain_fit_r2"].get<double>(),
        r["platen_force_mismatch"].get<double>(), r["time_scale"].get<double>(),
        r["kinetic_to_strain_energy_ratio"].get<double>());
  return t;
}

// What `mixdem emod` writes in its folder: the results table, each condition's history and
// hysteresis loop, the master curve.
bool is_emod_output(const std::string& f) {
  return f == "results.json" || f == "results.csv" || f.rfind("history_", 0) == 0 ||
         f.rfind("hysteresis_", 0) == 0 || f.rfind("master_curve", 0) == 0;
}

} // namespace

EmodResult run_emod(const EmodDeck& deck, const EmodRunOptions& options) {
  std::vector<EmodCondition> conditions = options.conditions;
  if (conditions.empty())
    for (const MasticAtTemperature& m : deck.emod.temperatures)
      for (double f : deck.emod.frequencies_hz)
        conditions.push_back({m.temperature_k, f});
  for (const EmodCondition& c : conditions) { // refused before anything runs
    mastic_at(deck.emod, c.temperature_k, "--temperature");
    cycles_at(deck.emod, c.frequency_hz);
  }

  namespace fs = std::filesystem;
  const fs::path dir = specimen_output_directory(deck.specimen, {options.output_directory});
  const TestSpecimen made = test_specimen(deck.specimen, dir);

  ResultsTable table(dir, deck.specimen, made.checkpoint, csv_text, {"emod", is_emod_output},
                     test_fingerprint(deck.specimen.text, deck.emod.parameters_file));
  std::string report;
  for (const EmodCondition& c : conditions) {
    if (table.has(fahrenheit(c.temperature_k), "frequency_hz", c.frequency_hz)) {
      report += label(c) + ": kept from an earlier run\n";
      continue;
    }
    const ConditionResult r = run_condition(made.simulation, deck, c, options.progress);
    write_history(dir / ("history_" + label(c) + ".h5"), r, deck.specimen.text);
    write_hysteresis(dir / ("hysteresis_" + label(c)), r);
    table.add(result_json(r));
    report +=
        fmt::format("{}: |E*| {:.5g} MPa, phase {:.2f} deg (eq. 9.10: {:.5g} MPa, {:.2f} "
                    "deg), fit R2 {:.4f} / {:.4f}, platens differ by {:.2f} %, s = {:.4g}, "
                    "kinetic / strain energy {:.2e}\n",
                    label(c), r.analysis.fit.e_star * 1e-6, r.analysis.fit.phase_deg,
                    r.analysis.peaks.e_star * 1e-6, r.analysis.peaks.phase_deg,
                    r.analysis.stress_r_squared, r.analysis.strain_r_squared,
                    100.0 * r.analysis.platen_mismatch, r.time_scale, r.kinetic_to_strain_energy);
  }
  table.write();
  EmodResult out;
  out.results = table.json();
  out.report = report + fmt::format("outputs in {}\n", dir.string());
  return out;
}

} // namespace mixdem::lab
