#include "host/dem/clump_deck.hpp"

#include "host/dem/sphere_geometry.hpp"
#include "host/shape/library.hpp"
#include "math/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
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
  if (t->has("study_seeds")) {
    if (!s.each_group) throw t->error("study_seeds", "repeats an each_group study: set each_group");
    const std::vector<double> seeds = t->numbers("study_seeds");
    if (seeds.empty()) throw t->error("study_seeds", "lists no seeds");
    for (const double v : seeds) {
      if (!(v >= 0.0 && v < 9.0e15 && v == std::floor(v)))
        throw t->error("study_seeds", fmt::format("seeds are whole numbers >= 0, got {:g}", v));
      if (std::find(s.study_seeds.begin(), s.study_seeds.end(), v) != s.study_seeds.end())
        throw t->error("study_seeds", fmt::format("seed {:g} is listed twice", v));
      s.study_seeds.push_back(static_cast<std::uint64_t>(v));
    }
  }
  s.population = shape::read_population_spec(*t);
  s.templates = load_clump_shapes(s.library, model);
  return s;
}

std::vector<shape::LibraryTemplate> load_clump_shapes(const std::string& library, Model& model) {
  std::vector<shape::LibraryTemplate> templates = shape::read_library(library);
  if (templates.empty()) throw InputError(library, "the library lists no templates");
  for (const shape::LibraryTemplate& lt : templates) {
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
  return templates;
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

double lattice_porosity(const ParticleSet& p, const math::Vec3& lo, const math::Vec3& hi, int n) {
  // Hash grid with cells of the largest diameter: each point checks its 27 neighbour cells.
  double r_max = 0.0;
  for (double r : p.radius)
    r_max = std::max(r_max, r);
  const double cell = 2.0 * r_max;
  int dims[3];
  for (int k = 0; k < 3; ++k)
    dims[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo[k]) / cell)));
  const auto cell_of = [&](double x, int k) {
    return std::clamp(static_cast<int>(std::floor((x - lo[k]) / cell)), 0, dims[k] - 1);
  };
  std::vector<std::vector<std::size_t>> grid(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const math::Vec3& x = p.position[i];
    bool near = true;
    for (int k = 0; k < 3; ++k)
      near = near && x[k] + p.radius[i] >= lo[k] && x[k] - p.radius[i] <= hi[k];
    if (near)
      grid[(cell_of(x.z, 2) * dims[1] + cell_of(x.y, 1)) * dims[0] + cell_of(x.x, 0)].push_back(i);
  }
  long empty = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) {
        const math::Vec3 q{lo.x + (a + 0.5) * (hi.x - lo.x) / n,
                           lo.y + (b + 0.5) * (hi.y - lo.y) / n,
                           lo.z + (c + 0.5) * (hi.z - lo.z) / n};
        const int cx = cell_of(q.x, 0), cy = cell_of(q.y, 1), cz = cell_of(q.z, 2);
        bool covered = false;
        for (int z = std::max(0, cz - 1); z <= std::min(dims[2] - 1, cz + 1) && !covered; ++z)
          for (int y = std::max(0, cy - 1); y <= std::min(dims[1] - 1, cy + 1) && !covered; ++y)
            for (int x = std::max(0, cx - 1); x <= std::min(dims[0] - 1, cx + 1) && !covered; ++x)
              for (std::size_t i : grid[(z * dims[1] + y) * dims[0] + x])
                if (math::norm2(q - p.position[i]) < p.radius[i] * p.radius[i]) {
                  covered = true;
                  break;
                }
        if (!covered) ++empty;
      }
  return static_cast<double>(empty) / (static_cast<double>(n) * n * n);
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
