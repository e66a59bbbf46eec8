#include "host/dem/fv_pipeline.hpp"

#include "host/dem/bed_surface.hpp"
#include "host/dem/clump_deck.hpp"
#include "host/dem/fv_passes.hpp"
#include "host/dem/measurement.hpp"
#include "host/dem/pack_run.hpp"
#include "host/dem/particle_csv.hpp"
#include "host/dem/restart_model.hpp"
#include "host/dem/simulation.hpp"
#include "host/io/atomic_file.hpp"
#include "host/io/earlier_run.hpp"
#include "host/io/line_plot.hpp"
#include "math/error.hpp"
#include "mixdem_version.hpp"
#include "mixdesign/fv_from_packing.hpp"
#include "mixdesign/text_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

namespace mixdem::dem {

namespace {

namespace fs = std::filesystem;
constexpr double pi = 3.141592653589793238462643383279502884;

struct StageMeasure {
  nlohmann::json row; // one entry of `stages`
  double added_solid = 0.0, total_volume = 0.0, porosity = 0.0;
};

double solid_volume_of(const ParticleSet& p) {
  double v = 0.0;
  for (double r : p.radius)
    v += 4.0 / 3.0 * pi * r * r * r;
  return v;
}

// A stage's compacted bed. particles.csv lists a clump's pebbles as plain balls, so a clump bed
// comes from the stage's final checkpoint, which keeps the clump poses that union volumes need.
ParticleSet stage_bed(const FvDeck& d, const fs::path& dir) {
  if (d.pack.clumps) return Simulation::restart((dir / "checkpoint.h5").string()).particles();
  return read_particle_csv((dir / "particles.csv").string(), d.pack.ball_material);
}

std::string opening(double mm) {
  return mix::format_opening(mm);
}

// The stage's new balls, generated above the previous bed (random sequential addition over the
// box floor, from the highest ball top up), appended to that bed with ids after its own.
ParticleSet stage_input(const FvDeck& d, std::size_t k, const ParticleSet& below,
                        std::uint64_t seed) {
  const math::Vec3 box = d.pack.box.size;
  PlacementRegion region{{0.0, 0.0, below.size() ? bed_height(below, 0.0) : 0.0}, box};
  GenerationOptions g = d.pack.particles.generation;
  g.seed = seed;
  GeneratedBalls added;
  try {
    added = generate_balls(d.stages[k].fractions, region, g);
  } catch (const InputError& e) {
    throw InputError(e.field(), fmt::format("stage {} ({}) cannot be generated in the box above "
                                            "the {:.4g} m bed: {}",
                                            k + 1, d.stages[k].label, region.min.z, e.what()));
  }
  ParticleSet out = below;
  std::int64_t next = 1;
  for (std::int64_t id : below.id)
    next = std::max(next, id + 1);
  for (std::size_t i = 0; i < added.particles.size(); ++i)
    out.add(next + static_cast<std::int64_t>(i), added.particles.position[i],
            added.particles.radius[i], d.pack.ball_material);
  return out;
}

// A stage's folder holds a finished packing run unless its results say the wall clock stopped it.
bool stage_finished(const fs::path& dir) {
  if (!fs::exists(dir / "results.json")) return false;
  const nlohmann::json j =
      nlohmann::json::parse(mix::read_text_file((dir / "results.json").string()));
  return j.value("stop_reason", "") != "wall_clock";
}

StageMeasure measure_stage(const FvDeck& d, std::size_t k, const fs::path& dir, double solid_before,
                           std::size_t balls_before, std::uint64_t measure_seed) {
  const nlohmann::json run =
      nlohmann::json::parse(mix::read_text_file((dir / "results.json").string()));
  const ParticleSet bed = stage_bed(d, dir);
  const math::Vec3 box = d.pack.box.size;
  const double largest = *std::max_element(bed.radius.begin(), bed.radius.end());
  const double highest = bed_height(bed, 0.0);
  const double mean_top = mean_top_height(bed, box.x, box.y, 2.0 * largest);
  const double height = d.bed_height == BedHeightRule::MeanTop ? mean_top : highest;
  // Clumps by their union volume: their pebbles overlap by design.
  const double solid = d.pack.clumps ? solid_volume(d.pack.model, bed) : solid_volume_of(bed);
  const double total = box.x * box.y * height;
  const double bulk = 1.0 - solid / total;

  nlohmann::json spheres = nlohmann::json::array();
  double sphere_mean = 0.0;
  const double radius = d.pack.measure.random_radius;
  if (d.pack.measure.random_count > 0) {
    const double c = d.sphere_clearance;
    if (height < 2.0 * (radius + c))
      throw InputError("measure.random_radius",
                       fmt::format("spheres of radius {:g} m, {:g} m clear of the floor and the "
                                   "top, do not fit in stage {}'s {:.4g} m bed",
                                   radius, c, k + 1, height));
    for (const MeasurementSphere& s :
         random_measurement_spheres(d.pack.measure.random_count, radius, {c, c, c},
                                    {box.x - c, box.y - c, height - c}, measure_seed)) {
      const double n = measure_porosity(bed, s).porosity;
      sphere_mean += n;
      spheres.push_back({{"centre_m", {s.centre.x, s.centre.y, s.centre.z}}, {"porosity", n}});
    }
    sphere_mean /= static_cast<double>(spheres.size());
  }
  StageMeasure m;
  m.added_solid = solid - solid_before;
  m.total_volume = total;
  m.porosity = d.porosity == FvPorosity::Spheres ? sphere_mean : bulk;
  const FvStageSpec& spec = d.stages[k];
  m.row = {{"stage", k + 1},
           {"fractions_mm", spec.label},
           {"sieve_mm", spec.sieves_mm.back()},
           {"sieves_mm", spec.sieves_mm},
           {"balls", bed.size()},
           {"balls_added", bed.size() - balls_before},
           {"solid_volume_m3", solid},
           {"added_solid_volume_m3", m.added_solid},
           {"total_volume_m3", total},
           {"bed_height_mm", height * 1e3},
           {"bed_height_highest_mm", highest * 1e3},
           {"bed_height_mean_top_mm", mean_top * 1e3},
           {"porosity_spheres",
            d.pack.measure.random_count > 0 ? nlohmann::json(sphere_mean) : nlohmann::json()},
           {"porosity_bulk", bulk},
           {"measurement_spheres", spheres},
           {"coordination_number",
            d.pack.clumps ? run["body_coordination_number"] : run["coordination_number"]},
           {"mean_contact_force_n", run["mean_contact_force_n"]},
           {"ball_hiding", run["ball_hiding"]},
           {"cycles", run["cycles"]},
           {"stop_reason", run["stop_reason"]},
           {"unbalanced_ratio", run["unbalanced_ratio"]},
           {"run_s", run["timings"]["total_s"]},
           {"directory", dir.string()}};
  if (d.pack.clumps) {
    m.row["clumps"] = bed.clumps.size();
    m.row["clump_angularity_index"] = run["clump_angularity_index"];
    m.row["pebble_coordination_number"] = run["coordination_number"];
  }
  return m;
}

// One packing run of a stage in its folder: skipped when finished (after checking that the deck
// it ran is this one), continued from its checkpoint when stopped; false when it stops at its
// wall-clock limit.
bool run_piece(const PackDeck& s, const std::string& name, const FvRunOptions& o) {
  const fs::path dir = s.output.directory;
  if (stage_finished(dir)) {
    require_restart_deck(s.text, (dir / "checkpoint.h5").string());
    return true;
  }
  PackRunOptions po;
  po.progress = o.progress;
  if (fs::exists(dir / "checkpoint.h5")) po.restart = (dir / "checkpoint.h5").string();
  if (o.progress) std::cerr << "fv-dem: " << name << (po.restart ? ", continued" : "") << "\n";
  const PackResult pr = run_pack(s, po);
  return pr.results.value("stop_reason", "") != "wall_clock";
}

// Whether a piece of the stage (its compaction, a densify or servo settling, a finished pass)
// has left a checkpoint or a result that a continued pipeline goes on from.
bool stage_started(const fs::path& stage_dir) {
  for (const char* piece : {".", "densify", "servo/settle"})
    if (fs::exists(stage_dir / piece / "checkpoint.h5")) return true;
  for (const char* pass : {"expand", "servo"})
    if (fs::exists(stage_dir / pass / "pass.json")) return true;
  return false;
}

// Runs (or continues) one repeat's stages; false when a stage stopped at its wall-clock limit.
bool run_stages(const FvDeck& d, const fs::path& dir, int r, const FvRunOptions& o,
                std::vector<StageMeasure>& out) {
  const std::uint64_t particle_seed =
      d.pack.particles.generation.seed + static_cast<std::uint64_t>(r);
  const std::uint64_t measure_seed = d.pack.measure.random_seed + static_cast<std::uint64_t>(r);
  ParticleSet below;
  double solid_before = 0.0;
  for (std::size_t k = 0; k < d.stages.size(); ++k) {
    const fs::path stage_dir = dir / fmt::format("stage_{:02d}", k + 1);
    PackDeck s = d.pack;
    s.particles.fractions.clear();
    s.particles.file = (stage_dir / "input.csv").string();
    s.output.directory = stage_dir.string();
    const bool expand = k == 0 && d.expand;
    // A stage input no piece of the stage has continued from is made again: one left by a run
    // killed before its first checkpoint may come from another deck.
    if (d.pack.clumps) { // the basic model is the [clumps] population alone, seeded per repeat
      s.particles.file.reset();
      s.clumps->population.seed += static_cast<std::uint64_t>(r);
    } else if (!stage_started(stage_dir)) {
      const std::uint64_t seed = particle_seed * 1000 + k;
      const ParticleSet input = expand ? expansion_start(d, seed) : stage_input(d, k, below, seed);
      fs::create_directories(stage_dir);
      write_particle_csv(*s.particles.file, input,
                         fmt::format("mixdem {} fv-dem stage {} ({}): {}", version_string, k + 1,
                                     d.stages[k].label,
                                     expand ? "the balls at the start radii of [fv.expand]"
                                            : fmt::format("the bed of stage {} and the balls "
                                                          "added above it",
                                                          k)));
    }
    const std::string name =
        fmt::format("stage {}/{} ({})", k + 1, d.stages.size(), d.stages[k].label);
    nlohmann::json passes = nlohmann::json::object();
    if (expand) {
      const PassResult p = run_expand_pass(d, *s.particles.file, stage_dir / "expand", o.progress);
      s.particles.file = p.particles_csv;
      passes["expand"] = p.summary;
    }
    if (d.densify) {
      PackDeck pre = s;
      pre.output.directory = (stage_dir / "densify").string();
      pre.model.materials[static_cast<std::size_t>(d.pack.ball_material)].friction =
          d.densify->friction;
      if (d.densify->gravity) pre.model.gravity = {0.0, 0.0, -*d.densify->gravity};
      pre.limits.max_cycles = d.densify->max_cycles;
      if (!run_piece(pre, name + ", densifying", o)) return false;
      s.particles.file = (stage_dir / "densify" / "particles.csv").string();
    }
    if (d.servo) { // on the bed settled first: a lid cannot follow balls still falling
      PackDeck pre = s;
      pre.output.directory = (stage_dir / "servo" / "settle").string();
      if (!run_piece(pre, name + ", settling before the servo", o)) return false;
      const PassResult p = run_servo_pass(d, pre.output.directory + "/particles.csv",
                                          stage_dir / "servo", o.progress);
      s.particles.file = p.particles_csv;
      passes["servo"] = p.summary;
    }
    if (!run_piece(s, name, o)) return false;
    out.push_back(measure_stage(d, k, stage_dir, solid_before, below.size(), measure_seed));
    out.back().row["passes"] = passes;
    solid_before = out.back().row["solid_volume_m3"].get<double>();
    below = stage_bed(d, stage_dir);
  }
  return true;
}

// f_v of every sieve of the gradation: the stages' down to the finest simulated sieve, the fines
// rule below it.
std::vector<mix::FvEntry> fv_entries(const FvDeck& d, const std::vector<double>& stage_fv) {
  std::vector<mix::FvEntry> e;
  for (double sieve : d.sieves_mm) {
    std::optional<double> v;
    for (std::size_t k = 0; k < d.stages.size(); ++k)
      for (double s : d.stages[k].sieves_mm)
        if (s == sieve) v = stage_fv[k];
    if (!v) v = d.fines_table ? *d.fines_table->fv_at(sieve) : -1.0; // eq. (5.10)
    e.push_back({sieve, *v});
  }
  return e;
}

std::string stage_csv(const nlohmann::json& stages) {
  std::string t = "stage,sieve_mm,fractions_mm,balls,solid_volume_m3,total_volume_m3,"
                  "bed_height_mm,porosity_spheres,porosity_bulk,fv,fs,mean_contact_force_n,"
                  "coordination_number,cycles,stop_reason,run_s\n";
  for (const auto& s : stages)
    t += fmt::format(
        "{},{},\"{}\",{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s["stage"].get<long>(),
        opening(s["sieve_mm"].get<double>()), s["fractions_mm"].get<std::string>(),
        s["balls"].get<long>(), s["solid_volume_m3"].get<double>(),
        s["total_volume_m3"].get<double>(), s["bed_height_mm"].get<double>(),
        s["porosity_spheres"].is_null() ? std::string()
                                        : fmt::format("{}", s["porosity_spheres"].get<double>()),
        s["porosity_bulk"].get<double>(), s["fv"].get<double>(), s["fs"].get<double>(),
        s["mean_contact_force_n"].get<double>(), s["coordination_number"].get<double>(),
        s["cycles"].get<long>(), s["stop_reason"].get<std::string>(), s["run_s"].get<double>());
  return t;
}

void write_plots(const FvDeck& d, const nlohmann::json& stages, const mix::FvTable& table,
                 const fs::path& dir) {
  io::PlotSeries fv{"f_v", {}, {}, true}, fs_series{"f_s (eq. 5.19)", {}, {}, true};
  for (const mix::FvEntry& e : table.entries()) {
    fv.x.push_back(e.opening_mm);
    fv.y.push_back(e.fv);
  }
  io::PlotSeries spheres{"measurement spheres", {}, {}, true}, bulk{"bulk", {}, {}, true};
  for (const auto& s : stages) {
    fs_series.x.push_back(s["sieve_mm"].get<double>());
    fs_series.y.push_back(s["fs"].get<double>());
    if (!s["porosity_spheres"].is_null()) {
      spheres.x.push_back(s["stage"].get<double>());
      spheres.y.push_back(s["porosity_spheres"].get<double>());
    }
    bulk.x.push_back(s["stage"].get<double>());
    bulk.y.push_back(s["porosity_bulk"].get<double>());
  }
  io::write_line_plot({d.table_name + ": f_v and f_s from DEM packing",
                       "sieve size (mm)",
                       "factor",
                       true,
                       false,
                       {fv, fs_series}},
                      dir / "fv_fs");
  std::vector<io::PlotSeries> por{bulk};
  if (!spheres.x.empty()) por.insert(por.begin(), spheres);
  io::write_line_plot(
      {d.table_name + ": porosity after each stage", "stage", "porosity", false, false, por},
      dir / "porosity");
}

nlohmann::json by_sieve(const std::vector<mix::FvEntry>& e) {
  nlohmann::json j = nlohmann::json::object();
  for (const mix::FvEntry& x : e)
    j[opening(x.opening_mm)] = x.fv;
  return j;
}

// The summary files of a pipeline (written when it completes) and of a repeat.
bool is_summary_output(const std::string& f) {
  return f == "fv_dem.json" || f == "fv_table.toml" || f == "fv_table.csv" || f == "fs.csv" ||
         f == "stages.csv" || f == "stages.json" || f.rfind("fv_fs.", 0) == 0 ||
         f.rfind("porosity.", 0) == 0;
}
bool is_repeat_output(const std::string& f) {
  return f == "stages.csv";
}

fs::path repeat_directory(const fs::path& out, int repeats, int r) {
  return repeats == 1 ? out : out / fmt::format("repeat_{:02d}", r + 1);
}

// Before anything moves: every stage piece this run would continue was run from this deck.
void require_stages_of_this_deck(const FvDeck& d, const fs::path& out, int repeats) {
  for (int r = 0; r < repeats; ++r)
    for (std::size_t k = 0; k < d.stages.size(); ++k) {
      const fs::path stage = repeat_directory(out, repeats, r) / fmt::format("stage_{:02d}", k + 1);
      for (const fs::path& c : {stage / "checkpoint.h5", stage / "densify" / "checkpoint.h5"})
        if (fs::exists(c)) require_restart_deck(d.pack.text, c.string());
    }
}

// An earlier pipeline's summary would read as this run's while this one is incomplete: moved to
// previous/ (complete stages stay and are continued).
std::size_t set_aside_summaries(const fs::path& out, int repeats) {
  std::size_t n = io::set_aside_earlier_run(out, is_summary_output, {}, "output.directory");
  io::note_set_aside(n, out);
  for (int r = 0; repeats > 1 && r < repeats; ++r) {
    const fs::path dir = repeat_directory(out, repeats, r);
    const std::size_t m = io::set_aside_earlier_run(dir, is_repeat_output, {}, "output.directory");
    io::note_set_aside(m, dir);
    n += m;
  }
  return n;
}

} // namespace

FvResult run_fv_pipeline(const FvDeck& d, const FvRunOptions& o) {
  if (o.repeat < 1 || o.repeat > max_fv_repeats)
    throw InputError("--repeat",
                     fmt::format("must lie in [1, {}], got {}", max_fv_repeats, o.repeat));
  const fs::path out = !o.output_directory.empty()        ? fs::path(o.output_directory)
                       : !d.pack.output.directory.empty() ? fs::path(d.pack.output.directory)
                                                          : fs::path(d.pack.file).stem();
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec)
    throw InputError("output.directory", "cannot create '" + out.string() + "': " + ec.message());
  require_stages_of_this_deck(d, out, o.repeat);
  const std::size_t set_aside = set_aside_summaries(out, o.repeat);

