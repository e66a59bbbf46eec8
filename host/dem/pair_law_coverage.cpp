#include "host/dem/pair_law_coverage.hpp"

#include "host/contact/law_registry.hpp"
#include "host/dem/contact_law_registry.hpp"
#include "math/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

namespace mixdem::dem {

namespace {

std::string material_label(const Model& model, int m) {
  const std::string& name = model.materials[m].name;
  return name.empty() ? fmt::format("{}", m) : fmt::format("{} '{}'", m, name);
}

void require_pair(const Model& model, int a, int b) {
  const PairLaw* pair = model.pair_law_between(a, b);
  const ContactLaw law = pair ? pair->law : model.law;
  if (contact::contact_laws().at(static_cast<std::size_t>(law)).from_materials) return;
  // LawParameters' alternative I + 1 is the Pair of law I (model.hpp).
  if (pair && pair->parameters.index() == static_cast<std::size_t>(law) + 1) return;
  const std::string field =
      pair ? fmt::format("pair_laws[{}]", pair - model.pair_laws.data()) : "model.law";
  throw InputError(field,
                   fmt::format("'{}' takes parameters of its own, and the pair of "
                               "materials {} and {} has {}",
                               law_name(law), material_label(model, a), material_label(model, b),
                               pair ? "a pair law without them" : "no pair law giving them"));
}

} // namespace

void require_pair_law_parameters(const Model& model, const std::vector<int>& ball_materials) {
  for (int a : ball_materials)
    for (int b : ball_materials)
      if (a <= b) require_pair(model, a, b);
  for (const Wall& w : model.walls)
    for (int b : ball_materials)
      require_pair(model, w.material, b);
}

} // namespace mixdem::dem
