#include "host/dem/fv_deck.hpp"

#include "host/dem/clump_deck.hpp"
#include "host/dem/fv_passes.hpp"

#include "math/error.hpp"
#include "mixdesign/gradation.hpp"
#include "mixdesign/power_line.hpp"
#include "mixdesign/text_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

namespace mixdem::dem {

namespace {

using Dim = math::units::Dimension;

bool same_sieve(double a_mm, double b_mm) {
  return std::fabs(a_mm - b_mm) <= 1e-6 * b_mm;
}

double sieve_mm(const io::DeckTable& t, const char* key, const std::vector<double>& sieves) {
  const double v = t.quantity(key, Dim::Length) * 1e3;
  for (double s : sieves)
    if (same_sieve(v, s)) return s;
  throw t.error(key,
                fmt::format("{} mm is not a sieve of particles.sieves", mix::format_opening(v)));
}

// 0 when `key` is `first` (also its default), 1 when it is `second`.
int either(const io::DeckTable& t, const char* key, const char* first, const char* second) {
  const std::string v = t.string_or(key, first);
  if (v != first && v != second)
    throw t.error(key, fmt::format("'{}' is neither \"{}\" nor \"{}\"", v, first, second));
  return v == first ? 0 : 1;
}

// A built-in table name or a file relative to the deck.
mix::FvTable fines_table(const io::DeckTable& fv, const std::string& deck_file) {
  const std::string name = fv.string_or("fines_table", "coarse-regression");
  for (const std::string& b : mix::builtin_fv_table_names())
    if (b == name) return mix::builtin_fv_table(name);
  const std::filesystem::path file = std::filesystem::path(deck_file).parent_path() / name;
  try {
    return mix::load_fv_table(file.string());
  } catch (const InputError& e) {
    throw fv.error("fines_table", e.what());
  }
}

void read_stages(FvDeck& d, const io::DeckTable& fv) {
  const std::vector<SizeFraction>& all = d.pack.particles.fractions;
  d.stages.assign(1, FvStageSpec{}); // the basic model first, then one stage per finer fraction
  for (std::size_t i = 0; i < all.size(); ++i) {
    const bool basic = d.sieves_mm[i + 1] >= d.basic_sieve_mm * (1.0 - 1e-9);
    if (!basic) d.stages.emplace_back();
    FvStageSpec& s = d.stages.back();
    s.fractions.push_back(all[i]);
    s.sieves_mm.push_back(d.sieves_mm[i]);
    s.label += (s.label.empty() ? "" : ", ") + all[i].label;
  }
  for (const FvStageSpec& s : d.stages) {
    long balls = 0;
    for (const SizeFraction& f : s.fractions)
      balls += ball_count(f);
    if (balls == 0)
      throw fv.error(&s == &d.stages.front() ? "basic_sieve" : "particles.passing",
                     fmt::format("stage {} gives no balls (fractions {}): nothing to add",
                                 &s - d.stages.data() + 1, s.label));
  }
}

// Expected solid volume of a stage: its balls' mean volumes, or for the basic model with [clumps]
// the population's union volumes (each size class's count shared among the AI groups by their
// proportions, a group's clumps by the mean of its templates scaled to the class's size).
double stage_solid_volume(const FvDeck& d, std::size_t k) {
  double v = 0.0;
  if (k == 0 && d.pack.clumps) {
    const ClumpSource& c = *d.pack.clumps;
    for (const shape::SizeClass& s : c.population.sizes)
      for (std::size_t g = 0; g < shape::ai_groups.size(); ++g) {
        double sum = 0.0;
        int n = 0;
        for (std::size_t t = 0; t < c.templates.size(); ++t)
          if (c.templates[t].group == static_cast<int>(g)) {
            sum += d.pack.model.clump_shapes.at(t).volume *
                   std::pow(s.size / c.templates[t].clump.sieve_size, 3);
            ++n;
          }
        if (n > 0) v += s.count * c.population.group_proportions[g] * sum / n;
      }
    return v;
  }
  for (const SizeFraction& f : d.stages[k].fractions)
    v += static_cast<double>(ball_count(f)) * mean_ball_volume(f.min_radius, f.max_radius);
  return v;
}

// Each stage is generated above the previous bed, which is at least as high as its solid volume
// packed at the densest random packing; a stage that cannot fit even then is bad input now, not
// an error after hours of running.
void check_stages_fit(const FvDeck& d) {
  const math::Vec3 box = d.pack.box.size;
  const double floor_area = box.x * box.y;
  const double fill = d.pack.particles.generation.solid_fraction.value_or(max_random_fill);
  double below = 0.0; // solid volume of the previous stages
  for (std::size_t k = 0; k < d.stages.size(); ++k) {
    const double added = stage_solid_volume(d, k);
    double largest = 0.0;
    for (const SizeFraction& f : d.stages[k].fractions)
      largest = std::max(largest, f.max_radius);
    const double needed = below / (floor_area * densest_solid_fraction) +
                          std::max(added / (floor_area * fill), 2.0 * largest);
    if (needed > box.z)
      throw InputError("box.size",
                       fmt::format("stage {} ({}) cannot be generated in the box: the bed below "
                                   "it and its {:.6g} m3 of balls at solid fraction {:g} need at "
                                   "least {:.4g} m of height, the box is {:.4g} m high",
                                   k + 1, d.stages[k].label, added, fill, needed, box.z));
    below += added;
  }
  if (d.porosity == FvPorosity::Spheres) {
    const double radius = d.pack.measure.random_radius;
    if (d.pack.measure.random_count < 1)
      throw InputError("measure.random_count",
                       "fv.porosity = \"spheres\" needs random measurement spheres (Table 5-10)");
    const double lowest = stage_solid_volume(d, 0) / (floor_area * densest_solid_fraction);
    if (2.0 * (radius + d.sphere_clearance) > std::min({box.x, box.y, lowest}))
      throw InputError("measure.random_radius",
                       fmt::format("spheres of radius {:g} m, {:g} m clear of the walls "
                                   "(fv.sphere_clearance), do not fit in the basic bed (at least "
                                   "{:.4g} m high in a {:g} x {:g} m box)",
                                   radius, d.sphere_clearance, lowest, box.x, box.y));
  }
}

// With [clumps] the basic model is the clump population (seed 9.2.2) and nothing else: the clump
// poses are not carried from one stage's bed into the next, so later stages and the passes that
// restart a stage from a particle file are refused by the key that asks for them.
void check_clump_basic_model(const FvDeck& d) {
  const ClumpSource& c = *d.pack.clumps;
  if (c.each_group)
    throw InputError("clumps.each_group", "fv-dem runs one population; give clumps.group or "
                                          "[clumps.angularity] and run the deck once per group");
  if (d.stages.size() > 1)
    throw InputError("particles.smallest_sieve",
                     fmt::format("with [clumps] fv-dem runs the basic model only: set it to "
                                 "fv.basic_sieve ({} mm), got {} mm (later stages with clumps are "
                                 "not supported)",
                                 mix::format_opening(d.basic_sieve_mm),
                                 mix::format_opening(d.finest_sieve_mm)));
  if (d.densify) throw InputError("fv.densify", "not supported with [clumps]");
  if (d.expand) throw InputError("fv.expand", "not supported with [clumps]");
  if (d.servo) throw InputError("fv.servo", "not supported with [clumps]");
  const double lo = d.basic_sieve_mm, hi = d.sieves_mm.front();
  for (const shape::SizeClass& s : c.population.sizes)
    if (s.size * 1e3 < lo * (1.0 - 1e-9) || s.size * 1e3 > hi * (1.0 + 1e-9))
      throw InputError("clumps.size.size",
                       fmt::format("{} mm lies outside the basic model's fractions ({} to {} mm)",
                                   mix::format_opening(s.size * 1e3), mix::format_opening(lo),
                                   mix::format_opening(hi)));
}

} // namespace

FvDeck parse_fv_deck(const std::string& text, const std::string& name) {
  const io::DeckTable root = io::parse_deck(text, name);
  FvDeck d;
  d.pack = read_pack_deck(root);
  if (d.pack.particles.file || d.pack.particles.fractions.empty())
    throw InputError("particles", "fv-dem generates its stages from a gradation: give "
                                  "particles.sieves, passing and smallest_sieve, not a file");
  const io::DeckTable p = root.table("particles");
  for (double s : p.quantities("sieves", Dim::Length))
    d.sieves_mm.push_back(s * 1e3);
  d.passing = p.numbers("passing");
  d.finest_sieve_mm = p.quantity("smallest_sieve", Dim::Length) * 1e3;

  const io::DeckTable fv = root.table("fv");
  d.nmps_mm = sieve_mm(fv, "nmps", d.sieves_mm);
  d.basic_sieve_mm = sieve_mm(fv, "basic_sieve", d.sieves_mm);
  if (d.basic_sieve_mm < d.finest_sieve_mm * (1.0 - 1e-9) ||
      same_sieve(d.basic_sieve_mm, d.sieves_mm.front()))
    throw fv.error("basic_sieve",
                   fmt::format("must lie between the largest sieve and particles.smallest_sieve "
                               "({} mm), got {} mm",
                               mix::format_opening(d.finest_sieve_mm),
                               mix::format_opening(d.basic_sieve_mm)));
  d.porosity =
      either(fv, "porosity", "spheres", "bulk") == 0 ? FvPorosity::Spheres : FvPorosity::Bulk;
  d.bed_height = either(fv, "bed_height", "mean_top", "highest") == 0 ? BedHeightRule::MeanTop
                                                                      : BedHeightRule::Highest;
  d.sphere_clearance = fv.optional_quantity("sphere_clearance", Dim::Length).value_or(0.0);
  if (!(d.sphere_clearance >= 0.0 && d.sphere_clearance < 1e3))
    throw fv.error("sphere_clearance",
                   fmt::format("must be a length >= 0, got {:g} m", d.sphere_clearance));
  if (either(fv, "fines", "table", "fill") == 0) {
    d.fines_table = fines_table(fv, name);
    for (double s : d.sieves_mm)
      if (s < d.finest_sieve_mm * (1.0 + 1e-9) && !d.fines_table->fv_at(s))
        throw fv.error("fines_table", fmt::format("table '{}' has no f_v for the {} mm sieve",
                                                  d.fines_table->name(), mix::format_opening(s)));
  } else if (fv.has("fines_table")) {
    throw fv.error("fines_table", "only with fines = \"table\"");
  }
  if (const auto t = fv.optional_table("densify")) {
    DensifySpec ds;
    ds.friction = t->number("friction");
    if (!(ds.friction >= 0.0 && ds.friction <= 100.0))
      throw t->error("friction", fmt::format("must lie in [0, 100], got {:g}", ds.friction));
    ds.gravity = t->optional_quantity("gravity", Dim::Acceleration);
    if (ds.gravity && !(*ds.gravity > 0.0 && *ds.gravity <= 1000.0))
      throw t->error("gravity", fmt::format("must lie in (0, 1000] m/s2, got {:g}", *ds.gravity));
    ds.max_cycles = t->integer("max_cycles");
    if (ds.max_cycles < 1 || ds.max_cycles % d.pack.limits.check_interval != 0)
      throw t->error("max_cycles", fmt::format("must be a positive multiple of run.check_interval "
                                               "({}), got {}",
                                               d.pack.limits.check_interval, ds.max_cycles));
    d.densify = ds;
  }
  d.expand = read_expand_spec(fv, d.pack);
  d.servo = read_servo_spec(fv, d.pack);
  d.table_name = fv.string_or("name", std::filesystem::path(name).stem().string());
  std::vector<mix::SievePassing> points;
  for (std::size_t i = 0; i < d.sieves_mm.size(); ++i)
    points.push_back({d.sieves_mm[i], d.passing[i]});
  const mix::Gradation g(points, "particles.passing");
  d.gradation_type =
      fv.has("gradation_type")
          ? mix::parse_gradation_type(fv.string("gradation_type"), "fv.gradation_type")
          : mix::classify_by_pdc(g, d.nmps_mm).type;
  root.finish();
  read_stages(d, fv);
  if (d.pack.clumps) check_clump_basic_model(d);
  check_stages_fit(d);
  if (d.expand && expansion_lid_height(d) > d.pack.box.size.z)
    throw InputError("fv.expand.porosity",
                     fmt::format("at porosity {:g} the basic model fills the box to {:.4g} m, "
                                 "above its {:.4g} m height",
                                 d.expand->porosity, expansion_lid_height(d), d.pack.box.size.z));
  return d;
}

FvDeck load_fv_deck(const std::string& path) {
  return parse_fv_deck(mix::read_text_file(path), path);
}

} // namespace mixdem::dem
