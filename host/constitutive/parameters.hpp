#pragma once
// Parameters of the chapter-10 nonlinear elasto-visco-plastic model (Table 10-2's columns), in SI
// (Pa, s, rad). Principal axis 0 is the loading axis and the fabric's symmetry axis; damage w1 sits
// on it or, in the IDT, on the horizontal tensile axis 1 (DamageAxis), w2 = w3 on the other two.
#include <string>

namespace mixdem::constitutive {

struct ElasticParameters {
  double poisson = 0.4;           // constant nu (10.14)
  double modulus_number = 1e4;    // M (10.13), dimensionless
  double lambda = -0.15;          // exponent lambda (10.13)
  double atmospheric_pa = 101325; // p_a, fixed at 101.325 kPa (seed 10.6.2)
};

struct SurfaceParameters {
  double cohesion_pa = 1e6;  // c (10.19)
  double friction_rad = 0.5; // phi (10.17), in [0, pi/2)
};

struct AnisotropyParameters {
  double delta = 0.0; // Curray's vector magnitude (10.32), in [0, 1)
  double xi = 0.0, mu = 0.0, zeta = 0.0;
  // Whether the fabric-weighted invariants (10.35) replace the isotropic ones in the loading
  // surface (10.34); with false, (10.16) on the damaged effective stress (10.30).
  bool in_loading_surface = false;
};

struct ViscoplasticParameters {
  double eta = 1e-6; // (10.20), in the units of the dimensionless loading function
  double m = 1.0;
  double x = 1.0;
  double l = 1.0;
  double alpha = 0.0; // Drucker-Prager potential slope (10.23)
};

// Where w1 acts. (10.27)-(10.31) put it on the loading axis; the seed's IDT findings (Figures
// 10-3 to 10-5, "G-1 more brittle") need it on the principal tensile direction of the disc's
// centre, the horizontal axis 1 (docs/seed-notes.md, "Chapter 10 model").
enum class DamageAxis { loading, tensile };

struct DamageParameters {
  double d11 = 0, d12 = 0, d13 = 1; // w1 = d11 + d12 k^d13 (10.31a)
  double d21 = 0, d22 = 0, d23 = 1; // w2 = w3 = d21 + d22 k^d23 (10.31b)
  DamageAxis w1_axis = DamageAxis::loading;
};

// The principal axis that carries w1 (0 loading, 1 the IDT's horizontal axis).
inline int w1_axis_index(DamageAxis a) {
  return a == DamageAxis::tensile ? 1 : 0;
}
DamageAxis damage_axis_from_name(const std::string& name); // InputError naming damage.w1_axis
const char* damage_axis_name(DamageAxis a);

struct ModelParameters {
  ElasticParameters elastic;
  SurfaceParameters surface;
  AnisotropyParameters anisotropy;
  ViscoplasticParameters viscoplastic;
  DamageParameters damage;
};

// Throws InputError naming the deck key (e.g. "elastic.poisson") and value for a parameter out of
// its domain: M <= 0, nu outside (-1, 0.5), lambda >= 0.5, phi outside [0, pi/2), c <= 0, eta, x <=
// 0, m, l <= 0, delta outside [0, 1), d11 or d21 outside [0, 1), negative damage rates or exponents
// <= 0.
void validate(const ModelParameters& p);

} // namespace mixdem::constitutive
