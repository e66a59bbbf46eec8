#include "host/dem/clump_deck.hpp"

#include "host/dem/sphere_geometry.hpp"
#include "host/shape/library.hpp"
#include "math/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <unordered_map>
#include <utility>

namespace mixdem::dem {

std::optional<ClumpSource> read_clump_source(const io::DeckTable& root,
                                             const std::string& deck_file, Model& model) {
  const auto t = root.optional_table("clumps");
  if (!t) return std::nullopt;
  ClumpSource s;
  std::filesystem::path lib = t->string("library");
  if (lib.is_relative()) lib = std::filesystem::path(deck_file).parent_path() / lib;
  s.library = lib.lexically_normal().string();
  const std::string material = t->string_or("material", model.materials.front().name);
  const auto m = std::find_if(model.materials.begin(), model.materials.end(),
                              [&](const Material& x) { return x.name == material; });
  if (m == model.materials.end())
    throw t->error("material", "no [[material]] named '" + material + "'");
  s.material = static_cast<int>(m - model.materials.begin());
  s.each_group = t->boolean_or("each_group", false);
  s.population = shape::read_population_spec(*t);
  s.templates = shape::read_library(s.library);
  if (s.templates.empty()) throw InputError(s.library, "the library lists no templates");
  for (const shape::LibraryTemplate& lt : s.templates) {
    ClumpShape shape;
    shape.name = lt.id;
    for (const shape::Pebble& p : lt.clump.clump.pebbles) {
      shape.pebble_centre.push_back(p.centre);
      shape.pebble_radius.push_back(p.radius);
    }
    shape.volume = lt.clump.volume;
    shape.principal_inertia_per_density = lt.clump.principal_inertia_per_density;
    model.clump_shapes.push_back(shape);
  }
  return s;
}

void add_clump_population(const ClumpSource& source, ParticleSet& particles) {
  const shape::Population pop = shape::generate_population(source.population, source.templates);
  std::int64_t id = 0;
  for (std::int64_t i : particles.id)
    id = std::max(id, i);
  for (const shape::ClumpInstance& c : pop.clumps) {
    ClumpBody b;
    b.id = ++id;
    b.shape = static_cast<int>(c.template_index);
    b.position = c.position;
    b.orientation = c.orientation;
    b.scale = c.scale;
    b.material = source.material;
    particles.clumps.push_back(b);
  }
}

namespace {

bool is_pebble(const ParticleSet& p, std::size_t i) {
  return !p.clump.empty() && p.clump[i] >= 0;
}

} // namespace

double solid_volume(const Model& model, const ParticleSet& p) {
  double v = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!is_pebble(p, i)) v += sphere_volume(p.radius[i]);
  for (const ClumpBody& c : p.clumps)
    v += model.clump_shapes.at(c.shape).volume * c.scale * c.scale * c.scale;
  return v;
}

double total_mass(const Model& model, const ParticleSet& p) {
  double m = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!is_pebble(p, i))
      m += model.materials.at(p.material[i]).density * sphere_volume(p.radius[i]);
  for (const ClumpBody& c : p.clumps)
    m += model.materials.at(c.material).density * model.clump_shapes.at(c.shape).volume * c.scale *
         c.scale * c.scale;
  return m;
}

double body_coordination_number(const ParticleSet& p, const std::vector<ContactRecord>& contacts) {
  // Body key: a free ball's user id, or -1 - clump index for a pebble (user ids of balls are
  // not negative in decks; walls are excluded).
  std::unordered_map<std::int64_t, std::int64_t> body_of;
  std::size_t bodies = p.clumps.size();
  for (std::size_t i = 0; i < p.size(); ++i) {
    body_of[p.id[i]] = is_pebble(p, i) ? -1 - static_cast<std::int64_t>(p.clump[i]) : p.id[i];
    if (!is_pebble(p, i)) ++bodies;
  }
  std::set<std::pair<std::int64_t, std::int64_t>> pairs;
  for (const ContactRecord& c : contacts) {
    if (c.id_b < 0) continue; // wall
    const auto a = body_of.find(c.id_a), b = body_of.find(c.id_b);
    if (a == body_of.end() || b == body_of.end() || a->second == b->second) continue;
    pairs.insert(std::minmax(a->second, b->second));
  }
  return bodies > 0 ? 2.0 * static_cast<double>(pairs.size()) / static_cast<double>(bodies) : 0.0;
}

} // namespace mixdem::dem
