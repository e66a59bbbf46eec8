#pragma once
// Blow-up detection by energy (issue 4, "Bad input and faults"): between two checks of a run the
// kinetic energy can grow only by what gravity, the contact springs and moving walls supply.
// An explicit integrator past its stability limit instead multiplies it every step, so a jump far
// beyond that budget stops the run, naming the ball with the most kinetic energy and the cycle,
// before positions overflow or leave the domain.
#include "host/dem/engine.hpp"

namespace mixdem::dem {

struct EnergyLedger {
  long cycle = 0;
  double time = 0.0;
  double kinetic = 0.0;    // J, inertial masses: the energy the integrator balances with forces
  double potential = 0.0;  // J, gravity on the true masses, -sum m g.x
  double elastic = 0.0;    // J, bound of the energy held by the contacts, sum |F| U^n / 2
  double wall_power = 0.0; // W, sum over ball-wall contacts of |F . v_wall|
};

EnergyLedger energy_ledger(const Engine& e);

// Throws SimulationFault when `now.kinetic` exceeds kEnergyJumpFactor times the most the run
// could have had: before.kinetic plus the potential energy released, the elastic energy stored
// at `before` and the wall work at the larger of the two wall powers.
void check_energy_jump(const Engine& e, const EnergyLedger& before, const EnergyLedger& now);

// An unstable step grows the energy by ~30x per step at twice the critical step, a factor 1e10 or
// more between checks; the budget above is a bound, so real motion stays below 1x of it. 100
// leaves room for the bound's approximations (contact energy at the check instants only).
constexpr double kEnergyJumpFactor = 100.0;

} // namespace mixdem::dem
