#include "host/dem/fv_protocol_spec.hpp"

#include "math/error.hpp"

#include <fmt/format.h>

namespace mixdem::dem {

namespace {

using Dim = math::units::Dimension;

// A cycle count > 0 that is a multiple of run.check_interval (the passes check their criterion
// there).
long cycles(const io::DeckTable& t, const char* key, const PackDeck& pack) {
  const long n = t.integer(key);
  if (n < 1 || n % pack.limits.check_interval != 0)
    throw t.error(key, fmt::format("must be a positive multiple of run.check_interval ({}), got {}",
                                   pack.limits.check_interval, n));
  return n;
}

double in_range(const io::DeckTable& t, const char* key, double v, double lo, double hi,
                const char* range) {
  if (!(v > lo && v < hi)) throw t.error(key, fmt::format("must lie in {}, got {:g}", range, v));
  return v;
}

} // namespace

std::optional<ExpandSpec> read_expand_spec(const io::DeckTable& fv, const PackDeck& pack) {
  const auto t = fv.optional_table("expand");
  if (!t) return std::nullopt;
  ExpandSpec e;
  e.porosity = in_range(*t, "porosity", t->number("porosity"), 0.0, 1.0, "(0, 1)");
  e.start_fraction = in_range(*t, "start_fraction", t->number_or("start_fraction", 0.3), 0.0,
                              max_random_fill, "(0, 0.64)");
  if (e.start_fraction >= 1.0 - e.porosity)
    throw t->error("start_fraction",
                   fmt::format("{:g} must be below the target solid fraction 1 - porosity = {:g}: "
                               "the radii grow from it",
                               e.start_fraction, 1.0 - e.porosity));
  e.steps = t->integer("steps");
  if (e.steps < 1 || e.steps > 100000)
    throw t->error("steps", fmt::format("must lie in [1, 100000], got {}", e.steps));
  e.cycles_per_step = t->integer("cycles_per_step");
  if (e.cycles_per_step < 1)
    throw t->error("cycles_per_step", fmt::format("must be >= 1, got {}", e.cycles_per_step));
  e.friction = t->number_or("friction", 0.0);
  if (!(e.friction >= 0.0 && e.friction <= 100.0))
    throw t->error("friction", fmt::format("must lie in [0, 100], got {:g}", e.friction));
  e.max_cycles = cycles(*t, "max_cycles", pack);
  e.release_stress = t->quantity_or("release_stress", Dim::Pressure, 0.0);
  if (!(e.release_stress >= 0.0 && e.release_stress < 1e9))
    throw t->error("release_stress",
                   fmt::format("must lie in [0, 1 GPa), got {:g} Pa", e.release_stress));
  e.release_step = in_range(*t, "release_step", t->quantity_or("release_step", Dim::Length, 1e-6),
                            0.0, 1e-3, "(0, 1 mm)");
  return e;
}

std::optional<ServoSpec> read_servo_spec(const io::DeckTable& fv, const PackDeck& pack) {
  const auto t = fv.optional_table("servo");
  if (!t) return std::nullopt;
  ServoSpec s;
  s.stress = in_range(*t, "stress", t->quantity("stress", Dim::Pressure), 0.0, 1e9, "(0, 1 GPa)");
  s.max_step =
      in_range(*t, "max_step", t->quantity("max_step", Dim::Length), 0.0, 1e-3, "(0, 1 mm)");
  s.tolerance = in_range(*t, "tolerance", t->number_or("tolerance", 0.05), 0.0, 1.0, "(0, 1)");
  s.max_cycles = cycles(*t, "max_cycles", pack);
  return s;
}

} // namespace mixdem::dem
