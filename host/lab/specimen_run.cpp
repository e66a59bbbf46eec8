#include "host/lab/specimen_run.hpp"

#include "host/dem/clump_deck.hpp"
#include "host/dem/snapshot.hpp"
#include "host/io/atomic_file.hpp"
#include "host/io/earlier_run.hpp"
#include "host/io/output_folder.hpp"
#include "host/lab/specimen_fingerprint.hpp"
#include "math/error.hpp"
#include "mixdem_version.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace mixdem::lab {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double pi = 3.14159265358979323846;
constexpr int max_passes = 4; // compaction passes toward the lattice-measured target

double platen_gap(const dem::Simulation& sim) {
  const std::vector<dem::Wall> w = sim.walls();
  return w[top_platen].point.z - w[bottom_platen].point.z;
}

dem::Model specimen_model(const SpecimenDeck& deck, const PolygonPrism& prism, double top) {
  dem::Model m = deck.model;
  const SpecimenSpec& s = deck.specimen;
  dem::Wall bottom;
  bottom.name = "bottom_platen";
  bottom.point = {prism.centre.x, prism.centre.y, 0.0};
  bottom.normal = {0, 0, 1};
  bottom.material = s.platen_material;
  dem::Wall lid = bottom;
  lid.name = "top_platen";
  lid.point.z = top;
  lid.normal = {0, 0, -1};
  m.walls = {bottom, lid};
  for (const dem::Wall& w : side_walls(prism, s.side_material))
    m.walls.push_back(w);
  const double reach = 2.0 * prism.inradius;
  m.domain_min = {prism.centre.x - reach, prism.centre.y - reach, -0.5 * top};
  m.domain_max = {prism.centre.x + reach, prism.centre.y + reach, 2.0 * top};
  return m;
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Where the generation's time goes: seconds and cycles per stage, a line per stage on stderr
// with the progress option, and one every 30 s inside the long ones.
class StageClock {
public:
  StageClock(const dem::Simulation& sim, bool progress, Clock::time_point start)
      : m_sim(sim), m_progress(progress), m_start(start), m_stage(start), m_shown(start) {}
  void tick(const char* stage, const std::string& state) {
    if (!m_progress || seconds_since(m_shown) < 30.0) return;
    m_shown = Clock::now();
    std::fprintf(stderr, "specimen: %s, cycle %ld, %s, %.0f s\n", stage, m_sim.cycle_count(),
                 state.c_str(), seconds_since(m_start));
  }
  void done(const std::string& stage, const std::string& state) {
    const double s = seconds_since(m_stage);
    m_seconds[stage] = m_seconds.value(stage, 0.0) + s;
    if (m_progress)
      std::fprintf(stderr, "specimen: %s done in %.1f s (cycle %ld), %s\n", stage.c_str(), s,
                   m_sim.cycle_count(), state.c_str());
    m_stage = Clock::now();
  }
  const nlohmann::json& seconds() const { return m_seconds; }

private:
  const dem::Simulation& m_sim;
  bool m_progress;
  Clock::time_point m_start, m_stage, m_shown;
  nlohmann::json m_seconds = nlohmann::json::object();
};

// Moves the top platen to `height` at `speed` (m/s), in chunks of the check interval, the last
// one landing on it exactly; the platen stress above max_compaction_stress means the clumps have
// jammed short of the target.
void drive_platen(dem::Simulation& sim, const SpecimenSpec& s, const PolygonPrism& prism,
                  double height, double speed, double coarse_volume, double mastic_ratio,
                  StageClock& clock) {
  for (;;) {
    const double gap = platen_gap(sim);
    const double left = gap - height;
    if (std::fabs(left) <= 1e-12 * s.height) break;
    const double step = speed * sim.time_step();
    const long to_go = std::max(1L, static_cast<long>(std::ceil(std::fabs(left) / step)));
    const long n = std::min(s.check_interval, to_go);
    // The last chunk lands on the height; the others move at the compaction speed.
    const double v =
        n == to_go ? left / (static_cast<double>(n) * sim.time_step()) : std::copysign(speed, left);
    sim.set_wall_velocity(top_platen, {0, 0, -v});
    sim.cycle(n);
    const double stress = std::fabs(sim.wall_forces()[top_platen].z) / prism.area();
    clock.tick("compaction", fmt::format("platen gap {:.2f} mm to {:.2f} mm, {:.3g} kPa",
                                         platen_gap(sim) * 1e3, height * 1e3, stress * 1e-3));
    if (stress > s.max_compaction_stress) {
      sim.set_wall_velocity(top_platen, {0, 0, 0});
      const AirVoids a = measure_air_voids(sim, prism, coarse_volume, mastic_ratio);
      throw InputError("specimen.target_air_voids",
                       fmt::format("the clumps jam at {:.2f} % air voids (platen stress {:.3g} "
                                   "MPa above max_compaction_stress {:.3g} MPa) short of the "
                                   "target {:.2f} %",
                                   100.0 * a.air_voids, stress * 1e-6,
                                   s.max_compaction_stress * 1e-6, 100.0 * s.target_air_voids));
    }
  }
  sim.set_wall_velocity(top_platen, {0, 0, 0});
}

// What `mixdem specimen` writes in its folder.
bool is_specimen_output(const std::string& f) {
  return f == "results.json" || f == "checkpoint.h5" || f == "final.h5" || f == "final.xdmf";
}

} // namespace

