#pragma once
// Host side of rigid clumps in the engine (kokkos_kernels/clump/): expanding clump poses into
// pebble balls, their critical time step, device upload and download, and the clumps' share of
// energy and unbalanced force. Only the engine's own .cpp files include it.
#include "host/dem/engine.hpp"

#include <vector>

namespace mixdem::dem {

// Free balls of `input` (clump < 0, in their order) followed by the pebbles of every clump, clump
// by clump in shape order, placed at the clump's pose with the rigid velocity V + w x r, the
// clump's material and index in `clump`. Pebble user ids continue after the largest free-ball or
// clump id, so the same input always gives the same ids. InputError names the clump and field.
ParticleSet with_pebbles(const Model& model, const ParticleSet& input);

// Critical step of each clump: for each pebble the step of a free ball of its size
// (ball_critical_time_step) times sqrt(m_eff / m_pebble), where m_eff = min(M, I_min / (0.4 (|b| +
// r)^2)) is the smaller of the clump mass and the mass whose rotational inertia about the
// pebble's outer point matches the smallest principal moment (for a one-pebble clump m_eff is the
// ball's own mass: the ball's step comes back). The clump's step is the smallest over its pebbles.
std::vector<double> clump_critical_time_steps(const Model& model,
                                              const std::vector<ClumpBody>& clumps,
                                              double stiffest_wall_modulus,
                                              double stiffest_wall_poisson);

// True mass and principal moments of a clump (union volume and inertia times density, scaled).
double clump_mass(const Model& model, const ClumpBody& c);
math::Vec3 clump_principal_inertia(const Model& model, const ClumpBody& c);

// Allocates e.clumps for `clumps` (poses at construction), pebble tags from first_pebble_tag on in
// with_pebbles' order; inertial mass and moments scaled by inertia_scale(e, clump_dt[c]).
void upload_clumps(Engine& e, const std::vector<ClumpBody>& clumps, int first_pebble_tag,
                   const std::vector<double>& clump_dt);
// New inertial mass and moments after a material change, keeping each clump's angular velocity.
void rescale_clump_inertia(Engine& e, const std::vector<double>& clump_dt);

// Current poses in input order (angular velocity in the world frame, at the half step).
std::vector<ClumpBody> download_clumps(const Engine& e);

// Translational + rotational kinetic energy of the clumps (true masses unless density scaling).
double clump_kinetic_energy(const Engine& e);

// Gravitational potential energy of the clumps, -sum M g . X (true masses), J.
double clump_potential_energy(const Engine& e);

// Largest and summed |F + M g| over the clumps, their count (unbalanced-force ratio, seed 5.2).
struct ClumpUnbalanced {
  double max = 0.0, sum = 0.0;
  long count = 0;
};
ClumpUnbalanced clump_unbalanced(const Engine& e);

} // namespace mixdem::dem