  FvResult res;
  nlohmann::json& j = res.results;
  j["mixdem_version"] = version_string;
  j["deck_file"] = d.pack.file;
  j["deck"] = d.pack.text;
  j["repeat"] = o.repeat;
  j["earlier_run_files_set_aside"] = set_aside;
  j["fv_porosity"] = d.porosity == FvPorosity::Spheres ? "spheres" : "bulk";
  j["bed_height_rule"] = d.bed_height == BedHeightRule::MeanTop ? "mean_top" : "highest";
  j["sphere_clearance_m"] = d.sphere_clearance;
  j["fines_rule"] =
      d.fines_table ? "table " + d.fines_table->name() : std::string("fill (eq. 5.10)");
  j["repeats"] = nlohmann::json::array();
  std::vector<std::vector<double>> fv_runs, fs_runs; // [repeat][stage]
  for (int r = 0; r < o.repeat; ++r) {
    const fs::path dir = repeat_directory(out, o.repeat, r);
    std::vector<StageMeasure> m;
    if (!run_stages(d, dir, r, o, m)) {
      j["complete"] = false;
      j["stopped_at"] = {{"repeat", r + 1}, {"stage", m.size() + 1}};
      res.report = fmt::format("stage {} of repeat {} stopped at run.max_wall_time; its checkpoint "
                               "is in {}: run the same command again to continue\n",
                               m.size() + 1, r + 1, dir.string());
      return res;
    }
    std::vector<mix::PackingStage> st;
    for (const StageMeasure& s : m)
      st.push_back({s.added_solid, s.total_volume, s.porosity});
    const std::vector<mix::PackingFactors> f = mix::packing_factors(st);
    nlohmann::json stages = nlohmann::json::array();
    fv_runs.emplace_back();
    fs_runs.emplace_back();
    for (std::size_t k = 0; k < m.size(); ++k) {
      m[k].row["fv"] = f[k].fv;
      m[k].row["fs"] = f[k].fs;
      fv_runs.back().push_back(f[k].fv);
      fs_runs.back().push_back(f[k].fs);
      stages.push_back(m[k].row);
    }
    const std::vector<mix::FvEntry> entries = fv_entries(d, fv_runs.back());
    j["repeats"].push_back(
        {{"repeat", r + 1},
         {"particles_seed", d.pack.particles.generation.seed + r},
         {"measure_seed", d.pack.measure.random_seed + r},
         {"clumps_seed",
          d.pack.clumps ? nlohmann::json(d.pack.clumps->population.seed + r) : nlohmann::json()},
         {"stages", stages},
         {"fv", by_sieve(entries)}});
    if (o.repeat > 1) io::write_file_atomically((dir / "stages.csv").string(), stage_csv(stages));
  }
  j["complete"] = true;
  j["stages"] = j["repeats"][0]["stages"];

