#include "host/lab/specimen_deck.hpp"

#include "host/dem/clump_deck.hpp"
#include "host/dem/pack_deck.hpp"
#include "math/error.hpp"
#include "mixdesign/text_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

namespace mixdem::lab {

namespace {

using Dim = math::units::Dimension;

void require_range(const io::DeckTable& t, const char* key, double v, double lo, double hi,
                   const char* unit) {
  if (!(v > lo && v < hi))
    throw t.error(key,
                  fmt::format("must lie in ({:g}, {:g}){}, got {:g}{}", lo, hi, unit, v, unit));
}

long positive_count(const io::DeckTable& t, const char* key, long fallback) {
  const std::int64_t v = t.integer_or(key, fallback);
  if (v <= 0 || v > 1'000'000'000)
    throw t.error(key, fmt::format("must be a positive cycle count, got {}", v));
  return static_cast<long>(v);
}

void read_gradation(const io::DeckTable& g, SpecimenSpec& s) {
  s.sieves = g.quantities("sieves", Dim::Length);
  const std::vector<double> passing = g.numbers("passing");
  if (s.sieves.size() < 2 || passing.size() != s.sieves.size())
    throw g.error("passing", fmt::format("needs one percentage per sieve ({} sieves, {} values; "
                                         "at least 2)",
                                         s.sieves.size(), passing.size()));
  s.passing.clear();
  for (std::size_t i = 0; i < passing.size(); ++i) {
    if (!(passing[i] >= 0.0 && passing[i] <= 100.0))
      throw g.error("passing", fmt::format("percentages lie in [0, 100], got {:g}", passing[i]));
    if (i > 0 && !(s.sieves[i] < s.sieves[i - 1] && passing[i] <= passing[i - 1]))
      throw g.error("sieves", "sieves must decrease and passing must not increase");
    s.passing.push_back(passing[i] / 100.0);
  }
  s.cutoff_sieve = g.quantity_or("cutoff", Dim::Length, 2.36e-3);
  bool found = false;
  for (std::size_t i = 0; i < s.sieves.size(); ++i)
    if (std::fabs(s.sieves[i] - s.cutoff_sieve) < 1e-9) {
      s.passing_cutoff = s.passing[i];
      found = true;
    }
  if (!found)
    throw g.error("cutoff", fmt::format("{:g} mm is not one of the sieves", s.cutoff_sieve * 1e3));
  if (!(s.passing_cutoff < s.passing.front()))
    throw g.error("passing", "no aggregate is retained above the cut-off sieve");
}

} // namespace

SpecimenDeck read_specimen_deck(const io::DeckTable& root, const std::string& file,
                                const std::string& text) {
  SpecimenDeck d;
  d.file = file;
  d.text = text;
  d.title = root.string_or("title", "");
  dem::read_model_tables(root, d.model);
  const io::DeckTable t = root.table("specimen");
  SpecimenSpec& s = d.specimen;
  s.diameter = t.quantity_or("diameter", Dim::Length, s.diameter);
  s.height = t.quantity_or("height", Dim::Length, s.height);
  require_range(t, "diameter", s.diameter, 0.0, 1.0, " m");
  require_range(t, "height", s.height, 0.0, 1.0, " m");
  s.sides = static_cast<int>(t.integer_or("sides", s.sides));
  if (s.sides < 8 || s.sides > 64)
    throw t.error("sides", fmt::format("must lie in [8, 64], got {}", s.sides));
  s.target_air_voids = t.quantity_or("target_air_voids", Dim::Dimensionless, s.target_air_voids);
  require_range(t, "target_air_voids", s.target_air_voids, 0.0, 0.3, "");
  s.air_voids_tolerance =
      t.quantity_or("air_voids_tolerance", Dim::Dimensionless, s.air_voids_tolerance);
  require_range(t, "air_voids_tolerance", s.air_voids_tolerance, 0.0, 0.05, "");
  s.effective_binder = t.quantity("effective_binder_volume", Dim::Dimensionless);
  require_range(t, "effective_binder_volume", s.effective_binder, 0.0, 0.3, "");
  const std::int64_t seed = t.integer_or("seed", 1);
  if (seed < 0) throw t.error("seed", fmt::format("must not be negative, got {}", seed));
  s.seed = static_cast<std::uint64_t>(seed);
  s.platen_material = dem::material_index(t, "platen_material", d.model.materials);
  s.side_material = dem::material_index(t, "side_material", d.model.materials);
  s.generation_solid_fraction =
      t.number_or("generation_solid_fraction", s.generation_solid_fraction);
  // Below 1 % the loose column is 40 times the specimen's height or more: a compaction that never
  // ends rather than a looser start.
  require_range(t, "generation_solid_fraction", s.generation_solid_fraction, 0.01, 0.4, "");
  s.compaction_cycles = positive_count(t, "compaction_cycles", s.compaction_cycles);
  s.settle_cycles = positive_count(t, "settle_cycles", s.settle_cycles);
  s.check_interval = positive_count(t, "check_interval", s.check_interval);
  s.max_compaction_stress =
      t.quantity_or("max_compaction_stress", Dim::Pressure, s.max_compaction_stress);
  require_range(t, "max_compaction_stress", s.max_compaction_stress, 0.0, 1e9, " Pa");
  read_gradation(t.table("gradation"), s);

  const io::DeckTable c = t.table("clumps");
  std::filesystem::path lib = c.string("library");
  if (lib.is_relative()) lib = std::filesystem::path(file).parent_path() / lib;
  s.library = lib.lexically_normal().string();
  s.aggregate_material = dem::material_index(c, "material", d.model.materials);
  s.group_proportions = shape::read_group_choice(c);
  s.templates = dem::load_clump_shapes(s.library, d.model);
  for (std::size_t g = 0; g < shape::ai_groups.size(); ++g) {
    bool has = false;
    for (const shape::LibraryTemplate& lt : s.templates)
      has = has || lt.group == static_cast<int>(g);
    if (s.group_proportions[g] > 0.0 && !has)
      throw c.error(c.has("group") ? "group" : "angularity",
                    fmt::format("the library {} has no template of AI group {}", s.library,
                                shape::ai_groups[g].name));
  }
  if (const auto o = root.optional_table("output"))
    d.output_directory = o->string_or("directory", "");
  return d;
}

SpecimenDeck load_specimen_deck(const std::string& path) {
  const std::string text = mix::read_text_file(path);
  const io::DeckTable root = io::parse_deck(text, path);
  SpecimenDeck d = read_specimen_deck(root, path, text);
  root.finish();
  return d;
}

std::vector<shape::SizeClass> clump_sizes(const SpecimenSpec& s, double coarse_volume) {
  // Mean clump volume at size d: the proportions' mix of each group's mean template volume,
  // scaled by (d / template sieve size)^3 as the population scales them.
  double unit_volume = 0.0; // m^3 per m^3 of size
  for (std::size_t g = 0; g < shape::ai_groups.size(); ++g) {
    double sum = 0.0;
    int n = 0;
    for (const shape::LibraryTemplate& lt : s.templates)
      if (lt.group == static_cast<int>(g)) {
        sum += lt.clump.volume / std::pow(lt.clump.sieve_size, 3);
        ++n;
      }
    if (n > 0) unit_volume += s.group_proportions[g] * sum / n;
  }
  std::vector<shape::SizeClass> sizes;
  const double coarse_share = 1.0 - s.passing_cutoff;
  for (std::size_t i = 0; i + 1 < s.sieves.size() && s.sieves[i + 1] >= s.cutoff_sieve - 1e-9;
       ++i) {
    const double share = (s.passing[i] - s.passing[i + 1]) / coarse_share;
    const double size = 0.5 * (s.sieves[i] + s.sieves[i + 1]);
    const long count = std::lround(share * coarse_volume / (unit_volume * size * size * size));
    if (count > 0) sizes.push_back({size, static_cast<int>(count)});
  }
  return sizes;
}

} // namespace mixdem::lab
