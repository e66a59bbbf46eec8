// The staged cycle's schedule (neighbor/pair_slots.hpp, schedule_stages), replayed on the host
// for a spatially sorted polydisperse bed with small stages and a forced threshold: every pair
// is evaluated before either of its balls gathers it, its ring slot still holds it then (no later
// pair has overwritten it), and every ball is gathered exactly once.
#include "kokkos_kernels/neighbor/geometry_upload.hpp"
#include "kokkos_kernels/neighbor/pair_slots.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace mixdem::dem {
namespace {

TEST(PairSchedule, EveryPairIsEvaluatedBeforeItsBallsGatherItAndStillInItsRingSlot) {
  const double lower[3] = {0.0, 0.0, 0.0}, upper[3] = {0.12, 0.12, 0.3};
  const bool periodic[3] = {false, false, false};
  std::mt19937_64 gen(5u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 6000;
  std::vector<math::Vec3> x(n);
  std::vector<double> r(n);
  for (int i = 0; i < n; ++i) {
    r[i] = 0.004 * std::pow(4.0, -u(gen)); // size ratio 4
    x[i] = {upper[0] * u(gen), upper[1] * u(gen), upper[2] * u(gen)};
  }
  // The engine's spatial order: by finest cell, x fastest (here by centre, z slowest).
  const double cell = 0.0025;
  auto key = [&](int i) {
    return (std::floor(x[i].z / cell) * 1000.0 + std::floor(x[i].y / cell)) * 1000.0 +
           std::floor(x[i].x / cell);
  };
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  std::vector<math::Vec3> xs(n);
  std::vector<double> rs(n);
  for (int i = 0; i < n; ++i) {
    xs[i] = x[order[i]];
    rs[i] = r[order[i]];
  }
  std::vector<int> tags(n);
  std::iota(tags.begin(), tags.end(), 0);
  std::shuffle(tags.begin(), tags.end(), gen); // ownership by tag, not by index
  const LevelPlan plan = plan_levels(rs, lower, upper, periodic, 0.3 * 0.001);
  const BallViews b = upload_geometry(xs, rs, plan.level_of_ball, tags);
  NeighborList list;
  NeighborBuilder(plan, PeriodicBox{}).build(b, list, 3);
  assign_pair_slots(list, b.tag, 0, 1024);

  auto off = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.offsets);
  auto nb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.neighbors);
  auto slot = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.slot);
  int pairs = 0;
  for (int e = 0; e < list.entries(); ++e)
    pairs += slot(e) >= 0 ? 1 : 0;
  ASSERT_GT(list.stages.extent(0), 3u);
  ASSERT_GE(list.ring_mask, 0) << "the ring must be shorter than the list to be tested";
  ASSERT_LT(list.ring_mask + 1, pairs);
  EXPECT_EQ(static_cast<int>(list.pair_result.extent(0)), list.ring_mask + 1);

  std::vector<int> ring(list.ring_mask + 1, -1), gathers(n, 0);
  int paired = 0, gathered = 0;
  for (std::size_t s = 0; s < list.stages.extent(0); ++s) {
    for (int i = paired; i < list.stages(s, 0); ++i)
      for (int e = off(i); e < off(i + 1); ++e)
        if (slot(e) >= 0) ring[slot(e) & list.ring_mask] = slot(e);
    paired = std::max(paired, list.stages(s, 0));
    for (int i = gathered; i < list.stages(s, 1); ++i) {
      ++gathers[i];
      for (int e = off(i); e < off(i + 1); ++e) {
        const bool owner = slot(e) >= 0;
        const int pair = owner ? slot(e) : -1 - slot(e);
        const int owner_ball = owner ? i : nb(e);
        ASSERT_LT(owner_ball, paired) << "ball " << i << " gathers a pair not yet evaluated";
        ASSERT_EQ(ring[pair & list.ring_mask], pair) << "ball " << i << ": slot overwritten";
      }
    }
    gathered = std::max(gathered, list.stages(s, 1));
  }
  EXPECT_EQ(paired, n);
  EXPECT_EQ(std::count(gathers.begin(), gathers.end(), 1), n);
}

TEST(PairSchedule, SmallListRunsInOneStageWithoutRing) {
  const double lower[3] = {0.0, 0.0, 0.0}, upper[3] = {0.05, 0.05, 0.05};
  const bool periodic[3] = {false, false, false};
  std::vector<math::Vec3> x;
  std::vector<double> r;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      x.push_back({0.005 + 0.0099 * i, 0.005 + 0.0099 * j, 0.005});
      r.push_back(0.005);
    }
  std::vector<int> tags(x.size());
  std::iota(tags.begin(), tags.end(), 0);
  const LevelPlan plan = plan_levels(r, lower, upper, periodic, 0.001);
  const BallViews b = upload_geometry(x, r, plan.level_of_ball, tags);
  NeighborList list;
  NeighborBuilder(plan, PeriodicBox{}).build(b, list, 3);
  assign_pair_slots(list, b.tag);
  ASSERT_EQ(list.stages.extent(0), 1u);
  EXPECT_EQ(list.stages(0, 0), 25);
  EXPECT_EQ(list.stages(0, 1), 25);
  EXPECT_EQ(list.ring_mask, -1);
  EXPECT_EQ(list.pair_result.extent(0), list.neighbors.extent(0) / 2); // each pair once
}

} // namespace
} // namespace mixdem::dem
