#include "host/cli/rut_deck.hpp"

#include "host/cli/rut_fabric_snapshot.hpp"
#include "host/constitutive/fabric.hpp"
#include "math/units.hpp"

#include <fmt/format.h>

#include <cmath>

namespace mixdem::cli {
namespace {
using math::units::Dimension;
using namespace constitutive;

ModelParameters read_model(const io::DeckTable& root) {
  ModelParameters p;
  const io::DeckTable e = root.table("elastic");
  p.elastic.poisson = e.number("poisson");
  p.elastic.modulus_number = e.number("modulus_number");
  p.elastic.lambda = e.number("lambda");
  p.elastic.atmospheric_pa =
      e.quantity_or("atmospheric_pressure", Dimension::Pressure, p.elastic.atmospheric_pa);
  const io::DeckTable s = root.table("surface");
  p.surface.cohesion_pa = s.quantity("cohesion", Dimension::Pressure);
  p.surface.friction_rad = s.number("friction_angle_rad");
  const io::DeckTable a = root.table("anisotropy");
  const int sources = int(a.has("angles_deg")) + int(a.has("delta")) + int(a.has("snapshot"));
  if (sources != 1)
    throw a.error("delta", "give exactly one of delta (Curray's vector magnitude, eq. 10.32), "
                           "angles_deg (particle inclinations to the horizontal) or snapshot (a "
                           "DEM snapshot whose clump orientations give them)");
  for (const char* key : {"axis", "section"})
    if (a.has(key) && !a.has("snapshot"))
      throw a.error(key, "applies only to snapshot (which clump axis, on which vertical section)");
  if (a.has("delta")) {
    p.anisotropy.delta = a.number("delta");
  } else if (a.has("snapshot")) {
    p.anisotropy.delta = vector_magnitude(snapshot_inclinations(a));
  } else {
    std::vector<double> rad;
    for (double d : a.numbers("angles_deg"))
      rad.push_back(d * std::acos(-1.0) / 180.0);
    p.anisotropy.delta = vector_magnitude(rad);
  }
  p.anisotropy.xi = a.number("xi");
  p.anisotropy.mu = a.number("mu");
  p.anisotropy.zeta = a.number("zeta");
  p.anisotropy.in_loading_surface = a.boolean_or("in_loading_surface", false);
  const io::DeckTable v = root.table("viscoplastic");
  p.viscoplastic = {v.number("eta"), v.number("m"), v.number("x"), v.number("l"),
                    v.number("alpha")};
  const io::DeckTable d = root.table("damage");
  p.damage = {d.number("d11"), d.number("d12"), d.number("d13"),
              d.number("d21"), d.number("d22"), d.number("d23")};
  p.damage.w1_axis = damage_axis_from_name(d.string_or("w1_axis", "loading"));
  validate(p);
  return p;
}

} // namespace

double parse_rate(const std::string& text, const std::string& key) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos)
    throw InputError(key, fmt::format("'{}' is not a rate such as '50 mm/min'", text));
  const double length = math::units::parse_quantity(text.substr(0, slash), Dimension::Length, key);
  const double time =
      math::units::parse_quantity("1 " + text.substr(slash + 1), Dimension::Time, key);
  if (!(length > 0)) throw InputError(key, fmt::format("'{}' must be positive", text));
  return length / time;
}

