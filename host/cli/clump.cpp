// `mixdem clump make` (three silhouettes -> clump template) and `mixdem clump library` (the
// synthetic angularity library of seed Figure 9-7).
#include "host/cli/command.hpp"
#include "host/cli/commands_list.hpp"
#include "host/cli/output.hpp"
#include "host/io/atomic_file.hpp"
#include "host/shape/clump_maker.hpp"
#include "host/shape/library.hpp"
#include "host/shape/library_table.hpp"
#include "host/shape/population.hpp"
#include "host/shape/template_file.hpp"
#include "math/error.hpp"
#include "math/units.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mixdem::cli {

namespace {

struct MakeOptions {
  std::vector<std::string> views;
  int spheres = 14;
  std::optional<double> tolerance;
  std::string size;
  std::string output;
  std::string name;
  int resolution = 40;
  double ai_tolerance = 0.15;
};

struct PopulateOptions {
  std::string deck;
  std::string output;
};

struct LibraryOptions {
  std::uint64_t seed = 1;
  int per_group = 3;
  int spheres = 14;
  std::string size = "9.5 mm";
  std::string output;
  std::vector<double> pebble_range{11, 16}; // whole counts, checked in run_library
};

// Aggregate sieve sizes span micrometres (fillers) to decimetres; outside 1 um - 1 m the mass
// properties under- or overflow (--size 1e300 m ended in "eigen-decomposition failed").
double sieve_size(const std::string& text) {
  const double s = math::units::parse_quantity(text, math::units::Dimension::Length, "--size");
  if (!(s >= 1e-6 && s <= 1.0))
    throw InputError("--size", fmt::format("'{}' is outside the sieve sizes a clump can model "
                                           "(1 um to 1 m)",
                                           text));
  return s;
}

nlohmann::json views_json(const std::array<shape::ViewAngularity, 3>& v) {
  return {{"front", v[0].angularity}, {"side", v[1].angularity}, {"top", v[2].angularity}};
}

nlohmann::json iou_json(const std::array<double, 3>& v) {
  return {{"front", v[0]}, {"side", v[1]}, {"top", v[2]}};
}

int run_make(const MakeOptions& o, const CliContext& ctx) {
  if (o.views.size() != 3)
    throw InputError("--views", "expected three images (front side top), got " +
                                    std::to_string(o.views.size()));
  shape::MakeOptions make;
  make.sieve_size = sieve_size(o.size);
  make.fill.spheres = o.spheres;
  make.fill.volume_tolerance = o.tolerance;
  make.resolution = o.resolution;
  make.angularity_tolerance = o.ai_tolerance;
  if (!(o.ai_tolerance > 0.0 && o.ai_tolerance < 1.0))
    throw InputError("--ai-tolerance",
                     fmt::format("must lie between 0 and 1, got {}", o.ai_tolerance));
  if (o.spheres < 1) throw InputError("--spheres", "must be at least 1");
  if (o.tolerance && !(*o.tolerance > 0.0 && *o.tolerance < 1.0))
    throw InputError("--tolerance", "must lie between 0 and 1");
  if (o.resolution < shape::min_resolution || o.resolution > shape::max_resolution)
    throw InputError("--resolution",
                     fmt::format("must lie in [{}, {}] voxels along the longest extent, got {}",
                                 shape::min_resolution, shape::max_resolution, o.resolution));
  const shape::ThreeViews views = shape::read_views(o.views[0], o.views[1], o.views[2]);
  const shape::ClumpReport r = shape::make_clump(views, make);
  if (!o.tolerance && r.clump.pebbles.size() < static_cast<std::size_t>(o.spheres))
    std::fprintf(stderr,
                 "mixdem: warning: --spheres %d: only %zu pebbles add volume to the hull at "
                 "--resolution %d; the template has %zu (a finer --resolution allows more)\n",
                 o.spheres, r.clump.pebbles.size(), o.resolution, r.clump.pebbles.size());
  if (!r.angularity_reached)
    std::fprintf(stderr,
                 "mixdem: warning: the clump's AI %.0f is not within %.0f %% of the particle's "
                 "AI %.0f with %zu pebbles (the best reached; more --spheres allow more)\n",
                 r.clump_angularity, 100.0 * o.ai_tolerance, r.particle_angularity,
                 r.clump.pebbles.size());
  shape::TemplateFile t;
  t.clump = r.clump;
  t.clump.name = o.name.empty() ? o.output : o.name;
  t.volume = r.properties.volume;
  t.principal_inertia_per_density = r.properties.principal_moments;
  t.angularity_index = r.clump_angularity;
  t.particle_angularity_index = r.particle_angularity;
  t.volume_error = r.volume_error;
  t.flat_elongated_ratio = r.particle_flat_elongated;
  t.sieve_size = make.sieve_size;
  const std::string text = shape::template_toml(t);
  const int group = shape::ai_group_of(r.particle_angularity);
  std::string out;
  if (ctx.json) {
    nlohmann::json j = {{"angularity_index", r.clump_angularity},
                        {"particle_angularity_index", r.particle_angularity},
                        {"ai_group", group < 0 ? "below 375" : shape::ai_groups[group].name},
                        {"volume_error", r.volume_error},
                        {"symmetric_volume_error", r.symmetric_volume_error},
                        {"view_iou", iou_json(r.view_iou)},
                        {"silhouette_weight", r.silhouette_weight},
                        {"angularity_target_reached", r.angularity_reached},
                        {"angularity_refined", r.refined},
                        {"spheres", r.clump.pebbles.size()},
                        {"volume_m3", r.properties.volume},
                        {"hull_volume_m3", r.hull_volume},
                        {"flat_elongated_ratio", r.particle_flat_elongated},
                        {"clump_flat_elongated_ratio", r.clump_flat_elongated},
                        {"view_angularity", views_json(r.particle_views)},
                        {"clump_view_angularity", views_json(r.clump_views)},
                        {"mass_properties_volume_error", r.properties.volume_error},
                        {"output", o.output}};
    out = json_text(j);
  } else {
    out = fmt::format("Clump template {} ({} spheres, sieve size {:.2f} mm)\n", o.output,
                      r.clump.pebbles.size(), make.sieve_size * 1e3);
    out += fmt::format("  particle AI {:.0f} (front {:.0f}, side {:.0f}, top {:.0f}), group {}\n",
                       r.particle_angularity, r.particle_views[0].angularity,
                       r.particle_views[1].angularity, r.particle_views[2].angularity,
                       group < 0 ? "below 375" : shape::ai_groups[group].name);
    out += fmt::format("  clump AI    {:.0f} (its own three projections{})\n", r.clump_angularity,
                       r.refined ? "; pebbles placed by the angularity refinement" : "");
    out += fmt::format("  volume {:.4g} m^3, visual hull {:.4g} m^3, volume error {:.1f} % "
                       "(symmetric {:.1f} %)\n",
                       r.properties.volume, r.hull_volume, 100.0 * r.volume_error,
                       100.0 * r.symmetric_volume_error);
    out += fmt::format("  silhouette IoU front {:.3f}, side {:.3f}, top {:.3f}\n", r.view_iou[0],
                       r.view_iou[1], r.view_iou[2]);
    out += fmt::format("  flat and elongated ratio {:.2f} (clump {:.2f})\n",
                       r.particle_flat_elongated, r.clump_flat_elongated);
  }
  io::write_file_atomically(o.output, text);
  print_all(out);
  return 0;
}

int run_library(const LibraryOptions& o, const CliContext& ctx) {
  shape::LibraryOptions lib;
  lib.seed = o.seed;
  lib.per_group = o.per_group;
  lib.spheres = o.spheres;
  lib.sieve_size = sieve_size(o.size);
  if (o.spheres < 1) throw InputError("--spheres", "must be at least 1");
  for (double n : o.pebble_range)
    if (!(n >= 1 && n <= 200 && n == std::floor(n)))
      throw InputError("--pebble-range", fmt::format("'{}' is not a pebble count in 1-200", n));
  if (o.pebble_range[1] < o.pebble_range[0])
    throw InputError("--pebble-range", "the low count is above the high one");
  const std::vector<shape::LibraryTemplate> entries = shape::build_library(o.output, lib);
  nlohmann::json list = nlohmann::json::array();
  std::string text = fmt::format("Angularity library in {} (seed {}):\n", o.output, o.seed);
  text += "  template            group    particle AI  clump AI  volume error  spheres\n";
  for (const auto& e : entries) {
    list.push_back({{"id", e.id},
                    {"group", shape::ai_groups[e.group].name},
                    {"particle_angularity_index", e.clump.particle_angularity_index},
                    {"angularity_index", e.clump.angularity_index},
                    {"volume_error", e.clump.volume_error},
                    {"spheres", e.clump.clump.pebbles.size()}});
    text += fmt::format("  {:<19} {:<8} {:>11.0f} {:>9.0f} {:>12.1f}% {:>8}\n", e.id,
                        shape::ai_groups[e.group].name, e.clump.particle_angularity_index,
                        e.clump.angularity_index, 100.0 * e.clump.volume_error,
                        e.clump.clump.pebbles.size());
  }
  const std::vector<shape::PebbleCountRow> rows =
      shape::pebble_count_table(o.output, entries, static_cast<int>(o.pebble_range[0]),
                                static_cast<int>(o.pebble_range[1]), lib.sieve_size);
  nlohmann::json table = nlohmann::json::array();
  text += "  per group and pebble count (means over the group's templates):\n"
          "  group    spheres  particle AI  clump AI  clump F&E  volume error  symmetric  IoU    "
          "AI within tolerance\n";
  for (const shape::PebbleCountRow& r : rows) {
    table.push_back({{"group", shape::ai_groups[r.group].name},
                     {"spheres", r.spheres},
                     {"templates", r.templates},
                     {"particle_angularity_index", r.particle_angularity},
                     {"angularity_index", r.clump_angularity},
                     {"clump_flat_elongated_ratio", r.clump_flat_elongated},
                     {"volume_error", r.volume_error},
                     {"symmetric_volume_error", r.symmetric_volume_error},
                     {"view_iou", r.view_iou},
                     {"angularity_within_tolerance", r.within_tolerance}});
    text +=
        fmt::format("  {:<8} {:>7} {:>12.0f} {:>9.0f} {:>10.2f} {:>12.1f}% {:>9.1f}% {:>6.3f} "
                    "{:>6}/{}\n",
                    shape::ai_groups[r.group].name, r.spheres, r.particle_angularity,
                    r.clump_angularity, r.clump_flat_elongated, 100.0 * r.volume_error,
                    100.0 * r.symmetric_volume_error, r.view_iou, r.within_tolerance, r.templates);
  }
  print_result(ctx.json, {{"templates", list}, {"pebble_counts", table}, {"output", o.output}},
               text);
  return 0;
}

int run_populate(const PopulateOptions& o, const CliContext& ctx) {
  const io::DeckTable deck = io::load_deck(o.deck);
  const io::DeckTable t = deck.table("population");
  const shape::PopulationSpec spec = shape::read_population_spec(t);
  // The library path is relative to the deck file.
  const std::string library_path =
      (std::filesystem::path(o.deck).parent_path() / t.string("library")).string();
  deck.finish();
  const std::vector<shape::LibraryTemplate> library = shape::read_library(library_path);
  const shape::Population pop = shape::generate_population(spec, library);
  std::array<int, shape::ai_groups.size()> per_group{};
  double solid = 0.0;
  for (const shape::ClumpInstance& c : pop.clumps) {
    ++per_group[c.group];
    solid += library[c.template_index].clump.volume * c.scale * c.scale * c.scale;
  }
  const math::Vec3 e = spec.box_hi - spec.box_lo;
  const double fraction = solid / (e.x * e.y * e.z);
  io::write_file_atomically(o.output + "_clumps.csv", shape::clumps_csv(pop, library));
  io::write_file_atomically(o.output + "_pebbles.csv", shape::pebbles_csv(pop));
  nlohmann::json groups = nlohmann::json::object();
  std::string text =
      fmt::format("{} clumps, {} pebbles, solid fraction {:.3f} -> {}_clumps.csv, "
                  "{}_pebbles.csv\n",
                  pop.clumps.size(), pop.pebbles.size(), fraction, o.output, o.output);
  for (std::size_t g = 0; g < per_group.size(); ++g) {
    groups[shape::ai_groups[g].name] = per_group[g];
    text += fmt::format("  AI {:<8} {:>6} clumps\n", shape::ai_groups[g].name, per_group[g]);
  }
  print_result(ctx.json,
               {{"clumps", pop.clumps.size()},
                {"pebbles", pop.pebbles.size()},
                {"solid_fraction", fraction},
                {"groups", groups}},
               text);
  return 0;
}

} // namespace

