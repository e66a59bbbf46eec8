#pragma once
// The pair pass's contacts in batches: the block walk (force_pass.hpp) collects up to kPairLanes
// touching pairs, this evaluates their kinematics and law as one loop over independent lanes,
// which the compiler turns into vector instructions, and the walk then adds the results to the
// balls in the order it collected them. Each lane does exactly the arithmetic of one contact
// evaluated alone (no reassociation, no fused multiply-add), so the forces and the sums are the
// same bits as contact by contact; batching changes only how many contacts share an instruction.
//
// On x86-64 hosts the loop is compiled twice, for the baseline (2 doubles per vector) and for
// AVX2 (4), and the CPU picks at run time; AVX2 has no FMA, so both give identical results. On a
// device each thread runs one lane at a time. Measured: bench/README.md, "Eighth session".
#include "kokkos_kernels/ball_state.hpp"
#include "kokkos_kernels/contact/contact_kinematics.hpp"

namespace mixdem::dem {

#if defined(KOKKOS_ENABLE_CUDA) || defined(KOKKOS_ENABLE_HIP) || defined(KOKKOS_ENABLE_SYCL)
constexpr int kPairLanes = 1;
#else
constexpr int kPairLanes = 64; // a few balls' contacts: the scratch stays in L1
#define MIXDEM_PAIR_LANES_HOST 1
#endif

#if defined(_OPENMP) || defined(__GNUC__)
#define MIXDEM_SIMD_LOOP _Pragma("omp simd")
#else
#define MIXDEM_SIMD_LOOP
#endif

// Touching pairs collected by the block walk (owner a, partner b, list entry, centre offset
// d = x_b - x_a and its squared length), and what each lane leaves for the walk to add and store:
// forces, and the law's updated history row (AVX2 has no scatter store, so the walk writes it).
template <int StateSize> struct PairLanes {
  int count = 0;
  int a[kPairLanes], b[kPairLanes], entry[kPairLanes];
  double dx[kPairLanes], dy[kPairLanes], dz[kPairLanes], dist2[kPairLanes];
  double fx[kPairLanes], fy[kPairLanes], fz[kPairLanes];                     // force on b
  double tx[kPairLanes], ty[kPairLanes], tz[kPairLanes];                     // n x F
  double half_overlap[kPairLanes], lever_a[kPairLanes], lever_b[kPairLanes]; // r - U^n / 2
  double stiffness[kPairLanes], normal[kPairLanes];
  double state[StateSize][kPairLanes];
};

// One lane: ContactKinematics of seed 4.4.1 from the two balls, the law's update of the
// contact's history row, and the results.
template <class Law, class Lanes, class PairTable>
KOKKOS_FORCEINLINE_FUNCTION void evaluate_lane(Lanes& L, int l, const BallViews& balls,
                                               const StateView& state, const PairTable& table,
                                               double dt) {
  const int i = L.a[l], j = L.b[l], e = L.entry[l];
  const double ra = balls.radius(i), rb = balls.radius(j);
  const double dist = std::sqrt(L.dist2[l]);
  ContactKinematics k;
  k.overlap = ra + rb - dist; // eq. (4.1)
  k.normal = math::Vec3{L.dx[l], L.dy[l], L.dz[l]} / dist;
  const double half_overlap = 0.5 * k.overlap;
  const double lever_a = ra - half_overlap; // eq. (4.4)
  const double lever_b = rb - half_overlap;
  const math::Vec3 wa = load3(balls.angular_velocity, i), wb = load3(balls.angular_velocity, j);
  k.velocity = (load3(balls.velocity, j) + math::cross(wb, -lever_b * k.normal)) -
               (load3(balls.velocity, i) + math::cross(wa, lever_a * k.normal));
  k.radius_a = ra;
  k.radius_b = rb;
  const double ma = balls.inertial_mass(i), mb = balls.inertial_mass(j);
  k.mass = ma * mb / (ma + mb);
  k.dt = dt;
  k.spin = 0.5 * (wa + wb);
  // The history row through View indices, not a pointer into it: indexed loads the vectorizer
  // can gather.
  double row[Law::state_size];
  for (int s = 0; s < Law::state_size; ++s)
    row[s] = state(e, s);
  typename Law::State st = Law::load(row);
  const ContactForce out = Law::update(st, k, table(balls.material(i), balls.material(j)));
  Law::store(st, row);
  for (int s = 0; s < Law::state_size; ++s)
    L.state[s][l] = row[s];
  const math::Vec3 torque = math::cross(k.normal, out.force);
  L.fx[l] = out.force.x;
  L.fy[l] = out.force.y;
  L.fz[l] = out.force.z;
  L.tx[l] = torque.x;
  L.ty[l] = torque.y;
  L.tz[l] = torque.z;
  L.half_overlap[l] = half_overlap;
  L.lever_a[l] = lever_a;
  L.lever_b[l] = lever_b;
  L.stiffness[l] = out.stiffness;
  L.normal[l] = out.normal;
}

template <class Law, class Lanes, class PairTable>
KOKKOS_FORCEINLINE_FUNCTION void evaluate_lanes_body(Lanes& L, const BallViews& balls_in,
                                                     const StateView& state_in,
                                                     const PairTable& table_in, double dt) {
  // Local copies: the lanes' stores cannot then alias the Views' data pointers, which the loop
  // reads once instead of every lane (through the references the vectorizer gave up).
  const BallViews balls = balls_in;
  const StateView state = state_in;
  const PairTable table = table_in;
  const int n = L.count;
  MIXDEM_SIMD_LOOP
  for (int l = 0; l < n; ++l)
    evaluate_lane<Law>(L, l, balls, state, table, dt);
}

#if defined(MIXDEM_PAIR_LANES_HOST) && defined(__x86_64__) && defined(__GNUC__)
template <class Law, class Lanes, class PairTable>
__attribute__((target("avx2"), noinline)) void
evaluate_lanes_avx2(Lanes& L, const BallViews& balls, const StateView& state,
                    const PairTable& table, double dt) {
  evaluate_lanes_body<Law>(L, balls, state, table, dt);
}
template <class Law, class Lanes, class PairTable>
__attribute__((noinline)) void evaluate_lanes_baseline(Lanes& L, const BallViews& balls,
                                                       const StateView& state,
                                                       const PairTable& table, double dt) {
  evaluate_lanes_body<Law>(L, balls, state, table, dt);
}
inline bool cpu_has_avx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
#endif

// Evaluates the L.count collected lanes.
template <class Law, class Lanes, class PairTable>
KOKKOS_INLINE_FUNCTION void evaluate_lanes(Lanes& L, const BallViews& balls, const StateView& state,
                                           const PairTable& table, double dt) {
#if defined(MIXDEM_PAIR_LANES_HOST) && defined(__x86_64__) && defined(__GNUC__)
  if (cpu_has_avx2())
    evaluate_lanes_avx2<Law>(L, balls, state, table, dt);
  else
    evaluate_lanes_baseline<Law>(L, balls, state, table, dt);
#else
  evaluate_lanes_body<Law>(L, balls, state, table, dt);
#endif
}

} // namespace mixdem::dem
