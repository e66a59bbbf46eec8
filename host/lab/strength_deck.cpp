#include "host/lab/strength_deck.hpp"

#include "host/contact/law_reader.hpp"
#include "host/dem/pack_deck.hpp"
#include "host/lab/emod_deck.hpp"
#include "host/lab/fahrenheit.hpp"
#include "host/lab/lab_temperature.hpp"
#include "math/error.hpp"
#include "mixdesign/text_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <variant>

namespace mixdem::lab {

namespace {

using Dim = math::units::Dimension;

MasticBond read_bond(const io::DeckTable& t) {
  MasticBond m;
  m.temperature_k = lab_temperature(t);
  const contact::ContactLawSpec spec = contact::read_contact_law(t);
  if (std::string(spec.info->name) != "burgers_softening")
    throw t.error("law", fmt::format("the mastic bond of the strength test is "
                                     "law = \"burgers_softening\", got \"{}\"",
                                     spec.info->name));
  m.bond = std::get<dem::BurgersSofteningLaw::Pair>(spec.params);
  m.bonding_gap = spec.bonding_gap;
  return m;
}

// `key` of `t` within [lo, hi], with its unit.
double bounded(const io::DeckTable& t, const char* key, Dim dim, double fallback, double lo,
               double hi, const char* unit) {
  const double v = t.quantity_or(key, dim, fallback);
  if (!(v >= lo && v <= hi))
    throw t.error(key, fmt::format("must lie in [{:g}, {:g}] {}, got {:g}", lo, hi, unit, v));
  return v;
}

} // namespace

void check_rate(double rate, const std::string& key) {
  if (!(rate > 0.0 && rate <= 1e4))
    throw InputError(key,
                     fmt::format("a platen speed must lie in (0, 10000] mm/min, got {:g}", rate));
}

StrengthSpec read_strength_spec(const io::DeckTable& root, const SpecimenDeck& specimen) {
  StrengthSpec s;
  const io::DeckTable t = root.table("strength");
  if (t.has("rates")) s.rates_mm_min = t.numbers("rates");
  if (s.rates_mm_min.empty()) throw t.error("rates", "give at least one platen speed (mm/min)");
  for (double r : s.rates_mm_min)
    check_rate(r, "strength.rates");
  s.stop_fraction =
      bounded(t, "stop_fraction", Dim::Dimensionless, s.stop_fraction, 0.05, 0.95, "");
  s.max_strain = bounded(t, "max_strain", Dim::Dimensionless, s.max_strain, 0.005, 0.5, "");
  s.sample_strain = bounded(t, "sample_strain", Dim::Dimensionless, s.sample_strain, 1e-6,
                            0.01 * s.max_strain, "");
  s.seating_stress = bounded(t, "seating_stress", Dim::Pressure, s.seating_stress, 1.0, 1e6, "Pa");
  s.time_scale = t.optional_number("time_scale");
  if (s.time_scale && !(*s.time_scale >= 1.0 && *s.time_scale <= 1e9))
    throw t.error("time_scale", fmt::format("must lie in [1, 1e9], got {:g}", *s.time_scale));
  // Quasi-static: GDR MiDi's inertial number, well below 1e-3 (the bar).
  s.inertial_number =
      bounded(t, "inertial_number", Dim::Dimensionless, s.inertial_number, 1e-7, 1e-3, "");
  s.reference_stress =
      bounded(t, "reference_stress", Dim::Pressure, s.reference_stress, 1e3, 1e9, "Pa");
  s.aggregate_modulus =
      bounded(t, "aggregate_modulus", Dim::Pressure, s.aggregate_modulus, 1e6, 1e12, "Pa");
  if (t.has("side_material"))
    s.side_material = dem::material_index(t, "side_material", specimen.model.materials);
  for (const io::DeckTable& m : t.tables("temperature")) {
    s.temperatures.push_back(read_bond(m));
    for (std::size_t k = 0; k + 1 < s.temperatures.size(); ++k)
      if (std::fabs(s.temperatures[k].temperature_k - s.temperatures.back().temperature_k) < 0.01)
        throw m.error("temperature", "a second [[strength.temperature]] at the same temperature");
  }
  if (s.temperatures.empty())
    throw t.error("temperature", "the deck has no [[strength.temperature]] (mastic bond)");
  return s;
}

StrengthDeck load_strength_deck(const std::string& path) {
  const std::string text = mix::read_text_file(path);
  const io::DeckTable root = io::parse_deck(text, path);
  StrengthDeck d;
  d.specimen = read_specimen_deck(root, path, text);
  d.strength = read_strength_spec(root, d.specimen);
  if (root.has("emod")) read_emod_spec(root, path, d.specimen); // checked, run by `emod`
  root.finish();
  return d;
}

const MasticBond& bond_at(const StrengthSpec& s, double temperature_k, const std::string& key) {
  std::string have;
  for (const MasticBond& m : s.temperatures) {
    if (std::fabs(m.temperature_k - temperature_k) < 0.01) return m;
    have += fmt::format("{}{:g}F", have.empty() ? "" : ", ", fahrenheit(m.temperature_k));
  }
  throw InputError(key, fmt::format("no mastic bond parameters at {:g}F (the deck has {})",
                                    fahrenheit(temperature_k), have));
}

} // namespace mixdem::lab