  // Means over the repeats (the single run when there is one), 95 % intervals per stage.
  std::vector<double> fv_mean, fs_mean;
  nlohmann::json interval = nlohmann::json::object();
  for (std::size_t k = 0; k < d.stages.size(); ++k) {
    std::vector<double> a, b;
    for (int r = 0; r < o.repeat; ++r) {
      a.push_back(fv_runs[r][k]);
      b.push_back(fs_runs[r][k]);
    }
    const mix::MeanInterval mi = mix::mean_interval_95(a);
    fv_mean.push_back(mi.mean);
    fs_mean.push_back(mix::mean_interval_95(b).mean);
    for (double s : d.stages[k].sieves_mm)
      interval[opening(s)] = {{"mean", mi.mean},
                              {"low", mi.low()},
                              {"high", mi.high()},
                              {"half_width", mi.half_width},
                              {"values", a}};
  }
  const std::vector<mix::FvEntry> entries = fv_entries(d, fv_mean);
  mix::FvTable table(d.table_name, entries, "fv-dem");
  table.nmps_mm = d.nmps_mm;
  table.gradation_type = d.gradation_type;
  table.description = fmt::format(
      "DEM sequential packing (seed Figure 5-8), {} run(s); f_v from the {} porosity, bed height "
      "by the {} rule; material passing {} mm: {}",
      o.repeat, j["fv_porosity"].get<std::string>(), j["bed_height_rule"].get<std::string>(),
      opening(d.finest_sieve_mm), j["fines_rule"].get<std::string>());
  table.source =
      fmt::format("mixdem fv-dem {}, deck {}, particles.seed {}, measure.seed {}", version_string,
                  d.pack.file, d.pack.particles.generation.seed, d.pack.measure.random_seed);
  j["fv"] = by_sieve(entries);
  if (o.repeat > 1) j["fv_interval"] = interval;
  nlohmann::json fs_json = nlohmann::json::object();
  std::string fs_text = "# f_s per sieve (seed eq. 5.19), " + table.source + "\nsieve_mm,fs\n";
  for (std::size_t k = 0; k < d.stages.size(); ++k)
    for (double s : d.stages[k].sieves_mm) {
      fs_json[opening(s)] = fs_mean[k];
      fs_text += fmt::format("{},{:.6g}\n", opening(s), fs_mean[k]);
    }
  j["fs"] = fs_json;
  j["files"] = {{"fv_table_toml", (out / "fv_table.toml").string()},
                {"fv_table_csv", (out / "fv_table.csv").string()},
                {"fs_csv", (out / "fs.csv").string()},
                {"stages_csv", (out / "stages.csv").string()},
                {"stages_json", (out / "stages.json").string()},
                {"results", (out / "fv_dem.json").string()}};
  io::write_file_atomically((out / "fv_table.toml").string(), mix::to_toml(table));
  io::write_file_atomically((out / "fv_table.csv").string(), mix::to_csv(table));
  io::write_file_atomically((out / "fs.csv").string(), fs_text);
  io::write_file_atomically((out / "stages.csv").string(), stage_csv(j["stages"]));
  io::write_file_atomically((out / "stages.json").string(),
                            nlohmann::json{{"stages", j["stages"]}, {"fv", j["fv"]}}.dump(2) +
                                "\n");
  if (o.plots) {
    write_plots(d, j["stages"], table, out);
    j["files"]["plots"] = {(out / "fv_fs.svg").string(), (out / "porosity.svg").string()};
  }
  io::write_file_atomically((out / "fv_dem.json").string(), j.dump(2) + "\n");
  res.complete = true;

