#include "host/shape/population.hpp"

#include "math/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <unordered_map>

namespace mixdem::shape {

std::array<double, ai_groups.size()> read_group_proportions(const io::DeckTable& table) {
  std::array<double, ai_groups.size()> p{};
  double sum = 0.0;
  for (const std::string& key : table.keys()) {
    int g = -1;
    for (std::size_t k = 0; k < ai_groups.size(); ++k)
      if (key == ai_groups[k].name) g = static_cast<int>(k);
    if (g < 0)
      throw table.error(key, "unknown AI group; use 375-450, 450-525, 525-600, 600-675, >675");
    p[g] = table.number(key);
    if (!(p[g] >= 0.0 && p[g] <= 1.0)) throw table.error(key, "a proportion must lie in [0, 1]");
    sum += p[g];
  }
  if (std::abs(sum - 1.0) > 1e-6)
    throw InputError(table.path(), fmt::format("AI group proportions sum to {:.6g}; they must sum "
                                               "to 1 ({})",
                                               sum, table.source().file));
  return p;
}

std::array<double, ai_groups.size()> read_group_choice(const io::DeckTable& t) {
  if (t.has("group") == t.has("angularity"))
    throw t.error("angularity", "give either an angularity table (proportion per AI group) or "
                                "group = \"...\" (every clump from one group)");
  if (!t.has("group")) return read_group_proportions(t.table("angularity"));
  const std::string name = t.string("group");
  const auto g = std::find_if(ai_groups.begin(), ai_groups.end(),
                              [&](const AiGroup& a) { return name == a.name; });
  if (g == ai_groups.end())
    throw t.error("group",
                  "unknown AI group '" + name + "'; use 375-450, 450-525, 525-600, 600-675, >675");
  std::array<double, ai_groups.size()> p{};
  p[static_cast<std::size_t>(g - ai_groups.begin())] = 1.0;
  return p;
}

PopulationSpec read_population_spec(const io::DeckTable& t) {
  using Dim = math::units::Dimension;
  PopulationSpec s;
  const std::int64_t seed = t.integer_or("seed", 1);
  if (seed < 0) throw t.error("seed", "must not be negative, got " + std::to_string(seed));
  s.seed = static_cast<std::uint64_t>(seed);
  const std::vector<double> box = t.quantities("box", Dim::Length);
  if (box.size() != 3 || !(box[0] > 0 && box[1] > 0 && box[2] > 0))
    throw t.error("box", "expected three positive lengths");
  s.box_hi = {box[0], box[1], box[2]};
  std::int64_t total = 0;
  for (const io::DeckTable& c : t.tables("size")) {
    const std::int64_t count = c.integer("count");
    if (count < 0) throw c.error("count", "must not be negative, got " + std::to_string(count));
    total += std::min<std::int64_t>(count, max_population_clumps + 1);
    if (total > max_population_clumps)
      throw c.error("count", "the population would hold more than " +
                                 std::to_string(max_population_clumps) + " clumps");
    SizeClass sc{c.quantity("size", Dim::Length), static_cast<int>(count)};
    if (!(sc.size > 0.0)) throw c.error("size", "must be positive");
    s.sizes.push_back(sc);
  }
  if (s.sizes.empty())
    throw t.error("size", "the gradation needs at least one [[population.size]]");
  s.group_proportions = read_group_choice(t);
  s.max_attempts = static_cast<int>(t.integer_or("max_attempts", s.max_attempts));
  return s;
}

namespace {

// Shoemake's uniform random unit quaternion.
math::Quat random_orientation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double u1 = u(rng), u2 = u(rng), u3 = u(rng);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1), two_pi = 6.283185307179586;
  return {b * std::cos(two_pi * u3), a * std::sin(two_pi * u2), a * std::cos(two_pi * u2),
          b * std::sin(two_pi * u3)};
}

// Largest-remainder apportionment of n items to proportions p.
std::vector<int> apportion(int n, const std::array<double, ai_groups.size()>& p) {
  std::vector<int> counts(p.size());
  std::vector<std::pair<double, std::size_t>> remainder;
  int given = 0;
  for (std::size_t g = 0; g < p.size(); ++g) {
    const double exact = n * p[g];
    counts[g] = static_cast<int>(std::floor(exact));
    given += counts[g];
    remainder.emplace_back(exact - counts[g], g);
  }
  std::stable_sort(remainder.begin(), remainder.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (int k = 0; given < n; ++k, ++given)
    ++counts[remainder[k].second];
  return counts;
}

struct CellList {
  double cell;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  static std::int64_t key(long i, long j, long k) {
    return (i & 0x1FFFFF) | ((j & 0x1FFFFF) << 21) | ((k & 0x1FFFFF) << 42);
  }
  long coord(double x) const { return static_cast<long>(std::floor(x / cell)) + (1L << 19); }
};

} // namespace

