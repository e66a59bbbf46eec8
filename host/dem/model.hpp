#pragma once
// The physical model of one DEM run, in SI, as engineers specify it (seed 4.4: Young's modulus,
// Poisson ratio, friction), independent of how the kernels store it.
#include "kokkos_kernels/contact/burgers_law.hpp"
#include "kokkos_kernels/contact/burgers_softening_law.hpp"
#include "kokkos_kernels/contact/contact_bond_law.hpp"
#include "kokkos_kernels/contact/displacement_softening_law.hpp"
#include "kokkos_kernels/contact/hertz_mindlin_law.hpp"
#include "kokkos_kernels/contact/linear_law.hpp"
#include "kokkos_kernels/contact/parallel_bond_law.hpp"
#include "math/vec3.hpp"

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace mixdem::dem {

// The order is the mixed pass's (host/dem/engine.cpp, AnyLaw); names and traits live in
// host/dem/contact_law_registry.cpp.
enum class ContactLaw {
  Linear,
  HertzMindlin,
  Burgers,
  DisplacementSoftening,
  ContactBond,
  ParallelBond,
  BurgersSoftening
};

// A pair law's own parameters (seed 4.4.4-4.4.5, 9.7.2), SI, as the kernels take them; monostate:
// linear and Hertz-Mindlin from the two materials. Alternative I + 1 is ContactLaw I's Pair
// (checkpoints rely on it).
using LawParameters =
    std::variant<std::monostate, LinearLaw::Pair, HertzMindlinLaw::Pair, BurgersLaw::Pair,
                 DisplacementSofteningLaw::Pair, ContactBondLaw::Pair, ParallelBondLaw::Pair,
                 BurgersSofteningLaw::Pair>;

struct Material {
  std::string name;
  double density = 2650.0;     // kg/m3
  double young_modulus = 30e9; // Pa (seed: 30 GPa aggregate, 300 GPa walls)
  double poisson_ratio = 0.25;
  double friction = 0.5;             // Coulomb coefficient mu (seed 4.10)
  double normal_damping_ratio = 0.0; // viscous damping, fraction of critical
  double shear_damping_ratio = 0.0;
};

// A plane wall, optionally bounded to a rectangle (centre, normal pointing into the particles,
// in-plane half extents along `u` and `v`); moves with a prescribed velocity.
struct Wall {
  std::string name;
  math::Vec3 point;
  math::Vec3 normal;
  std::optional<math::Vec3> u_axis; // finite rectangle when set
  double half_u = 0.0, half_v = 0.0;
  math::Vec3 velocity;
  int material = 0;
};

// A rigid clump's shape (seed 9.2.2) as the engine uses it: pebbles in the body principal frame
// (centre of mass at the origin, principal axes along x, y, z), the volume of their union and its
// principal moments per unit density (host/shape computes both, mass_properties.hpp), at scale 1.
struct ClumpShape {
  std::string name;
  std::vector<math::Vec3> pebble_centre;    // m, body frame
  std::vector<double> pebble_radius;        // m
  double volume = 0.0;                      // m^3 of the union, not the sum of pebbles
  math::Vec3 principal_inertia_per_density; // m^5
};

// The law between two materials (either order), overriding Model::law for that pair; a wall's
// material pairs with the ball's like any other.
struct PairLaw {
  int material_a = 0, material_b = 0;
  ContactLaw law = ContactLaw::HertzMindlin;
  // >= 0 (m), bonded laws only: pairs whose surfaces are at most this far apart when the run
  // starts are bonded (gaps count positive, overlaps as negative gaps).
  double bonding_gap = -1.0;
  LawParameters parameters; // for the laws that do not derive theirs from the materials
};

struct Model {
  ContactLaw law = ContactLaw::HertzMindlin; // every pair without a PairLaw
  std::vector<PairLaw> pair_laws;
  std::vector<Material> materials; // balls and walls index into this
  std::vector<Wall> walls;
  math::Vec3 gravity{0.0, 0.0, -9.81};
  math::Vec3 domain_min, domain_max; // particles leaving it stop the run
  bool periodic[3] = {false, false, false};
  double local_damping = 0.0;      // PFC local damping coefficient (0.7 quasi-static, 0 dynamic)
  double time_step_safety = 0.2;   // fraction of the critical (Rayleigh / oscillator) time step
  std::optional<double> time_step; // explicit dt [s]; refused if above the critical one
  bool density_scaling = false;    // quasi-static: scaled inertia, marked non-physical time
  // With density_scaling: balls in contact take their inertia from their contacts' stiffness
  // each cycle (kokkos_kernels/integrate.hpp, contact_scaled) instead of keeping the Rayleigh one.
  bool contact_stiffness_scaling = false;
  std::vector<ClumpShape> clump_shapes; // ParticleSet::clumps index into this

  const PairLaw* pair_law_between(int material_a, int material_b) const {
    for (const PairLaw& p : pair_laws)
      if ((p.material_a == material_a && p.material_b == material_b) ||
          (p.material_a == material_b && p.material_b == material_a))
        return &p;
    return nullptr;
  }
  ContactLaw law_between(int material_a, int material_b) const {
    const PairLaw* p = pair_law_between(material_a, material_b);
    return p ? p->law : law;
  }
};

} // namespace mixdem::dem
