#include "host/lab/emod_deck.hpp"

#include "host/contact/law_reader.hpp"
#include "host/dem/pack_deck.hpp"
#include "host/lab/strength_deck.hpp"
#include "math/error.hpp"
#include "mixdesign/text_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <variant>

namespace mixdem::lab {

namespace {

using Dim = math::units::Dimension;

MasticAtTemperature read_mastic(const io::DeckTable& t) {
  MasticAtTemperature m;
  m.temperature_k = t.quantity("temperature", Dim::Temperature);
  const contact::ContactLawSpec spec = contact::read_contact_law(t);
  if (std::string(spec.info->name) != "burgers")
    throw t.error("law", fmt::format("the mastic is a Burger's contact: law = \"burgers\", got "
                                     "\"{}\"",
                                     spec.info->name));
  m.burgers = std::get<dem::BurgersLaw::Pair>(spec.params);
  return m;
}

} // namespace

EmodDeck load_emod_deck(const std::string& path) {
  const std::string text = mix::read_text_file(path);
  const io::DeckTable root = io::parse_deck(text, path);
  EmodDeck d;
  d.specimen = read_specimen_deck(root, path, text);
  EmodSpec& e = d.emod;
  const io::DeckTable t = root.table("emod");
  if (t.has("frequencies")) e.frequencies_hz = t.quantities("frequencies", Dim::Frequency);
  for (double f : e.frequencies_hz)
    if (!(f > 0.0 && f <= 1000.0))
      throw t.error("frequencies", fmt::format("must lie in (0, 1000] Hz, got {:g} Hz", f));
  e.strain_amplitude = t.number_or("strain_amplitude", e.strain_amplitude);
  // The linear range of the AMPT test (AASHTO T 342: 50-150 microstrain).
  if (!(e.strain_amplitude >= 50e-6 && e.strain_amplitude <= 150e-6))
    throw t.error(
        "strain_amplitude",
        fmt::format("must lie in the linear range [50e-6, 150e-6], got {:g}", e.strain_amplitude));
  e.cycles = static_cast<int>(t.integer_or("cycles", e.cycles));
  e.analysed_cycles = static_cast<int>(t.integer_or("analysed_cycles", e.analysed_cycles));
  if (e.cycles < 2 || e.cycles > 1000)
    throw t.error("cycles", fmt::format("must lie in [2, 1000], got {}", e.cycles));
  if (e.analysed_cycles < 1 || e.analysed_cycles >= e.cycles)
    throw t.error("analysed_cycles", fmt::format("must lie in [1, cycles - 1] = [1, {}], got {}",
                                                 e.cycles - 1, e.analysed_cycles));
  e.samples_per_cycle = static_cast<int>(t.integer_or("samples_per_cycle", e.samples_per_cycle));
  if (e.samples_per_cycle < 16 || e.samples_per_cycle > 10000)
    throw t.error("samples_per_cycle",
                  fmt::format("must lie in [16, 10000], got {}", e.samples_per_cycle));
  e.seating_stress = t.quantity_or("seating_stress", Dim::Pressure, e.seating_stress);
  if (!(e.seating_stress > 0.0 && e.seating_stress < 1e6))
    throw t.error("seating_stress",
                  fmt::format("must lie in (0, 1) MPa, got {:g} Pa", e.seating_stress));
  e.quasi_static_margin = t.number_or("quasi_static_margin", e.quasi_static_margin);
  if (!(e.quasi_static_margin >= 5.0 && e.quasi_static_margin <= 1e4))
    throw t.error("quasi_static_margin",
                  fmt::format("must lie in [5, 1e4], got {:g}", e.quasi_static_margin));
  e.time_scale = t.optional_number("time_scale");
  if (e.time_scale && !(*e.time_scale >= 1.0 && *e.time_scale <= 1e9))
    throw t.error("time_scale", fmt::format("must lie in [1, 1e9], got {:g}", *e.time_scale));
  e.aggregate_modulus = t.quantity_or("aggregate_modulus", Dim::Pressure, e.aggregate_modulus);
  if (!(e.aggregate_modulus > 0.0 && e.aggregate_modulus <= 1e12))
    throw t.error("aggregate_modulus",
                  fmt::format("must lie in (0, 1000] GPa, got {:g} Pa", e.aggregate_modulus));
  if (t.has("side_material"))
    e.side_material = dem::material_index(t, "side_material", d.specimen.model.materials);
  for (const io::DeckTable& m : t.tables("temperature")) {
    e.temperatures.push_back(read_mastic(m));
    for (std::size_t k = 0; k + 1 < e.temperatures.size(); ++k)
      if (std::fabs(e.temperatures[k].temperature_k - e.temperatures.back().temperature_k) < 0.01)
        throw m.error("temperature", "a second [[emod.temperature]] at the same temperature");
  }
  if (e.temperatures.empty())
    throw t.error("temperature", "the deck has no [[emod.temperature]] (mastic parameters)");
  e.output_directory = d.specimen.output_directory;
  root.finish();
  return d;
}

SpecimenDeck load_any_specimen_deck(const std::string& path) {
  const io::DeckTable root = io::parse_deck(mix::read_text_file(path), path);
  if (root.has("strength")) return load_strength_deck(path).specimen;
  return root.has("emod") ? load_emod_deck(path).specimen : load_specimen_deck(path);
}

const MasticAtTemperature& mastic_at(const EmodSpec& e, double temperature_k,
                                     const std::string& key) {
  std::string have;
  for (const MasticAtTemperature& m : e.temperatures) {
    if (std::fabs(m.temperature_k - temperature_k) < 0.01) return m;
    have += fmt::format("{}{:g}F", have.empty() ? "" : ", ",
                        math::units::c_to_f(m.temperature_k - 273.15));
  }
  throw InputError(key, fmt::format("no calibrated mastic parameters at {:g}F (the deck has {})",
                                    math::units::c_to_f(temperature_k - 273.15), have));
}

} // namespace mixdem::lab