Command register_clump(Subcommand app) {
  Subcommand sub = app.add_subcommand("clump", "Clump templates of angular aggregates (seed 9.2)");
  sub.require_subcommand(1);

  Subcommand make = sub.add_subcommand(
      "make",
      "Make a clump template from three binary silhouettes of one particle.\n"
      "Views (seed 9.2.2, UIAIA): front = x-y plane, side = y-z plane, top = z-x plane; in each\n"
      "image the first-named axis runs along the columns (left to right), the second along the\n"
      "rows (bottom to top). PNG or PGM; pixels <= 63 are dark, >= 192 light, anything between\n"
      "is rejected (threshold scans first); the particle is the class not touching the border.\n"
      "Shared axes must have the same extent in pixels within max(2 px, 5 %).\n"
      "Angularity index: Rao, Tutumluer & Kim (2002), 24-gon, change of vertex angle in 10-degree\n"
      "classes, AI = sum e N(e), area-weighted over the views. The clump fills the visual hull\n"
      "with greedy inscribed spheres that cover the most hull volume plus silhouette area times\n"
      "a weight, the smallest weight of 0, 0.25, ..., 32 that brings the clump's AI within\n"
      "--ai-tolerance of the particle's (else the closest); a clump still out of it is then\n"
      "improved by swapping pebbles for inscribed ones that lower the AI miss plus (1 - view\n"
      "IoU) (angularity_refined). The particle's intermediate extent\n"
      "along the view axes is set to --size. JSON: angularity_index (the clump's own\n"
      "projections), particle_angularity_index (the input views), volume_error (relative to the\n"
      "visual hull), symmetric_volume_error (clump outside the hull plus hull not covered),\n"
      "view_iou (front, side, top), silhouette_weight, angularity_target_reached,\n"
      "angularity_refined, spheres.\n"
      "Example: mixdem clump make --views front.png side.png top.png --spheres 14 --size 9.5mm "
      "-o x.toml --json");
  auto mo = std::make_shared<MakeOptions>();
  make.add_option("--views", mo->views, "front side top images").required().expected(3);
  make.add_option("--spheres", mo->spheres, "number of pebbles (default 14)");
  make.add_option("--tolerance", mo->tolerance,
                  "instead: add pebbles until the uncovered hull fraction is at most this");
  make.add_option("--size", mo->size, "sieve size, e.g. 9.5mm").required();
  make.add_option("-o,--output", mo->output, "template file to write (TOML)").required();
  make.add_option("--name", mo->name, "template name (default: the output path)");
  make.add_option("--resolution", mo->resolution,
                  "hull voxels along the longest extent (default 40)");
  make.add_option("--ai-tolerance", mo->ai_tolerance,
                  "relative AI difference, clump to particle, the fill aims within (default 0.15)");

  Subcommand library = sub.add_subcommand(
      "library",
      "Regenerate the synthetic angularity library: five AI groups (375-450, 450-525, 525-600,\n"
      "600-675, >675; seed Figure 9-7), --per-group templates each, from seeded synthetic\n"
      "particles rendered to PNG views and run through `clump make`'s pipeline. Also reports,\n"
      "per group and pebble count of --pebble-range, the mean particle and clump AI, the clump's\n"
      "F&E ratio, volume errors and silhouette IoU (JSON: pebble_counts).\n"
      "Example: mixdem clump library --seed 1 --per-group 3 -o inputs/clumps");
  auto lo = std::make_shared<LibraryOptions>();
  library.add_option("--seed", lo->seed, "generator seed (default 1)");
  library.add_option("--per-group", lo->per_group, "templates per AI group (default 3)");
  library.add_option("--spheres", lo->spheres, "pebbles per template (default 14)");
  library.add_option("--size", lo->size, "sieve size of the templates (default 9.5 mm)");
  library.add_option("-o,--output", lo->output, "library directory").required();
  library
      .add_option("--pebble-range", lo->pebble_range,
                  "pebble counts of the per-group table, low high (default 11 16)")
      .expected(2);

  Subcommand populate = sub.add_subcommand(
      "populate",
      "Place a seeded, overlap-free population of clumps from a gradation and an AI\n"
      "distribution. Deck: [population] seed, box = [x, y, z], library = \"library.toml\"\n"
      "(relative to the deck), [[population.size]] size + count, [population.angularity]\n"
      "proportion per group (\"375-450\" ... \">675\"), summing to 1. Writes <out>_clumps.csv\n"
      "(pose per clump) and <out>_pebbles.csv (world-frame pebbles).\n"
      "Example: mixdem clump populate inputs/clumps/population_example.toml -o bed");
  auto po = std::make_shared<PopulateOptions>();
  populate.add_option("deck", po->deck, "population deck (TOML)").required();
  populate.add_option("-o,--output", po->output, "output prefix").required();

  return {sub, [make, library, mo, lo, populate, po](const CliContext& ctx) {
            if (make.parsed()) return run_make(*mo, ctx);
            if (populate.parsed()) return run_populate(*po, ctx);
            return run_library(*lo, ctx);
          }};
}

} // namespace mixdem::cli
