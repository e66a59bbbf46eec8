#pragma once
// The denser compaction protocols of an fv-dem deck besides [fv.densify] (PFC's usual ways to
// build a dense assembly, docs/fv-dem.md "Denser protocols"): [fv.expand], radius expansion of
// the basic model to a target porosity in a closed box, and [fv.servo], a top wall servo-
// controlled to a stated vertical stress and then removed. Both run before a stage's own
// compaction, which then settles the bed under the deck's gravity and friction to [run]'s
// criterion.
#include "host/dem/pack_deck.hpp"
#include "host/io/deck.hpp"

#include <optional>

namespace mixdem::dem {

// [fv.expand]: the basic model's balls are placed at reduced radii (solid fraction
// start_fraction) at random in the box up to the height where, at full size, they fill the box
// to `porosity` (bulk, eq. 1 - V_s / V); a lid closes the box there. Without gravity, with the
// aggregate's friction replaced by `friction`, the radii grow to full size in `steps` equal
// ratios with `cycles_per_step` cycles each, then cycle to [run]'s criterion for at most
// `max_cycles`. The lid then backs off to `release_stress` (moving at most `release_step` per
// cycle, for at most max_cycles more) and is removed.
struct ExpandSpec {
  double porosity = 0.0;
  double start_fraction = 0.3;
  long steps = 0;
  long cycles_per_step = 0;
  double friction = 0.0;
  long max_cycles = 0;
  double release_stress = 0.0; // Pa
  double release_step = 1e-6;  // m per cycle
};

// [fv.servo]: a lid placed just above the stage's highest ball top moves down (or up) at most
// `max_step` per cycle, in proportion to the gap between `stress` and its measured vertical
// stress (contact force / floor area), until the stress is within `tolerance` of the target
// and the bed meets [run]'s criterion, for at most `max_cycles`; the deck's gravity and friction
// act throughout. The lid is then removed.
struct ServoSpec {
  double stress = 0.0;   // Pa
  double max_step = 0.0; // m per cycle
  double tolerance = 0.05;
  long max_cycles = 0;
};

// Read from the [fv] table; InputError naming the key for a missing or out-of-range value.
std::optional<ExpandSpec> read_expand_spec(const io::DeckTable& fv, const PackDeck& pack);
std::optional<ServoSpec> read_servo_spec(const io::DeckTable& fv, const PackDeck& pack);

} // namespace mixdem::dem