PolygonPrism specimen_prism(const SpecimenSpec& s) {
  PolygonPrism p = equal_area_prism(s.diameter, s.sides, {0, 0, 0});
  const double c = p.inradius * std::sqrt(0.5);
  p.centre = {c, c, 0.0};
  return p;
}

AirVoids measure_air_voids(const dem::Simulation& sim, const PolygonPrism& prism,
                           double coarse_volume, double mastic_ratio) {
  AirVoids a;
  a.height = platen_gap(sim);
  a.specimen_volume = prism.area() * a.height;
  // The lattice box circumscribes the prism; no ball covers a point outside the walls beyond
  // its contact overlap, so the covered fraction of the box over the prism's share of it is the
  // clumps' solid fraction in the specimen.
  const double outer = prism.inradius / std::cos(pi / prism.sides);
  const math::Vec3 lo{prism.centre.x - outer, prism.centre.y - outer, 0.0};
  const math::Vec3 hi{prism.centre.x + outer, prism.centre.y + outer, a.height};
  const double box = (2.0 * outer) * (2.0 * outer) * a.height;
  const double covered = 1.0 - dem::lattice_porosity(sim.particles(), lo, hi, 100);
  a.coarse_solid_fraction = covered * box / a.specimen_volume;
  a.air_voids = 1.0 - a.coarse_solid_fraction - mastic_ratio * coarse_volume / a.specimen_volume;
  a.air_voids_nominal = specimen_air_voids(coarse_volume, mastic_ratio, a.specimen_volume);
  return a;
}

std::filesystem::path specimen_output_directory(const SpecimenDeck& deck,
                                                const SpecimenRunOptions& options) {
  if (!options.output_directory.empty()) return options.output_directory;
  if (!deck.output_directory.empty()) return deck.output_directory;
  return std::filesystem::path(deck.file).stem();
}

