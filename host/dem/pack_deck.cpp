#include "host/dem/pack_deck.hpp"

#include "host/contact/law_reader.hpp"
#include "host/dem/contact_law_registry.hpp"
#include "host/dem/pack_deck_reader.hpp"
#include "host/dem/particle_csv.hpp"
#include "host/io/deck.hpp"
#include "math/error.hpp"
#include "mixdesign/text_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <variant>

namespace mixdem::dem {

namespace {

using Dim = math::units::Dimension;

math::Vec3 vec3(const io::DeckTable& t, const char* key, bool positive) {
  const std::vector<double> v = t.quantities(key, Dim::Length);
  if (v.size() != 3)
    throw t.error(key, fmt::format("expected 3 lengths (x, y, z), got {}", v.size()));
  if (positive)
    for (double c : v)
      if (!(c > 0.0)) throw t.error(key, fmt::format("lengths must be positive, got {:g} m", c));
  return {v[0], v[1], v[2]};
}

// "8650628 mm3", "0.0087 m3": a length unit cubed (math/units has no volume dimension).
double volume_quantity(const io::DeckTable& t, const char* key) {
  const std::string text = t.string(key);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  std::string unit(end);
  while (!unit.empty() && std::isspace(static_cast<unsigned char>(unit.front())))
    unit.erase(unit.begin());
  if (end == text.c_str() || unit.size() < 2 || unit.back() != '3' || !std::isfinite(value))
    throw t.error(key, "'" + text + "' is not a volume such as \"8650628 mm3\" or \"0.0087 m3\"");
  const double metres =
      math::units::to_si(1.0, unit.substr(0, unit.size() - 1), Dim::Length, t.full_path(key));
  if (!(value >= 0.0)) throw t.error(key, "volume must not be negative, got '" + text + "'");
  return value * metres * metres * metres;
}

Material read_material(const io::DeckTable& t) {
  Material m;
  m.name = t.string("name");
  m.density = t.quantity_or("density", Dim::Density, m.density);
  m.young_modulus = t.quantity("young_modulus", Dim::Pressure);
  m.poisson_ratio = t.number_or("poisson_ratio", m.poisson_ratio);
  m.friction = t.number_or("friction", m.friction);
  m.normal_damping_ratio = t.number_or("normal_damping_ratio", 0.0);
  m.shear_damping_ratio = t.number_or("shear_damping_ratio", 0.0);
  if (!(m.density > 0.0))
    throw t.error("density", fmt::format("must be positive, got {:g} kg/m3", m.density));
  if (!(m.young_modulus > 0.0))
    throw t.error("young_modulus", fmt::format("must be positive, got {:g} Pa", m.young_modulus));
  if (!(m.poisson_ratio >= 0.0 && m.poisson_ratio < 0.5))
    throw t.error("poisson_ratio", fmt::format("must be in [0, 0.5), got {:g}", m.poisson_ratio));
  if (!(m.friction >= 0.0))
    throw t.error("friction", fmt::format("must not be negative, got {:g}", m.friction));
  // Coulomb coefficients of aggregates are below 1; 100 already means "never slides" and keeps
  // mu F^n far from overflow (friction 1e300 was accepted).
  if (m.friction > 100.0)
    throw t.error("friction", fmt::format("must lie in [0, 100], got {:g}", m.friction));
  for (const char* k : {"normal_damping_ratio", "shear_damping_ratio"}) {
    const double v = t.number_or(k, 0.0);
    if (!(v >= 0.0 && v <= 1.0)) throw t.error(k, fmt::format("must be in [0, 1], got {:g}", v));
  }
  return m;
}

// [model] law: the law of every pair without a [[contact_law]], from the materials' constants.
ContactLaw read_model_law(const io::DeckTable& t) {
  const std::string name = t.string_or("law", "hertz_mindlin");
  const std::optional<ContactLaw> law = law_named(name);
  if (!law) throw t.error("law", "'" + name + "' is not a contact law (" + known_law_names() + ")");
  if (*law != ContactLaw::Linear && *law != ContactLaw::HertzMindlin)
    throw t.error("law", "'" + name + "' takes parameters of its own: give it in a " +
                             "[[contact_law]] table with the materials it joins (model.law is " +
                             "linear or hertz_mindlin, from the materials' constants)");
  return *law;
}

// [[contact_law]] tables: materials = ["aggregate", "mastic"], law = "..." and the law's
// parameters (host/contact/law_registry.cpp; bonding_gap for bonded laws): the pair's law
// instead of model.law (walls pair through their material).
void read_pair_laws(const io::DeckTable& root, Model& model) {
  for (const io::DeckTable& t : root.tables("contact_law")) {
    const std::vector<std::string> names = t.strings("materials");
    if (names.size() != 2)
      throw t.error("materials", fmt::format("expected two material names, got {}", names.size()));
    PairLaw p;
    int* index[2] = {&p.material_a, &p.material_b};
    for (int k = 0; k < 2; ++k) {
      const auto at = std::find_if(model.materials.begin(), model.materials.end(),
                                   [&](const Material& m) { return m.name == names[k]; });
      if (at == model.materials.end())
        throw t.error("materials", "no [[material]] named '" + names[k] + "'");
      *index[k] = static_cast<int>(at - model.materials.begin());
    }
    for (const PairLaw& q : model.pair_laws)
      if ((q.material_a == p.material_a && q.material_b == p.material_b) ||
          (q.material_a == p.material_b && q.material_b == p.material_a))
        throw t.error("materials", "the pair '" + names[0] + "', '" + names[1] +
                                       "' already has a [[contact_law]]");
    const contact::ContactLawSpec spec = contact::read_contact_law(t);
    p.law = *law_named(spec.info->name);
    if (!spec.from_materials) // the registry's alternatives are ContactLaw's, one place later
      std::visit([&](const auto& own) { p.parameters = own; }, spec.params);
    p.bonding_gap = spec.info->acts_beyond_touch ? spec.bonding_gap : -1.0;
    model.pair_laws.push_back(p);
  }
}

} // namespace

int material_index(const io::DeckTable& t, const char* key, const std::vector<Material>& ms) {
  const std::string name = t.string(key);
  for (std::size_t i = 0; i < ms.size(); ++i)
    if (ms[i].name == name) return static_cast<int>(i);
  throw t.error(key, "no [[material]] named '" + name + "'");
}

void read_model_tables(const io::DeckTable& root, Model& model) {
  for (const io::DeckTable& t : root.tables("material"))
    model.materials.push_back(read_material(t));
  if (model.materials.empty())
    throw InputError("material", "the deck defines no [[material]] (balls and walls need one)");
  const io::DeckTable m = root.table("model");
  model.law = read_model_law(m);
  read_pair_laws(root, model);
  const double g = m.quantity_or("gravity", Dim::Acceleration, 9.81);
  // The magnitude of gravity, pointing down (-z, onto the floor); a negative value lifted the bed
  // off the floor against the open top.
  if (!(g >= 0.0 && g <= 1000.0))
    throw m.error(
        "gravity",
        fmt::format("must lie in [0, 1000] m/s2 (its magnitude, pointing down), got {:g}", g));
  model.gravity = {0.0, 0.0, -g};
  // Seed 5.3.2 compacts to a quasi-static equilibrium: PFC's default local damping 0.7.
  model.local_damping = m.number_or("local_damping", 0.7);
  if (!(model.local_damping >= 0.0 && model.local_damping < 1.0))
    throw m.error("local_damping", fmt::format("must be in [0, 1), got {:g}", model.local_damping));
  model.time_step_safety = m.number_or("time_step_safety", model.time_step_safety);
  if (!(model.time_step_safety > 0.0 && model.time_step_safety <= 1.0))
    throw m.error("time_step_safety",
                  fmt::format("must be in (0, 1], got {:g}", model.time_step_safety));
  model.time_step = m.optional_quantity("time_step", Dim::Time);
  if (model.time_step && !(*model.time_step > 0.0))
    throw m.error("time_step", fmt::format("must be positive, got {:g} s", *model.time_step));
  model.density_scaling = m.boolean_or("density_scaling", false);
  const std::string basis = m.string_or("density_scaling_from", "rayleigh_time");
  if (basis != "rayleigh_time" && basis != "contact_stiffness")
    throw m.error(
        "density_scaling_from",
        fmt::format("must be \"rayleigh_time\" or \"contact_stiffness\", got \"{}\"", basis));
  if (basis == "contact_stiffness" && !model.density_scaling)
    throw m.error("density_scaling_from", "needs density_scaling = true");
  model.contact_stiffness_scaling = basis == "contact_stiffness";
}

namespace {

void read_model(const io::DeckTable& root, PackDeck& d) {
  read_model_tables(root, d.model);
  const io::DeckTable b = root.table("box");
  d.box.size = vec3(b, "size", true);
  d.box.lid = b.boolean_or("lid", false);
  const int wall_material = material_index(b, "wall_material", d.model.materials);
  const math::Vec3 s = d.box.size;
  const auto wall = [&](const char* name, math::Vec3 point, math::Vec3 normal) {
    Wall w;
    w.name = name;
    w.point = point;
    w.normal = normal;
    w.material = wall_material;
    d.model.walls.push_back(w);
  };
  wall("floor", {0, 0, 0}, {0, 0, 1}); // index floor_wall
  wall("x_min", {0, 0, 0}, {1, 0, 0});
  wall("x_max", {s.x, 0, 0}, {-1, 0, 0});
  wall("y_min", {0, 0, 0}, {0, 1, 0});
  wall("y_max", {0, s.y, 0}, {0, -1, 0});
  if (d.box.lid) wall("lid", {0, 0, s.z}, {0, 0, -1});
  // A ball leaving the box by more than its size has escaped: the run stops there.
  d.model.domain_min = -0.25 * s;
  d.model.domain_max = 1.25 * s;
  d.model.domain_max.z = 2.0 * s.z;
}

void read_particles(const io::DeckTable& root, PackDeck& d) {
  d.clumps = read_clump_source(root, d.file, d.model);
  if (d.clumps && !root.has("particles")) return; // clumps only
  const io::DeckTable p = root.table("particles");
  d.ball_material = p.has("material") ? material_index(p, "material", d.model.materials) : 0;
  ParticleSource& src = d.particles;
  if (p.has("file")) {
    for (const char* k : {"sieves", "passing", "counts", "solid_volume"})
      if (p.has(k)) throw p.error(k, "not used with particles.file (generated particles only)");
    std::filesystem::path f = p.string("file");
    if (f.is_relative()) f = std::filesystem::path(d.file).parent_path() / f;
    src.file = f.lexically_normal().string();
    return;
  }
  const std::vector<double> sieves = p.quantities("sieves", Dim::Length);
  const std::vector<double> passing = p.numbers("passing");
  const double smallest = p.quantity("smallest_sieve", Dim::Length);
  const double scale = p.number_or("size_scale", 1.0);
  src.fractions = fractions_from_gradation(sieves, passing, smallest, scale);
  if (p.has("counts") == p.has("solid_volume"))
    throw p.error("counts", "give either counts (one per fraction) or solid_volume");
  if (p.has("counts")) {
    const std::vector<double> counts = p.numbers("counts");
    if (counts.size() != src.fractions.size())
      throw p.error("counts", fmt::format("{} counts for {} fractions (sieves down to {:g} mm)",
                                          counts.size(), src.fractions.size(), smallest * 1e3));
    for (std::size_t i = 0; i < counts.size(); ++i) {
      if (!(counts[i] >= 0.0) || counts[i] != std::floor(counts[i]))
        throw p.error("counts",
                      fmt::format("counts must be whole numbers >= 0, got {:g}", counts[i]));
      src.fractions[i].count = static_cast<long>(counts[i]);
    }
  } else {
    // The target volume is shared by the gradation's own percentages retained.
    const double total = volume_quantity(p, "solid_volume");
    double shares = 0.0;
    for (const SizeFraction& f : src.fractions)
      shares += f.share_percent;
    if (!(shares > 0.0)) throw p.error("passing", "no material is retained on these sieves");
    for (SizeFraction& f : src.fractions)
      f.solid_volume = total * f.share_percent / shares;
  }
  src.region = {{0, 0, 0}, d.box.size};
  if (p.has("region_min")) src.region.min = vec3(p, "region_min", false);
  if (p.has("region_max")) src.region.max = vec3(p, "region_max", false);
  for (int a = 0; a < 3; ++a)
    if (src.region.min[a] < 0.0 || src.region.max[a] > d.box.size[a])
      throw p.error(src.region.min[a] < 0.0 ? "region_min" : "region_max",
                    "the placement region must lie inside the box (box.size)");
  if (p.has("initial_solid_fraction")) {
    // Generated as dense as the bed will be, the balls fall millimetres, not the box height.
    const double phi = p.number("initial_solid_fraction");
    if (!(phi > 0.0 && phi <= max_random_fill))
      throw p.error(
          "initial_solid_fraction",
          fmt::format("must be in (0, {:g}] (random placement cannot fill more), got {:g}",
                      max_random_fill, phi));
    src.generation.solid_fraction = phi;
  }
  const std::int64_t seed = p.integer_or("seed", 1);
  if (seed < 0) throw p.error("seed", "must not be negative");
  src.generation.seed = static_cast<std::uint64_t>(seed);
  src.generation.max_attempts_per_ball = p.integer_or("max_attempts_per_ball", 20000);
  src.generation.material = d.ball_material;
}

void read_deposition(const io::DeckTable& root, PackDeck& d) {
  const auto t = root.optional_table("deposition");
  if (!t) return;
  DepositionSpec dep;
  dep.cycles = t->integer("cycles");
  if (dep.cycles < 1)
    throw t->error("cycles", fmt::format("must be at least 1, got {}", dep.cycles));
  dep.scaled_weight = t->boolean_or("scaled_weight", true);
  if (dep.scaled_weight && !d.model.density_scaling)
    throw t->error("scaled_weight", "needs model.density_scaling = true (without it the inertial "
                                    "mass is the true mass)");
  if (dep.scaled_weight && d.clumps)
    throw t->error("scaled_weight", "not available with [clumps] (clumps keep true weights)");
  dep.unload_cycles = t->integer_or("unload_cycles", 0);
  if (dep.unload_cycles < 0 || dep.unload_cycles > dep.cycles)
    throw t->error("unload_cycles", fmt::format("must be in [0, deposition.cycles = {}], got {}",
                                                dep.cycles, dep.unload_cycles));
  if (dep.unload_cycles > 0 && !dep.scaled_weight)
    throw t->error("unload_cycles", "unloads scaled weights; set scaled_weight = true");
  // Stages change on limit checks, so a restart from a checkpoint sees the same steps.
  for (const char* k : {"cycles", "unload_cycles"})
    if (t->integer_or(k, 0) % d.limits.check_interval != 0)
      throw t->error(
          k, fmt::format("must be a multiple of run.check_interval ({})", d.limits.check_interval));
  dep.local_damping = t->number_or("local_damping", d.model.local_damping);
  if (!(dep.local_damping >= 0.0 && dep.local_damping < 1.0))
    throw t->error("local_damping", fmt::format("must be in [0, 1), got {:g}", dep.local_damping));
  d.deposition = dep;
}

void read_run(const io::DeckTable& root, PackDeck& d) {
  const io::DeckTable r = root.table("run");
  d.limits.unbalanced_ratio = r.optional_quantity("unbalanced_ratio", Dim::Dimensionless);
  if (d.limits.unbalanced_ratio && !(*d.limits.unbalanced_ratio > 0.0))
    throw r.error("unbalanced_ratio", "must be positive");
  const std::string measure = r.string_or("unbalanced_measure", "max");
  if (measure == "max")
    d.limits.measure = UnbalancedMeasure::Max;
  else if (measure == "mean")
    d.limits.measure = UnbalancedMeasure::Mean;
  else
    throw r.error("unbalanced_measure", "'" + measure + "' is neither max nor mean");
  if (r.has("max_cycles")) {
    d.limits.max_cycles = r.integer("max_cycles");
    if (*d.limits.max_cycles < 0) throw r.error("max_cycles", "must not be negative");
  }
  d.limits.max_wall_seconds = r.optional_quantity("max_wall_time", Dim::Time);
  if (d.limits.max_wall_seconds && !(*d.limits.max_wall_seconds > 0.0))
    throw r.error("max_wall_time", "must be positive");
  if (!d.limits.max_cycles && !d.limits.max_wall_seconds)
    throw r.error("max_cycles", "give max_cycles or max_wall_time so the run ends");
  d.limits.check_interval = r.integer_or("check_interval", 100);
  if (d.limits.check_interval < 1) throw r.error("check_interval", "must be at least 1");
}

void read_measure(const io::DeckTable& root, PackDeck& d) {
  const auto m = root.optional_table("measure");
  if (!m) return;
  for (const io::DeckTable& s : m->tables("sphere")) {
    MeasurementSphere ms;
    ms.centre = vec3(s, "centre", false);
    ms.radius = s.quantity("radius", Dim::Length);
    check_measurement_radius(ms.radius, s.full_path("radius"));
    d.measure.spheres.push_back(ms);
  }
  const std::int64_t random_count = m->integer_or("random_count", 0);
  if (random_count < 0 || random_count > max_measurement_spheres)
    throw m->error("random_count", fmt::format("must lie in [0, {}], got {}",
                                               max_measurement_spheres, random_count));
  d.measure.random_count = static_cast<int>(random_count);
  if (d.measure.random_count > 0) {
    d.measure.random_radius = m->quantity("random_radius", Dim::Length);
    check_measurement_radius(d.measure.random_radius, m->full_path("random_radius"));
  }
  if (m->has("wall_margin")) {
    d.measure.random_margin = m->quantity("wall_margin", Dim::Length);
    if (!(d.measure.random_margin >= 0.0) || !std::isfinite(d.measure.random_margin))
      throw m->error("wall_margin", fmt::format("must be finite and not negative, got {:g} mm",
                                                d.measure.random_margin * 1e3));
  }
  const std::int64_t seed = m->integer_or("seed", 1);
  if (seed < 0) throw m->error("seed", fmt::format("must not be negative, got {}", seed));
  d.measure.random_seed = static_cast<std::uint64_t>(seed);
  if (m->has("ball_hiding")) d.measure.hide_below = m->quantities("ball_hiding", Dim::Length);
  for (const double size : d.measure.hide_below)
    if (!(size > 0.0))
      throw m->error("ball_hiding", fmt::format("sizes must be positive, got {:g} mm", size * 1e3));
}

void read_output(const io::DeckTable& root, PackDeck& d) {
  const auto o = root.optional_table("output");
  if (!o) return;
  d.output.directory = o->string_or("directory", "");
  d.output.snapshot_interval = o->integer_or("snapshot_interval", 0);
  d.output.checkpoint_interval = o->integer_or("checkpoint_interval", 0);
  for (const char* k : {"snapshot_interval", "checkpoint_interval"}) {
    const std::int64_t v = o->integer_or(k, 0);
    if (v < 0) throw o->error(k, "must not be negative");
    // Chunks end on limit checks, so a restart sees the same check cycles as the first run.
    if (v % d.limits.check_interval != 0)
      throw o->error(
          k, fmt::format("must be a multiple of run.check_interval ({})", d.limits.check_interval));
  }
}

} // namespace

double DepositionSpec::weight_scaling(long cycle) const {
  if (!scaled_weight || cycle >= cycles) return 0.0;
  const long left = cycles - cycle;
  return left >= unload_cycles ? 1.0
                               : static_cast<double>(left) / static_cast<double>(unload_cycles);
}

PackDeck parse_pack_deck(const std::string& text, const std::string& name) {
  const io::DeckTable root = io::parse_deck(text, name);
  PackDeck d = read_pack_deck(root);
  root.finish();
  return d;
}

PackDeck read_pack_deck(const io::DeckTable& root) {
  PackDeck d;
  d.file = root.source().file;
  d.text = root.source().text;
  d.title = root.string_or("title", "");
  read_model(root, d);
  read_particles(root, d);
  read_run(root, d);
  read_deposition(root, d);
  read_measure(root, d);
  read_output(root, d);
  return d;
}

PackDeck load_pack_deck(const std::string& path) {
  return parse_pack_deck(mix::read_text_file(path), path);
}

PackParticles make_pack_particles(const PackDeck& d) {
  PackParticles out;
  if (d.particles.file) {
    out.particles = read_particle_csv(*d.particles.file, d.ball_material);
    if (!out.particles.clumps.empty())
      throw InputError(*d.particles.file,
                       "its clump column makes its balls pebbles of clumps, whose poses a "
                       "particle file does not hold: start clumps from [clumps], or continue a "
                       "clump bed with --restart from its checkpoint");
    require_distinct_centres(out.particles, *d.particles.file);
  } else if (!d.particles.fractions.empty()) {
    out.generated =
        generate_balls(d.particles.fractions, d.particles.region, d.particles.generation);
    out.particles = out.generated->particles;
  }
  const math::Vec3 s = d.box.size;
  if (d.clumps) {
    const math::Vec3& hi = d.clumps->population.box_hi;
    if (hi.x > s.x || hi.y > s.y || hi.z > s.z)
      throw InputError("clumps.box", fmt::format("the placement region {:g} x {:g} x {:g} m must "
                                                 "fit in the box (box.size = {:g} x {:g} x {:g} m)",
                                                 hi.x, hi.y, hi.z, s.x, s.y, s.z));
    add_clump_population(*d.clumps, out.particles);
  }
  const ParticleSet& p = out.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const math::Vec3& x = p.position[i];
    // A settled bed presses into the walls by its contact overlaps (well below 1 % of a radius);
    // a ball reaching a tenth of its radius past a wall was never inside.
    const double r = 0.9 * p.radius[i];
    if (x.x - r < 0 || x.y - r < 0 || x.z - r < 0 || x.x + r > s.x || x.y + r > s.y ||
        x.z + r > s.z)
      throw InputError(d.particles.file ? "particles.file" : "particles",
                       fmt::format("ball {} at ({:g}, {:g}, {:g}) m with radius {:g} m is not "
                                   "enclosed by the box walls (box.size = {:g} x {:g} x {:g} m)",
                                   p.id[i], x.x, x.y, x.z, p.radius[i], s.x, s.y, s.z));
  }
  return out;
}

} // namespace mixdem::dem