  std::string& t = res.report;
  t += fmt::format("{}: f_v from DEM packing, {} stage(s), {} run(s); f_v from the {} porosity, "
                   "bed height by the {} rule\n",
                   d.table_name, d.stages.size(), o.repeat, j["fv_porosity"].get<std::string>(),
                   j["bed_height_rule"].get<std::string>());
  t += fmt::format("{:>5} {:>18} {:>7} {:>10} {:>9} {:>9} {:>8} {:>8} {:>10} {:>8}\n", "stage",
                   "fractions (mm)", "balls", "height mm", "n spheres", "n bulk", "f_v", "f_s",
                   "F mean N", "run s");
  for (const auto& s : j["stages"])
    t += fmt::format("{:>5} {:>18} {:>7} {:>10.2f} {:>9} {:>9.4f} {:>8.4f} {:>8.4f} {:>10.4g} "
                     "{:>8.1f}\n",
                     s["stage"].get<long>(), s["fractions_mm"].get<std::string>().substr(0, 18),
                     s["balls"].get<long>(), s["bed_height_mm"].get<double>(),
                     s["porosity_spheres"].is_null()
                         ? std::string("-")
                         : fmt::format("{:.4f}", s["porosity_spheres"].get<double>()),
                     s["porosity_bulk"].get<double>(), s["fv"].get<double>(), s["fs"].get<double>(),
                     s["mean_contact_force_n"].get<double>(), s["run_s"].get<double>());
  t += "f_v table (" + (out / "fv_table.toml").string() + "):\n";
  for (const mix::FvEntry& e : entries) {
    t += fmt::format("  {:>6} mm  {:+.4f}", opening(e.opening_mm), e.fv);
    if (o.repeat > 1 && interval.contains(opening(e.opening_mm)))
      t += fmt::format("  (95 % interval {:+.4f} .. {:+.4f})",
                       interval[opening(e.opening_mm)]["low"].get<double>(),
                       interval[opening(e.opening_mm)]["high"].get<double>());
    t += "\n";
  }
  return res;
}

} // namespace mixdem::dem