Population generate_population(const PopulationSpec& spec,
                               const std::vector<LibraryTemplate>& library) {
  std::array<std::vector<std::size_t>, ai_groups.size()> by_group;
  for (std::size_t t = 0; t < library.size(); ++t)
    by_group[library[t].group].push_back(t);
  for (std::size_t g = 0; g < ai_groups.size(); ++g)
    if (spec.group_proportions[g] > 0.0 && by_group[g].empty())
      throw InputError(std::string("angularity.") + ai_groups[g].name,
                       "the library has no template in this AI group");
  std::vector<SizeClass> sizes = spec.sizes;
  std::stable_sort(sizes.begin(), sizes.end(),
                   [](const SizeClass& a, const SizeClass& b) { return a.size > b.size; });
  int total = 0;
  for (const SizeClass& s : sizes)
    total += s.count;
  std::mt19937_64 rng(spec.seed);
  const std::vector<int> counts = apportion(total, spec.group_proportions);
  std::vector<int> groups;
  for (std::size_t g = 0; g < counts.size(); ++g)
    groups.insert(groups.end(), counts[g], static_cast<int>(g));
  std::shuffle(groups.begin(), groups.end(), rng);

  // Cell size: the largest scaled pebble diameter, so overlaps are found among 27 cells.
  double largest = 0.0;
  for (const LibraryTemplate& t : library)
    for (const Pebble& p : t.clump.clump.pebbles)
      largest = std::max(largest, 2.0 * p.radius / t.clump.sieve_size);
  CellList grid{largest * sizes.front().size, {}};

  Population pop;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t next = 0;
  for (const SizeClass& sc : sizes)
    for (int n = 0; n < sc.count; ++n, ++next) {
      ClumpInstance c;
      c.group = groups[next];
      const auto& choices = by_group[c.group];
      c.template_index =
          choices[std::min(choices.size() - 1, static_cast<std::size_t>(u(rng) * choices.size()))];
      const TemplateFile& t = library[c.template_index].clump;
      c.scale = sc.size / t.sieve_size;
      double reach = 0.0;
      for (const Pebble& p : t.clump.pebbles)
        reach = std::max(reach, c.scale * (math::norm(p.centre) + p.radius));
      math::Vec3 lo = spec.box_lo + math::Vec3{reach, reach, reach};
      math::Vec3 hi = spec.box_hi - math::Vec3{reach, reach, reach};
      if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z)
        throw InputError("population.box",
                         fmt::format("a {:.3g} mm clump does not fit in the box", sc.size * 1e3));
      bool placed = false;
      std::vector<Pebble> world;
      for (int attempt = 0; attempt < spec.max_attempts && !placed; ++attempt) {
        c.position = {lo.x + u(rng) * (hi.x - lo.x), lo.y + u(rng) * (hi.y - lo.y),
                      lo.z + u(rng) * (hi.z - lo.z)};
        c.orientation = random_orientation(rng);
        world.clear();
        for (const Pebble& p : t.clump.pebbles)
          world.push_back(
              {c.position + c.scale * math::rotate(c.orientation, p.centre), c.scale * p.radius});
        placed = true;
        for (const Pebble& p : world) {
          const long i = grid.coord(p.centre.x), j = grid.coord(p.centre.y),
                     k = grid.coord(p.centre.z);
          for (long a = i - 1; a <= i + 1 && placed; ++a)
            for (long b = j - 1; b <= j + 1 && placed; ++b)
              for (long d = k - 1; d <= k + 1 && placed; ++d) {
                auto it = grid.cells.find(CellList::key(a, b, d));
                if (it == grid.cells.end()) continue;
                for (std::size_t q : it->second) {
                  const double reach2 = p.radius + pop.pebbles[q].radius;
                  if (math::norm2(p.centre - pop.pebbles[q].centre) < reach2 * reach2) {
                    placed = false;
                    break;
                  }
                }
              }
          if (!placed) break;
        }
      }
      if (!placed)
        throw InputError("population",
                         fmt::format("clump {} ({:.3g} mm) found no overlap-free place "
                                     "after {} attempts; use a larger box or fewer "
                                     "clumps",
                                     next + 1, sc.size * 1e3, spec.max_attempts));
      for (const Pebble& p : world) {
        grid.cells[CellList::key(grid.coord(p.centre.x), grid.coord(p.centre.y),
                                 grid.coord(p.centre.z))]
            .push_back(pop.pebbles.size());
        pop.pebbles.push_back(p);
        pop.owner.push_back(pop.clumps.size());
      }
      pop.clumps.push_back(c);
    }
  return pop;
}

std::string clumps_csv(const Population& p, const std::vector<LibraryTemplate>& library) {
  std::string s = "id,template,group,x_m,y_m,z_m,qw,qx,qy,qz,scale\n";
  for (std::size_t i = 0; i < p.clumps.size(); ++i) {
    const ClumpInstance& c = p.clumps[i];
    s += fmt::format("{},{},{},{:.9g},{:.9g},{:.9g},{:.12g},{:.12g},{:.12g},{:.12g},{:.9g}\n", i,
                     library[c.template_index].id, ai_groups[c.group].name, c.position.x,
                     c.position.y, c.position.z, c.orientation.w, c.orientation.x, c.orientation.y,
                     c.orientation.z, c.scale);
  }
  return s;
}

std::string pebbles_csv(const Population& p) {
  std::string s = "clump,x_m,y_m,z_m,radius_m\n";
  for (std::size_t i = 0; i < p.pebbles.size(); ++i)
    s += fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g}\n", p.owner[i], p.pebbles[i].centre.x,
                     p.pebbles[i].centre.y, p.pebbles[i].centre.z, p.pebbles[i].radius);
  return s;
}

} // namespace mixdem::shape
