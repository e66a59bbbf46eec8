#include "host/dem/pack_run.hpp"

#include "host/dem/particle_csv.hpp"
#include "host/dem/progress_line.hpp"
#include "host/dem/restart_model.hpp"
#include "host/dem/snapshot.hpp"
#include "host/io/atomic_file.hpp"
#include "host/io/earlier_run.hpp"
#include "math/error.hpp"
#include "mixdem_version.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <filesystem>
#include <iostream>

namespace mixdem::dem {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

const char* reason_name(StopReason r) {
  switch (r) {
  case StopReason::Equilibrium:
    return "equilibrium";
  case StopReason::CycleLimit:
    return "cycle_limit";
  case StopReason::WallClock:
    return "wall_clock";
  }
  return "unknown";
}

// The ratio the census counts balls against, if it applies: it counts free balls only
// (Simulation::unbalanced_census), so a bed of clumps gets none rather than a count of zero.
std::optional<double> census_ratio(const PackDeck& deck) {
  if (!deck.model.clump_shapes.empty()) return std::nullopt;
  return deck.limits.unbalanced_ratio;
}

nlohmann::json vec_json(const math::Vec3& v) {
  return {v.x, v.y, v.z};
}

nlohmann::json mat_json(const math::Mat3& m) {
  return {{m(0, 0), m(0, 1), m(0, 2)}, {m(1, 0), m(1, 1), m(1, 2)}, {m(2, 0), m(2, 1), m(2, 2)}};
}

nlohmann::json stats_json(const ContactStatistics& s) {
  return {{"balls", s.balls},
          {"ball_contacts", s.ball_contacts},
          {"wall_contacts", s.wall_contacts},
          {"coordination_number", s.coordination_number},
          {"mean_normal_force_n", s.mean_normal_force},
          {"max_normal_force_n", s.max_normal_force},
          {"std_normal_force_n", s.std_normal_force}};
}

std::string provenance_comment(const PackDeck& deck) {
  return std::string("mixdem ") + version_string + "\ninput deck " + deck.file + ":\n" + deck.text;
}

double total_weight(const Model& model, const ParticleSet& p) {
  return total_mass(model, p) * math::norm(model.gravity); // clumps by their union volume
}

} // namespace