SpecimenResult run_specimen(const SpecimenDeck& deck, const SpecimenRunOptions& options) {
  const Clock::time_point start = Clock::now();
  const SpecimenSpec& s = deck.specimen;
  io::require_output_folder(specimen_output_directory(deck, options), "output.directory");
  const PolygonPrism prism = specimen_prism(s);
  const double ratio =
      mastic_to_coarse_ratio(s.passing_cutoff, s.effective_binder, s.target_air_voids);
  const double volume = prism.area() * s.height;
  const double coarse_target = volume * (1.0 - s.target_air_voids) / (1.0 + ratio);

  // Loose column: the clumps in the square inscribed in the prism, tall enough for the
  // generation solid fraction.
  const double side = 2.0 * prism.inradius * std::sqrt(0.5);
  dem::ClumpSource source;
  source.library = s.library;
  source.templates = s.templates;
  source.material = s.aggregate_material;
  source.population.sizes = clump_sizes(s, coarse_target);
  if (source.population.sizes.empty())
    throw InputError("specimen.gradation", "the gradation gives no clump above the cut-off sieve");
  source.population.group_proportions = s.group_proportions;
  source.population.seed = s.seed;
  const double column = coarse_target / (s.generation_solid_fraction * side * side);
  source.population.box_hi = {side, side, column};
  dem::ParticleSet particles;
  dem::add_clump_population(source, particles);
  dem::Model model = specimen_model(deck, prism, column);
  const double coarse = dem::solid_volume(model, particles);

  dem::Simulation sim(model, particles);

  // The deck holds up: an earlier specimen in the folder goes to previous/ before the
  // compaction, so that a fault or an unreached target leaves none of its files here.
  namespace fs = std::filesystem;
  const fs::path dir = specimen_output_directory(deck, options);
  const std::size_t set_aside =
      io::set_aside_earlier_run(dir, is_specimen_output, {}, "output.directory");
  io::note_set_aside(set_aside, dir);
  StageClock clock(sim, options.progress, start);
  clock.done("placement", fmt::format("{} clumps, loose column {:.1f} mm, dt {:.3g} s",
                                      particles.clumps.size(), column * 1e3, sim.time_step()));
  const double speed =
      (column - s.height) / (static_cast<double>(s.compaction_cycles) * sim.time_step());
  AirVoids a;
  int passes = 0;
  try {
    double height = volume_for_air_voids(coarse, ratio, s.target_air_voids) / prism.area();
    for (;;) {
      drive_platen(sim, s, prism, height, speed, coarse, ratio, clock);
      clock.done("compaction",
                 fmt::format("pass {}, platen gap {:.3f} mm", passes + 1, platen_gap(sim) * 1e3));
      sim.cycle(s.settle_cycles);
      clock.done("settling", fmt::format("pass {}", passes + 1));
      a = measure_air_voids(sim, prism, coarse, ratio);
      ++passes;
      clock.done("measurement",
                 fmt::format("pass {}, air voids {:.2f} % (nominal {:.2f} %)", passes,
                             100.0 * a.air_voids, 100.0 * a.air_voids_nominal));
      if (std::fabs(a.air_voids - s.target_air_voids) <= 0.5 * s.air_voids_tolerance) break;
      if (passes == max_passes) break;
      // The coarse volume the lattice finds stays; the height moves to where it and the mastic
      // leave the target air voids.
      height = (a.coarse_solid_fraction * a.specimen_volume + ratio * coarse) /
               (1.0 - s.target_air_voids) / prism.area();
    }
  } catch (const dem::SimulationFault& f) {
    throw NumericalError(std::string("simulation fault while compacting the specimen: ") +
                         f.what());
  }
  if (!(std::fabs(a.air_voids - s.target_air_voids) <= s.air_voids_tolerance))
    throw InputError("specimen.target_air_voids",
                     fmt::format("{:.2f} % air voids measured after {} compaction passes, not "
                                 "within {:.2f} % of the target {:.2f} %",
                                 100.0 * a.air_voids, passes, 100.0 * s.air_voids_tolerance,
                                 100.0 * s.target_air_voids));
  const double run_s = seconds_since(start);

  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw InputError("output.directory", "cannot create '" + dir.string() + "': " + ec.message());
  io::remove_stale_temporaries(dir.string());
  SpecimenResult out;
  out.checkpoint = dir / "checkpoint.h5";
  sim.save_checkpoint(out.checkpoint.string(), deck.text);
  const dem::ParticleSet final_particles = sim.particles();
  const dem::SnapshotEntry snap = dem::write_snapshot((dir / "final.h5").string(), final_particles,
                                                      sim.cycle_count(), sim.time(), deck.text);
  dem::write_xdmf((dir / "final.xdmf").string(), {snap}, deck.text);

  const std::vector<math::Vec3> forces = sim.wall_forces();
  nlohmann::json j;
  j["mixdem_version"] = version_string;
  j["deck_file"] = deck.file;
  j["deck"] = deck.text;
  j["title"] = deck.title;
  j["specimen_fingerprint"] = specimen_fingerprint(deck.text);
  j["earlier_run_files_set_aside"] = set_aside; // moved to previous/ before the compaction
  j["diameter_m"] = s.diameter;
  j["side_walls"] = s.sides;
  j["cross_section_m2"] = prism.area();
  j["height_m"] = a.height;
  j["specimen_volume_m3"] = a.specimen_volume;
  j["clumps"] = final_particles.clumps.size();
  j["pebbles"] = final_particles.size();
  j["coarse_volume_m3"] = coarse;
  j["coarse_solid_fraction"] = a.coarse_solid_fraction;
  j["mastic_to_coarse_volume_ratio"] = ratio;
  j["target_air_voids"] = s.target_air_voids;
  j["air_voids"] = a.air_voids;
  j["air_voids_nominal"] = a.air_voids_nominal;
  j["compaction_passes"] = passes;
  j["top_platen_stress_pa"] = std::fabs(forces[top_platen].z) / prism.area();
  j["bottom_platen_stress_pa"] = std::fabs(forces[bottom_platen].z) / prism.area();
  j["size_classes"] = nlohmann::json::array();
  for (const shape::SizeClass& c : source.population.sizes)
    j["size_classes"].push_back({{"size_m", c.size}, {"clumps", c.count}});
  j["cycles"] = sim.cycle_count();
  j["stage_seconds"] = clock.seconds();
  j["time_step_s"] = sim.time_step();
  j["particle_steps_per_s"] = static_cast<double>(final_particles.size()) *
                              static_cast<double>(sim.cycle_count()) / std::max(run_s, 1e-9);
  j["files"] = {{"directory", dir.string()},
                {"results", (dir / "results.json").string()},
                {"checkpoint", out.checkpoint.string()},
                {"final_snapshot", (dir / "final.h5").string()},
                {"xdmf", (dir / "final.xdmf").string()}};
  io::write_file_atomically((dir / "results.json").string(), j.dump(2) + "\n");
  out.results = j;
  std::string& t = out.report;
  if (!deck.title.empty()) t += deck.title + "\n";
  t += fmt::format("specimen {:.1f} mm x {:.1f} mm ({} side walls), {} clumps ({} pebbles)\n",
                   s.diameter * 1e3, a.height * 1e3, s.sides, final_particles.clumps.size(),
                   final_particles.size());
  t += fmt::format("air voids {:.2f} % (target {:.2f} +- {:.2f} %; nominal volumes {:.2f} %), "
                   "coarse aggregate {:.2f} % of the volume, mastic / coarse {:.3f}\n",
                   100.0 * a.air_voids, 100.0 * s.target_air_voids, 100.0 * s.air_voids_tolerance,
                   100.0 * a.air_voids_nominal, 100.0 * a.coarse_solid_fraction, ratio);
  t += fmt::format("{} cycles, {} compaction passes, top platen {:.4g} kPa\n", sim.cycle_count(),
                   passes, j["top_platen_stress_pa"].get<double>() * 1e-3);
  t +=
      fmt::format("time: placement {:.1f} s, compaction {:.1f} s, settling {:.1f} s, air-voids "
                  "measurement {:.1f} s; {:.3g} particle-steps/s\n",
                  clock.seconds().value("placement", 0.0), clock.seconds().value("compaction", 0.0),
                  clock.seconds().value("settling", 0.0), clock.seconds().value("measurement", 0.0),
                  j["particle_steps_per_s"].get<double>());
  t += fmt::format("outputs in {}\n", dir.string());
  return out;
}

} // namespace mixdem::lab