RutDeck read_rut_deck(const io::DeckTable& root) {
  RutDeck d;
  if (auto m = root.optional_table("material")) d.name = m->string_or("name", "");
  d.parameters = read_model(root);
  const io::DeckTable t = root.table("test");
  LabTest& test = d.test;
  test.kind = test_kind_from_name(t.string("kind"));
  d.temperature_c = t.quantity("temperature", Dimension::Temperature) - 273.15;
  const io::DeckTable sp = root.table("specimen");
  const bool idt = test.kind == TestKind::idt;
  if (idt) {
    d.diameter_m = sp.quantity("diameter", Dimension::Length);
    d.thickness_m = sp.quantity("thickness", Dimension::Length);
  } else {
    d.height_m = sp.quantity("height", Dimension::Length);
  }
  for (const auto& [key, v] :
       {std::pair{"diameter", d.diameter_m}, std::pair{"thickness", d.thickness_m},
        std::pair{"height", d.height_m}})
    if (!(v > 0)) throw sp.error(key, fmt::format("{} m must be positive", v));
  const bool strain_controlled =
      idt || test.kind == TestKind::uniaxial || test.kind == TestKind::triaxial;
  if (strain_controlled) {
    d.ram_rate_m_per_s = parse_rate(t.string("rate"), t.full_path("rate"));
    test.strain_rate = d.ram_rate_m_per_s / (idt ? d.diameter_m : d.height_m);
    test.stop_fraction = t.number_or("stop_fraction", test.stop_fraction);
    if (!(test.stop_fraction >= 0 && test.stop_fraction < 1))
      throw t.error("stop_fraction", fmt::format("{} must be in [0, 1)", test.stop_fraction));
  }
  if (test.kind != TestKind::repeated) {
    test.duration_s = t.quantity("duration", Dimension::Time);
    test.increments = static_cast<int>(t.integer_or("increments", test.increments));
    if (!(test.duration_s > 0)) throw t.error("duration", "must be positive");
    if (test.increments < 10 || test.increments > 10000000)
      throw t.error("increments", fmt::format("{} must be in [10, 1e7]", test.increments));
  }
  // The ram's whole travel as a strain: below 1e-7 nothing is measured; above 1 the specimen is
  // crushed flat, far past what the model describes.
  const double travel = test.strain_rate * test.duration_s;
  if (strain_controlled && !(travel >= 1e-7 && travel <= 1))
    throw t.error("rate", fmt::format("{} over {:g} s strains the specimen by {:.3g} ({} {:g} mm); "
                                      "the rate x duration over it must lie in [1e-7, 1]",
                                      t.string("rate"), test.duration_s, travel,
                                      idt ? "diameter" : "height",
                                      1e3 * (idt ? d.diameter_m : d.height_m)));
  if (test.kind == TestKind::triaxial || test.kind == TestKind::creep ||
      test.kind == TestKind::repeated) {
    test.confining_pa = t.quantity("confining", Dimension::Pressure);
    if (test.confining_pa < 0) throw t.error("confining", "must not be negative");
  }
  if (test.kind == TestKind::creep || test.kind == TestKind::repeated) {
    test.deviator_pa = t.quantity("deviator", Dimension::Pressure);
    if (!(test.deviator_pa > 0)) throw t.error("deviator", "must be positive");
  }
  if (test.kind == TestKind::repeated) {
    test.pulse_s = t.quantity("pulse", Dimension::Time);
    test.period_s = t.quantity("period", Dimension::Time);
    test.cycles = static_cast<int>(t.integer("cycles"));
    test.steps_per_cycle = static_cast<int>(t.integer_or("steps_per_cycle", test.steps_per_cycle));
    if (!(test.pulse_s > 0 && test.pulse_s <= test.period_s))
      throw t.error("pulse", "must be positive and at most the period");
    if (test.cycles < 1 || test.cycles > 10000000)
      throw t.error("cycles", fmt::format("{} must be in [1, 1e7]", test.cycles));
    if (test.steps_per_cycle < 4 || test.steps_per_cycle > 100000)
      throw t.error("steps_per_cycle", fmt::format("{} must be in [4, 1e5]", test.steps_per_cycle));
  }
  root.finish();
  return d;
}

std::string model_sections_toml(const ModelParameters& p) {
  return fmt::format(
      "[elastic]\npoisson = {:.17g}\nmodulus_number = {:.17g}\nlambda = {:.17g}\n"
      "atmospheric_pressure = \"{:.17g} Pa\"\n\n"
      "[surface]\ncohesion = \"{:.17g} Pa\"\nfriction_angle_rad = {:.17g}\n\n"
      "[anisotropy]\ndelta = {:.17g}\nxi = {:.17g}\nmu = {:.17g}\nzeta = {:.17g}\n"
      "in_loading_surface = {}\n\n"
      "[viscoplastic]\neta = {:.17g}\nm = {:.17g}\nx = {:.17g}\nl = {:.17g}\nalpha = {:.17g}\n\n"
      "[damage]\nd11 = {:.17g}\nd12 = {:.17g}\nd13 = {:.17g}\nd21 = {:.17g}\nd22 = {:.17g}\n"
      "d23 = {:.17g}\nw1_axis = \"{}\"\n",
      p.elastic.poisson, p.elastic.modulus_number, p.elastic.lambda, p.elastic.atmospheric_pa,
      p.surface.cohesion_pa, p.surface.friction_rad, p.anisotropy.delta, p.anisotropy.xi,
      p.anisotropy.mu, p.anisotropy.zeta, p.anisotropy.in_loading_surface ? "true" : "false",
      p.viscoplastic.eta, p.viscoplastic.m, p.viscoplastic.x, p.viscoplastic.l,
      p.viscoplastic.alpha, p.damage.d11, p.damage.d12, p.damage.d13, p.damage.d21, p.damage.d22,
      p.damage.d23, damage_axis_name(p.damage.w1_axis));
}

} // namespace mixdem::cli