nlohmann::json measure_bed(const PackDeck& deck, const ParticleSet& p,
                           const std::vector<ContactRecord>& contacts) {
  nlohmann::json j;
  const double height = bed_height(p, 0.0);
  const double solid = solid_volume(deck.model, p);
  const double total = deck.box.size.x * deck.box.size.y * height;
  j["bed_height_m"] = height;
  j["total_volume_m3"] = total;
  j["solid_volume_m3"] = solid;
  j["bulk_porosity"] = total > 0.0 ? 1.0 - solid / total : 1.0;

  std::vector<MeasurementSphere> spheres = deck.measure.spheres;
  if (deck.measure.random_count > 0) {
    // Random points in the bed (Table 5-10): the sphere inside the walls and below the top, and
    // `wall_margin` clear of walls, floor and top.
    const double g = deck.measure.random_margin;
    const math::Vec3 lo{g, g, g}, hi{deck.box.size.x - g, deck.box.size.y - g, height - g};
    const double room = std::min({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    if (room >= 2.0 * deck.measure.random_radius) {
      for (const auto& s :
           random_measurement_spheres(deck.measure.random_count, deck.measure.random_radius, lo, hi,
                                      deck.measure.random_seed))
        spheres.push_back(s);
    } else {
      j["measure_warning"] = fmt::format("random spheres of radius {:g} m do not fit in the "
                                         "{:g} m bed {:g} m clear of its walls; none measured",
                                         deck.measure.random_radius, height, g);
    }
  }
  j["porosity"] = nlohmann::json::array();
  j["measurement_spheres"] = nlohmann::json::array();
  std::vector<double> clump_volumes;
  for (const ClumpBody& c : p.clumps)
    clump_volumes.push_back(deck.model.clump_shapes.at(c.shape).volume * c.scale * c.scale *
                            c.scale);
  double sum = 0.0;
  for (const MeasurementSphere& s : spheres) {
    const PorosityMeasurement m = measure_porosity(p, s);
    sum += m.porosity;
    j["porosity"].push_back(m.porosity);
    j["measurement_spheres"].push_back(
        {{"centre", vec_json(s.centre)},
         {"radius", s.radius},
         {"porosity", m.porosity},
         {"solid_volume_m3", m.solid_volume},
         {"balls_touching", m.balls_touching},
         {"balls_inside", m.balls_inside},
         {"clumps_touching", m.clumps_touching},
         {"stress_pa", mat_json(stress_in_sphere(p, contacts, s, clump_volumes))}});
  }
  if (!spheres.empty()) j["mean_porosity"] = sum / static_cast<double>(spheres.size());

  const ContactStatistics all = contact_statistics(p, contacts);
  j["coordination_number"] = all.coordination_number;
  if (!p.clumps.empty()) {
    j["clumps"] = p.clumps.size();
    if (deck.clumps) { // mean AI of the clumps' own projections, the angularity axis of studies
      double ai = 0.0;
      for (const ClumpBody& c : p.clumps)
        ai += deck.clumps->templates.at(c.shape).clump.angularity_index;
      j["clump_angularity_index"] = ai / static_cast<double>(p.clumps.size());
    }
    j["body_coordination_number"] = body_coordination_number(p, contacts);
    // The loose top layer inflates the bulk figure; the lower three quarters of the bed are the
    // packing itself.
    j["core_porosity"] =
        lattice_porosity(p, {0.0, 0.0, 0.0}, {deck.box.size.x, deck.box.size.y, 0.75 * height});
  }
  j["mean_contact_force_n"] = all.mean_normal_force; // seed 5.3.7, ball-ball contacts
  j["contact_statistics"] = stats_json(all);
  j["ball_hiding"] = nlohmann::json::array();
  for (double r : deck.measure.hide_below) {
    nlohmann::json h = stats_json(contact_statistics(p, contacts, r));
    h["min_radius_m"] = r;
    j["ball_hiding"].push_back(h);
  }
  return j;
}

std::filesystem::path pack_output_directory(const PackDeck& deck, const PackRunOptions& options) {
  if (!options.output_directory.empty()) return options.output_directory;
  if (!deck.output.directory.empty()) return deck.output.directory;
  return std::filesystem::path(deck.file).stem();
}

PackResult run_pack(const PackDeck& deck, const PackRunOptions& options) {
  if (deck.clumps && deck.clumps->each_group) return run_angularity_study(deck, options);
  const Clock::time_point start = Clock::now();
  std::optional<PackParticles> initial;
  std::optional<Simulation> sim;
  if (options.restart) {
    sim.emplace(Simulation::restart(*options.restart));
    require_restart_model(deck.model, sim->model(), *options.restart);
    require_restart_deck(deck.text, *options.restart);
  } else {
    initial = make_pack_particles(deck);
    sim.emplace(deck.model, initial->particles);
  }
  const double setup_s = seconds_since(start);

  namespace fs = std::filesystem;
  const fs::path dir = pack_output_directory(deck, options);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw InputError("output.directory", "cannot create '" + dir.string() + "': " + ec.message());
  io::remove_stale_temporaries(dir.string());
  const std::string checkpoint = (dir / "checkpoint.h5").string();
  // An earlier run's results would outlive a fault of this one: set aside in previous/, except
  // what a restart in this folder continues (its checkpoint and snapshot series).
  const bool continues_here =
      options.restart && fs::equivalent(fs::path(*options.restart).parent_path(), dir, ec);
  const std::size_t set_aside = io::set_aside_earlier_run(
      dir,
      [&](const std::string& name) {
        const bool series = name == "snapshots.xdmf" || (name.rfind("snapshot_", 0) == 0 &&
                                                         fs::path(name).extension() == ".h5");
        if (series) return !continues_here;
        return name == "results.json" || name == "particles.csv" || name == "final.h5" ||
               name == "final.xdmf" || name == "checkpoint.h5";
      },
      options.restart ? fs::path(*options.restart) : fs::path(), "output.directory");
  if (options.progress) io::note_set_aside(set_aside, dir);
  std::optional<long> last_checkpoint;

  const long start_cycle = sim->cycle_count();
  const std::size_t balls = sim->particles().size();
  std::vector<SnapshotEntry> series;
  // The series index is rewritten (atomically) with every snapshot, so a run killed or faulting
  // part-way leaves the snapshots it wrote readable as a series; an index entry is a few hundred
  // bytes against a snapshot's tens of bytes a ball.
  const auto snapshot = [&](const std::string& name) {
    series.push_back(write_snapshot((dir / (name + ".h5")).string(), sim->particles(),
                                    sim->cycle_count(), sim->time(), deck.text));
    if (series.size() > 1 || name != "final")
      write_xdmf((dir / "snapshots.xdmf").string(), series, deck.text);
  };
  const auto next_multiple = [](long cycle, long interval) {
    return interval > 0 ? (cycle / interval + 1) * interval : LONG_MAX;
  };

  const long deposition_end = deck.deposition ? deck.deposition->cycles : 0;
  ProgressLine progress(options.progress);
  StopReason reason = StopReason::CycleLimit;
  double run_s = 0.0, output_s = 0.0;
  try {
    for (;;) {
      const long cycle = sim->cycle_count();
      const long snap_at = next_multiple(cycle, deck.output.snapshot_interval);
      const long check_at = next_multiple(cycle, deck.output.checkpoint_interval);
      const long limit_at = deck.limits.max_cycles.value_or(LONG_MAX);
      // The stage follows from the cycle count alone, so a restart resumes it bit-identically.
      const bool depositing = cycle < deposition_end;
      sim->set_weight_scaling(depositing ? deck.deposition->weight_scaling(cycle) : 0.0);
      sim->set_local_damping(depositing ? deck.deposition->local_damping
                                        : deck.model.local_damping);
      // Chunks end where unloading starts; while unloading, the weights step down once per check
      // interval.
      const long unload_from =
          deposition_end - (deck.deposition ? deck.deposition->unload_cycles : 0);
      const long stage_end = !depositing ? LONG_MAX
                             : cycle < unload_from
                                 ? unload_from
                                 : std::min(deposition_end, cycle + deck.limits.check_interval);
      const long until = std::min({snap_at, check_at, limit_at, stage_end});
      if (until <= cycle) {
        reason = StopReason::CycleLimit;
        break;
      }
      RunLimits l = deck.limits;
      l.max_cycles = until - cycle;
      if (depositing) l.unbalanced_ratio.reset(); // equilibrium only under the true weights
      if (deck.limits.max_wall_seconds) {
        l.max_wall_seconds = *deck.limits.max_wall_seconds - seconds_since(start);
        if (*l.max_wall_seconds <= 0.0) {
          reason = StopReason::WallClock;
          break;
        }
      }
      const Clock::time_point run_start = Clock::now();
      const RunReport r = sim->run(l, [&](const Progress& p) {
        std::optional<double> wall_left;
        if (deck.limits.max_wall_seconds)
          wall_left = *deck.limits.max_wall_seconds - seconds_since(start);
        progress.update(p, deck.limits.max_cycles, wall_left, [&]() -> std::optional<long> {
          if (!census_ratio(deck)) return std::nullopt;
          return sim->unbalanced_census(*census_ratio(deck)).above;
        });
      });
      run_s += seconds_since(run_start);
      const Clock::time_point out_start = Clock::now();
      if (sim->cycle_count() == snap_at) snapshot(fmt::format("snapshot_{:09d}", snap_at));
      if (sim->cycle_count() == check_at) {
        sim->save_checkpoint(checkpoint, deck.text);
        last_checkpoint = check_at;
      }
      output_s += seconds_since(out_start);
      if (r.reason != StopReason::CycleLimit) {
        reason = r.reason;
        break;
      }
    }
  } catch (const SimulationFault& f) {
    progress.finish();
    // The fault's message names the ball (user id) and the cycle.
    throw NumericalError(std::string("simulation fault: ") + f.what() + "; " +
                         (last_checkpoint ? fmt::format("last good checkpoint {} (cycle {})",
                                                        checkpoint, *last_checkpoint)
                                          : std::string("no checkpoint was written")));
  }
  progress.finish();
  // Results judge the bed under its true weights, also when the run ended while depositing.
  sim->set_weight_scaling(0.0);

  const Clock::time_point out_start = Clock::now();
  const long cycles_run = sim->cycle_count() - start_cycle;
  const ParticleSet final_particles = sim->particles();
  // Contacts exist once a cycle has detected them (a zero-cycle run only generates the bed).
  const std::vector<ContactRecord> contacts =
      sim->cycle_count() > 0 ? sim->contacts() : std::vector<ContactRecord>{};
  snapshot("final");
  write_xdmf((dir / "final.xdmf").string(), {series.back()}, deck.text);
  sim->save_checkpoint(checkpoint, deck.text);
  write_particle_csv((dir / "particles.csv").string(), final_particles, provenance_comment(deck));

  nlohmann::json j;
  j["mixdem_version"] = version_string;
  j["deck_file"] = deck.file;
  j["deck"] = deck.text;
  j["title"] = deck.title;
  j["balls"] = balls;
  j["cycles"] = sim->cycle_count();
  j["cycles_this_run"] = cycles_run;
  j["restarted_from_cycle"] = start_cycle;
  j["earlier_run_files_set_aside"] = set_aside; // moved to previous/ before this run wrote
  j["time_step_s"] = sim->time_step();
  j["critical_time_step_s"] = sim->critical_time_step();
  j["physical_time"] = sim->physical_time();
  j["simulated_time_s"] = sim->time();
  j["stop_reason"] = reason_name(reason);
  j["unbalanced_measure"] = deck.limits.measure == UnbalancedMeasure::Max ? "max" : "mean";
  if (deck.limits.unbalanced_ratio) j["unbalanced_tolerance"] = *deck.limits.unbalanced_ratio;
  if (deck.deposition)
    j["deposition"] = {{"cycles", deck.deposition->cycles},
                       {"scaled_weight", deck.deposition->scaled_weight},
                       {"unload_cycles", deck.deposition->unload_cycles},
                       {"local_damping", deck.deposition->local_damping},
                       {"completed", sim->cycle_count() >= deck.deposition->cycles}};
  // Undefined (infinite) while no ball touches another: null rather than a non-number.
  const double unbalanced = sim->unbalanced_ratio(deck.limits.measure);
  j["unbalanced_ratio"] = std::isfinite(unbalanced) ? nlohmann::json(unbalanced) : nlohmann::json();
  const double max_ratio = sim->unbalanced_ratio(UnbalancedMeasure::Max);
  const double mean_ratio = sim->unbalanced_ratio(UnbalancedMeasure::Mean);
  j["unbalanced_ratio_max"] =
      std::isfinite(max_ratio) ? nlohmann::json(max_ratio) : nlohmann::json();
  j["unbalanced_ratio_mean"] =
      std::isfinite(mean_ratio) ? nlohmann::json(mean_ratio) : nlohmann::json();
  if (const UnbalancedBall u = sim->most_unbalanced_ball(); u.id >= 0)
    j["most_unbalanced_ball"] = {{"id", u.id},
                                 {"radius_m", u.radius},
                                 {"position_m", vec_json(u.position)},
                                 {"contacts", u.contacts},
                                 {"unbalanced_force_n", u.unbalanced_force},
                                 {"weight_n", u.weight}};
  if (census_ratio(deck)) {
    const UnbalancedCensus c = sim->unbalanced_census(*census_ratio(deck));
    j["unbalanced_census"] = {
        {"tolerance_force_n", c.tolerance_force},
        {"balls_above", c.above},
        {"above_by_contacts", std::vector<long>(c.above_by_contacts, c.above_by_contacts + 5)},
        {"unsupported", c.unsupported}};
  }
  j["kinetic_energy_j"] = sim->kinetic_energy();
  j["contacts"] = contacts.size();
  if (const BondCounts b = sim->bond_counts(); b.made > 0) {
    nlohmann::json breaks = nlohmann::json::array();
    for (const BondBreak& k : sim->bond_breaks())
      breaks.push_back({{"cycle", k.cycle},
                        {"time_s", k.time},
                        {"id_a", k.id_a},
                        {"id_b", k.id_b},
                        {"point_m", vec_json(k.point)}});
    j["bonds"] = {{"made", b.made},
                  {"intact", b.intact},
                  {"broken", b.broken},
                  {"lost_beyond_reach", b.lost},
                  {"breaks", breaks}};
  }
  // Neighbour-list diagnostics for tuning (builds over the whole run, restarts included).
  j["neighbor_builds"] = sim->neighbor_builds();
  j["neighbor_pairs"] = sim->neighbor_entries() / 2;
  j["walked_pairs"] = sim->walked_pairs();
  j["particle_steps_per_s"] =
      run_s > 0.0 ? static_cast<double>(balls) * static_cast<double>(cycles_run) / run_s : 0.0;
  const std::vector<math::Vec3> wall_forces = sim->wall_forces();
  j["wall_forces_n"] = nlohmann::json::array();
  for (const math::Vec3& f : wall_forces)
    j["wall_forces_n"].push_back(vec_json(f));
  j["floor_force_n"] = -wall_forces.at(floor_wall).z; // particles push the floor down
  j["weight_n"] = total_weight(deck.model, final_particles);
  j.update(measure_bed(deck, final_particles, contacts));
  if (initial && initial->generated) {
    j["generation"] = nlohmann::json::array();
    for (const GeneratedFraction& g : initial->generated->fractions)
      j["generation"].push_back({{"fraction_mm", g.fraction.label},
                                 {"min_radius_m", g.fraction.min_radius},
                                 {"max_radius_m", g.fraction.max_radius},
                                 {"balls", g.count},
                                 {"solid_volume_m3", g.solid_volume}});
  }
  j["files"] = {{"directory", dir.string()},
                {"results", (dir / "results.json").string()},
                {"particles_csv", (dir / "particles.csv").string()},
                {"final_snapshot", (dir / "final.h5").string()},
                {"xdmf", (dir / "final.xdmf").string()},
                {"checkpoint", checkpoint}};
  output_s += seconds_since(out_start);
  j["timings"] = {{"setup_s", setup_s},
                  {"run_s", run_s},
                  {"output_s", output_s},
                  {"total_s", seconds_since(start)}};
  io::write_file_atomically((dir / "results.json").string(), j.dump(2) + "\n");

  PackResult out;
  out.results = j;
  std::string& t = out.report;
  if (!deck.title.empty()) t += deck.title + "\n";
  if (initial && initial->generated) t += generation_table(*initial->generated);
  t += fmt::format("{} balls, {} cycles ({} this run), stopped by {}\n", balls, sim->cycle_count(),
                   cycles_run, reason_name(reason));
  t += fmt::format("time step {:.4g} s (critical {:.4g} s){}, {:.3g} particle-steps/s\n",
                   sim->time_step(), sim->critical_time_step(),
                   sim->physical_time() ? "" : ", density scaled (pseudo-time)",
                   j["particle_steps_per_s"].get<double>());
  t += fmt::format("unbalanced ratio {:.3e}, kinetic energy {:.3e} J, {} contacts\n", unbalanced,
                   j["kinetic_energy_j"].get<double>(), contacts.size());
  t += fmt::format("floor force {:.6g} N, weight {:.6g} N\n", j["floor_force_n"].get<double>(),
                   j["weight_n"].get<double>());
  t += fmt::format("bed height {:.4f} m, total volume {:.6g} m3, bulk porosity {:.4f}\n",
                   j["bed_height_m"].get<double>(), j["total_volume_m3"].get<double>(),
                   j["bulk_porosity"].get<double>());
  for (const auto& s : j["measurement_spheres"])
    t += fmt::format("  sphere at ({:.4f}, {:.4f}, {:.4f}) r {:.4f} m: porosity {:.4f}\n",
                     s["centre"][0].get<double>(), s["centre"][1].get<double>(),
                     s["centre"][2].get<double>(), s["radius"].get<double>(),
                     s["porosity"].get<double>());
  if (j.contains("mean_porosity"))
    t += fmt::format("mean porosity {:.4f}\n", j["mean_porosity"].get<double>());
  t += fmt::format("coordination number {:.3f}, mean contact force {:.4g} N\n",
                   j["coordination_number"].get<double>(), j["mean_contact_force_n"].get<double>());
  for (const auto& h : j["ball_hiding"])
    t += fmt::format("  balls >= {:g} mm radius: {} balls, {} contacts, mean force {:.4g} N\n",
                     h["min_radius_m"].get<double>() * 1e3, h["balls"].get<long>(),
                     h["ball_contacts"].get<long>(), h["mean_normal_force_n"].get<double>());
  t += fmt::format("outputs in {}\n", dir.string());
  return out;
}

} // namespace mixdem::dem
