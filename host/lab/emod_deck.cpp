#include "host/lab/emod_deck.hpp"

#include "host/contact/law_reader.hpp"
#include "host/dem/pack_deck.hpp"
#include "host/lab/lab_temperature.hpp"
#include "host/lab/strength_deck.hpp"
#include "math/error.hpp"
#include "mixdesign/text_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>
#include <variant>

namespace mixdem::lab {

namespace {

using Dim = math::units::Dimension;

std::string beside_deck(const std::string& deck_file, const std::string& path) {
  std::filesystem::path p = path;
  if (p.is_relative()) p = std::filesystem::path(deck_file).parent_path() / p;
  return p.lexically_normal().string();
}

MasticAtTemperature read_mastic(const io::DeckTable& t) {
  MasticAtTemperature m;
  m.temperature_k = lab_temperature(t);
  const contact::ContactLawSpec spec = contact::read_contact_law(t);
  if (std::string(spec.info->name) != "burgers")
    throw t.error("law", fmt::format("the mastic is a Burger's contact: law = \"burgers\", got "
                                     "\"{}\"",
                                     spec.info->name));
  m.burgers = std::get<dem::BurgersLaw::Pair>(spec.params);
  return m;
}

} // namespace

EmodSpec read_emod_spec(const io::DeckTable& root, const std::string& path,
                        const SpecimenDeck& specimen) {
  EmodSpec e;
  const io::DeckTable t = root.table("emod");
  if (t.has("frequencies")) e.frequencies_hz = t.quantities("frequencies", Dim::Frequency);
  if (e.frequencies_hz.empty())
    throw t.error("frequencies", "give at least one frequency, e.g. [\"10 Hz\"]");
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
  const std::string counts = t.string_or("cycle_counts", "seed");
  if (counts != "seed" && counts != "aashto_t342")
    throw t.error("cycle_counts", fmt::format("'{}' is not seed | aashto_t342", counts));
  e.aashto_cycles = counts == "aashto_t342";
  if (e.aashto_cycles)
    for (double f : e.frequencies_hz)
      cycles_at(e, f); // refused here, before anything runs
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
  e.time_step_safety = t.optional_number("time_step_safety");
  if (e.time_step_safety && !(*e.time_step_safety > 0.0 && *e.time_step_safety <= 1.0))
    throw t.error("time_step_safety",
                  fmt::format("must lie in (0, 1], got {:g}", *e.time_step_safety));
  e.aggregate_modulus = t.quantity_or("aggregate_modulus", Dim::Pressure, e.aggregate_modulus);
  if (!(e.aggregate_modulus > 0.0 && e.aggregate_modulus <= 1e12))
    throw t.error("aggregate_modulus",
                  fmt::format("must lie in (0, 1000] GPa, got {:g} Pa", e.aggregate_modulus));
  if (t.has("side_material"))
    e.side_material = dem::material_index(t, "side_material", specimen.model.materials);
  for (const io::DeckTable& m : t.tables("temperature")) {
    e.temperatures.push_back(read_mastic(m));
    for (std::size_t k = 0; k + 1 < e.temperatures.size(); ++k)
      if (std::fabs(e.temperatures[k].temperature_k - e.temperatures.back().temperature_k) < 0.01)
        throw m.error("temperature", "a second [[emod.temperature]] at the same temperature");
  }
  // [emod] parameters: a file of [[emod.temperature]] tables (`mixdem emod calibrate` writes
  // one) replacing the deck's at the same temperature and adding the others.
  if (t.has("parameters")) {
    const std::string file = beside_deck(path, t.string("parameters"));
    if (!std::filesystem::is_regular_file(file))
      throw t.error("parameters", fmt::format("cannot read '{}'", file));
    e.parameters_file = file;
    const io::DeckTable other = io::parse_deck(mix::read_text_file(file), file);
    for (const io::DeckTable& m : other.table("emod").tables("temperature")) {
      const MasticAtTemperature read = read_mastic(m);
      const auto same = std::find_if(e.temperatures.begin(), e.temperatures.end(), [&](auto& x) {
        return std::fabs(x.temperature_k - read.temperature_k) < 0.01;
      });
      if (same == e.temperatures.end())
        e.temperatures.push_back(read);
      else
        *same = read;
    }
    other.finish();
  }
  if (t.has("calibration_data"))
    e.calibration_data = beside_deck(path, t.string("calibration_data"));
  if (e.temperatures.empty())
    throw t.error("temperature", "the deck has no [[emod.temperature]] (mastic parameters)");
  return e;
}

EmodDeck load_emod_deck(const std::string& path) {
  const std::string text = mix::read_text_file(path);
  const io::DeckTable root = io::parse_deck(text, path);
  EmodDeck d;
  d.specimen = read_specimen_deck(root, path, text);
  d.emod = read_emod_spec(root, path, d.specimen);
  d.emod.output_directory = d.specimen.output_directory;
  if (root.has("strength")) read_strength_spec(root, d.specimen); // checked, run by `strength`
  root.finish();
  return d;
}

SpecimenDeck load_any_specimen_deck(const std::string& path) {
  const io::DeckTable root = io::parse_deck(mix::read_text_file(path), path);
  if (root.has("strength")) return load_strength_deck(path).specimen;
  return root.has("emod") ? load_emod_deck(path).specimen : load_specimen_deck(path);
}

CycleCount cycles_at(const EmodSpec& e, double frequency_hz) {
  if (!e.aashto_cycles) return {e.cycles, e.analysed_cycles};
  // AASHTO T 342 (Table 2 of the 2011 edition): cycles per frequency of the test sequence.
  static const std::pair<double, int> t342[] = {{25.0, 200}, {10.0, 200}, {5.0, 100},
                                                {1.0, 20},   {0.5, 15},   {0.1, 15}};
  for (const auto& [f, n] : t342)
    if (std::fabs(frequency_hz - f) <= 1e-9 * f) return {n, 5};
  throw InputError("emod.cycle_counts",
                   fmt::format("aashto_t342 has cycle counts for 25, 10, 5, 1, 0.5 and 0.1 Hz "
                               "only, not {:g} Hz",
                               frequency_hz));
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
