#include "host/contact/law_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <memory>

namespace mixdem::contact {

namespace {

double read_value(const io::DeckTable& t, std::string_view law, const LawParameter& p,
                  bool& present) {
  present = true;
  switch (p.domain) {
  case Domain::flag:
    return t.boolean_or(p.key, p.fallback.value_or(0.0) != 0.0) ? 1.0 : 0.0;
  case Domain::after_break: {
    const std::string s = t.string_or(p.key, "frictional");
    if (s == "frictional") return dem::kAfterBreakFrictional;
    if (s == "none") return dem::kAfterBreakNone;
    throw t.error(p.key, fmt::format("'{}' is not frictional | none", s));
  }
  default:
    break;
  }
  const std::optional<double> v = t.optional_si_number(p.key, p.dim);
  if (!v) {
    if (p.fallback) return *p.fallback;
    present = false;
    if (p.optional) return 0.0;
    throw t.error(p.key, fmt::format("required by law = \"{}\" ({}, {})", law, p.meaning, p.unit));
  }
  const double x = *v;
  const bool ok = p.domain == Domain::positive       ? x > 0.0
                  : p.domain == Domain::non_negative ? x >= 0.0
                                                     : (x >= 0.0 && x < 0.5);
  if (!ok)
    throw t.error(p.key, fmt::format("{:g} {} is out of range: {} must be {}", x, p.unit, p.key,
                                     p.domain == Domain::positive       ? "> 0"
                                     : p.domain == Domain::non_negative ? ">= 0"
                                                                        : "in [0, 0.5)"));
  return x;
}

} // namespace

ContactLawSpec read_contact_law(const io::DeckTable& table) {
  const std::string name = table.string("law");
  ContactLawSpec spec;
  spec.info = find_contact_law(name);
  if (!spec.info)
    throw table.error(
        "law", fmt::format("unknown contact law '{}' (known: {})", name, contact_law_names()));
  ParameterValues values;
  for (const LawParameter& p : spec.info->parameters) {
    bool present = false;
    const double v = read_value(table, name, p, present);
    if (present) values[std::string(p.key)] = v;
  }
  spec.from_materials = spec.info->from_materials && !values.count("young_modulus");
  if (spec.from_materials)
    for (const LawParameter& p : spec.info->parameters)
      if (table.has(p.key) && p.key != "young_modulus")
        throw table.error(p.key, "give young_modulus too, or leave the law's parameters to the "
                                 "materials");
  const auto gap = values.find("bonding_gap");
  spec.bonding_gap = gap == values.end() ? 0.0 : gap->second;
  spec.params = spec.info->build(values, table);
  return spec;
}

ContactLawSpec read_contact_law(const toml::table& table, std::string_view path) {
  auto source = std::make_shared<io::DeckSource>();
  const io::DeckTable t(source, &table, std::string(path));
  ContactLawSpec spec = read_contact_law(t);
  t.finish();
  return spec;
}

double critical_stiffness(const ContactLawSpec& spec, double ra, double rb) {
  if (spec.from_materials) return 0.0;
  return std::visit(
      [&](const auto& pair) -> double {
        using Law = typename LawFor<std::decay_t<decltype(pair)>>::type;
        if constexpr (std::is_same_v<Law, dem::HertzMindlinLaw>) {
          return 0.0; // stiffens with the overlap: the Rayleigh time bounds its step
        } else if constexpr (std::is_same_v<Law, dem::LinearLaw>) {
          return Law::normal_stiffness(pair, ra, rb) + Law::shear_stiffness(pair, ra, rb);
        } else {
          return Law::critical_stiffness(pair, ra, rb);
        }
      },
      spec.params);
}

double max_stable_step(const ContactLawSpec& spec, double ra, double rb, double mass) {
  double step = std::numeric_limits<double>::infinity();
  if (const auto* burgers = std::get_if<dem::BurgersLaw::Pair>(&spec.params))
    step = dem::BurgersLaw::max_stable_step(*burgers, mass);
  if (const auto* b = std::get_if<dem::BurgersSofteningLaw::Pair>(&spec.params))
    step = dem::BurgersLaw::max_stable_step(dem::BurgersSofteningLaw::burgers(*b), mass);
  const double k = critical_stiffness(spec, ra, rb);
  if (mass > 0.0 && k > 0.0) step = std::fmin(step, 2.0 * std::sqrt(mass / k));
  return step;
}

} // namespace mixdem::contact
