#include "host/dem/engine.hpp"

#include "host/dem/contact_stiffness.hpp"
#include "kokkos_kernels/clump/clump_pass.hpp"
#include "kokkos_kernels/contact/burgers_law.hpp"
#include "kokkos_kernels/contact/burgers_softening_law.hpp"
#include "kokkos_kernels/contact/contact_bond_law.hpp"
#include "kokkos_kernels/contact/displacement_softening_law.hpp"
#include "kokkos_kernels/contact/hertz_mindlin_law.hpp"
#include "kokkos_kernels/contact/linear_law.hpp"
#include "kokkos_kernels/contact/mixed_law.hpp"
#include "kokkos_kernels/contact/parallel_bond_law.hpp"
#include "kokkos_kernels/neighbor/spatial_order.hpp"
#include "kokkos_kernels/neighbor/walk_filter.hpp"
#include "kokkos_kernels/neighbor/wall_candidates.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>
#include <variant>

namespace mixdem::dem {

namespace {

// Every law of the engine, in ContactLaw's order: the pass of a bed that mixes laws.
using AnyLaw = MixedLaw<LinearLaw, HertzMindlinLaw, BurgersLaw, DisplacementSofteningLaw,
                        ContactBondLaw, ParallelBondLaw, BurgersSofteningLaw>;

template <class Law, class = void> struct FromMaterials : std::false_type {};
template <class Law>
struct FromMaterials<Law,
                     std::void_t<decltype(Law::pair(MaterialParams{}, MaterialParams{}, false))>>
    : std::true_type {};

// The pair parameters of a single law between entity a (ball or wall) and ball b: from the two
// materials (linear, Hertz-Mindlin) or the pair law's own.
template <class Law>
typename Law::Pair single_law_pair(const Material& a, const Material& b, bool a_is_wall,
                                   const PairLaw* pair_law) {
  if (pair_law)
    if (const auto* own = std::get_if<typename Law::Pair>(&pair_law->parameters)) return *own;
  if constexpr (FromMaterials<Law>::value) {
    return Law::pair(material_params(a), material_params(b), a_is_wall);
  } else {
    // The deck reader and Simulation's validation give every such law its parameters.
    return std::get<typename Law::Pair>(pair_law->parameters);
  }
}

template <int I>
AnyLaw::Pair any_law_pair(ContactLaw law, const Material& a, const Material& b, bool a_is_wall,
                          const PairLaw* pair_law) {
  if constexpr (I + 1 < AnyLaw::law_count) {
    if (static_cast<int>(law) != I) return any_law_pair<I + 1>(law, a, b, a_is_wall, pair_law);
  }
  return AnyLaw::of<I>(single_law_pair<AnyLaw::LawAt<I>>(a, b, a_is_wall, pair_law));
}

// The pair parameters between entity a (ball or wall) and ball b for a pass of Law.
template <class Law>
typename Law::Pair pair_parameters(const Model& model, int material_a, int material_b,
                                   bool a_is_wall) {
  const Material &a = model.materials[material_a], &b = model.materials[material_b];
  const PairLaw* pair_law = model.pair_law_between(material_a, material_b);
  if constexpr (std::is_same_v<Law, AnyLaw>)
    return any_law_pair<0>(model.law_between(material_a, material_b), a, b, a_is_wall, pair_law);
  else
    return single_law_pair<Law>(a, b, a_is_wall, pair_law);
}

// The pass of Law between balls and WallLaw between walls and balls (Law itself, or AnyLaw when
// the walls use other laws than the balls).
template <class Law, class WallLaw = Law> class LawPassOf final : public LawPass {
public:
  // `law`: the balls' one law (a single-law pass), ignored by the mixed pass; `ball_materials`:
  // the materials balls have, sorted.
  LawPassOf(const Model& model, const std::vector<WallGeometry>& walls, ContactLaw law,
            const std::vector<int>& ball_materials) {
    using Pass = ForcePass<Law, WallLaw>;
    const int nm = static_cast<int>(model.materials.size());
    const int nw = static_cast<int>(walls.size());
    m_pass.ball_pairs = typename Pass::PairTable("mixdem::ForcePass::ball_pairs", nm, nm);
    m_pass.wall_pairs =
        typename Pass::WallTable("mixdem::ForcePass::wall_pairs", nw > 0 ? nw : 1, nm);
    auto bb = Kokkos::create_mirror_view(m_pass.ball_pairs);
    auto bw = Kokkos::create_mirror_view(m_pass.wall_pairs);
    // Pairs no ball can form (wall-wall, a material no ball has) keep default parameters: a
    // single-law pass may not know their law, a law with parameters of its own has none there.
    const auto is_ball = [&](int m) {
      return std::binary_search(ball_materials.begin(), ball_materials.end(), m);
    };
    const auto formed = [&](int a, int b, bool mixed) {
      return is_ball(b) && (model.law_between(a, b) == law || mixed);
    };
    for (int a = 0; a < nm; ++a)
      for (int b = 0; b < nm; ++b)
        if (is_ball(a) && formed(a, b, std::is_same_v<Law, AnyLaw>))
          bb(a, b) = pair_parameters<Law>(model, a, b, false);
    for (int w = 0; w < nw; ++w)
      for (int b = 0; b < nm; ++b)
        if (formed(walls[w].material, b, std::is_same_v<WallLaw, AnyLaw>))
          bw(w, b) = pair_parameters<WallLaw>(model, walls[w].material, b, true);
    Kokkos::deep_copy(m_pass.ball_pairs, bb);
    m_pass.ball_material = ball_materials.size() == 1 ? ball_materials.front() : -1;
    Kokkos::deep_copy(m_pass.wall_pairs, bw);
  }
  int state_size() const override { return Law::state_size; }
  int wall_state_size() const override { return WallLaw::state_size; }
  bool bonds() const override { return law_bonds<Law>; }
  bool has_moment() const override { return law_has_moment<Law>; }
  int create_bonds(Engine& e) const override {
    return dem::create_bonds<Law>(e.list, e.balls, e.box, e.bonding_gap, m_pass.ball_pairs);
  }
  CycleMotion run(const Engine& e) const override {
    return m_pass.run(e.balls, e.list, e.wall_contacts, e.walls, e.box, e.motion, e.bond_log);
  }
  math::Vec3 shear_force(const double* state, ContactLaw law) const override {
    if constexpr (std::is_same_v<Law, AnyLaw>)
      return AnyLaw::shear_force(state, static_cast<int>(law));
    else
      return shear_force_of<Law>(Law::load(state));
  }

private:
  ForcePass<Law, WallLaw> m_pass;
};

// The laws of every pair the balls can form with each other, and with the walls too when
// `with_walls`.
std::vector<ContactLaw> laws_in_use(const Model& model, const std::vector<int>& ball_materials,
                                    bool with_walls) {
  std::vector<ContactLaw> laws;
  const auto add = [&](int a, int b) {
    const ContactLaw law = model.law_between(a, b);
    if (std::find(laws.begin(), laws.end(), law) == laws.end()) laws.push_back(law);
  };
  for (int a : ball_materials) {
    for (int b : ball_materials)
      add(a, b);
    if (with_walls)
      for (const Wall& w : model.walls)
        add(w.material, a);
  }
  if (laws.empty()) laws.push_back(model.law);
  return laws;
}

// The pass of law number I of AnyLaw between the balls; WallLaw: that law too, or AnyLaw.
template <class WallLaw, int I>
std::unique_ptr<LawPass> single_law_pass(ContactLaw law, const Model& model,
                                         const std::vector<WallGeometry>& walls,
                                         const std::vector<int>& ball_materials) {
  if constexpr (I + 1 < AnyLaw::law_count) {
    if (static_cast<int>(law) != I)
      return single_law_pass<WallLaw, I + 1>(law, model, walls, ball_materials);
  }
  using Law = AnyLaw::LawAt<I>;
  using Walls = std::conditional_t<std::is_same_v<WallLaw, AnyLaw>, AnyLaw, Law>;
  return std::make_unique<LawPassOf<Law, Walls>>(model, walls, law, ball_materials);
}

} // namespace

std::unique_ptr<LawPass> make_law_pass(const Model& model, const std::vector<WallGeometry>& walls,
                                       const std::vector<int>& ball_materials) {
  const std::vector<ContactLaw> laws = laws_in_use(model, ball_materials, true);
  if (laws.size() == 1) return single_law_pass<void, 0>(laws.front(), model, walls, ball_materials);
  // Balls under one law, walls under others: the balls' own pair pass, only the walls mixed (the
  // pair pass of AnyLaw ran at a quarter of Burger's own: docs/decisions.md).
  const std::vector<ContactLaw> between_balls = laws_in_use(model, ball_materials, false);
  if (between_balls.size() == 1)
    return single_law_pass<AnyLaw, 0>(between_balls.front(), model, walls, ball_materials);
  return std::make_unique<LawPassOf<AnyLaw>>(model, walls, laws.front(), ball_materials);
}

WallContacts allocate_wall_contacts(int n, int walls, int state_size) {
  WallContacts w;
  w.state = StateView("mixdem::Engine::wall_state", n, walls * state_size);
  w.force = decltype(w.force)("mixdem::Engine::wall_force", n, walls * 3);
  w.active = decltype(w.active)("mixdem::Engine::wall_active", n, walls);
  return w;
}

void Engine::rebuild() {
  const int n = size();
  // Periodic axes: bring centres back into the box (distances use minimum images anyway).
  const MotionParams p = motion;
  const auto position = balls.position;
  Kokkos::parallel_for(
      "mixdem::Engine::rebuild::wrap", StaticRange(0, n), KOKKOS_LAMBDA(int i) {
        for (int k = 0; k < 3; ++k)
          if (p.periodic[k]) {
            const double length = p.upper[k] - p.lower[k];
            position(i, k) -= length * std::floor((position(i, k) - p.lower[k]) / length);
          }
      });
  // Reorder by cell, then rebuild bins and the list in the new order.
  GridSearch finest{};
  finest.levels = LevelView("mixdem::Engine::rebuild::finest", 1);
  Kokkos::deep_copy(finest.levels, plan.levels.front());
  finest.geometry = plan.geometry;
  const GridLevel& g0 = plan.levels.front();
  const IndexView old_of_new =
      spatial_order(finest, g0.cells[0] * g0.cells[1] * g0.cells[2], balls);
  const IndexView old_tag = balls.tag;
  BallViews b = balls;
  b.position = permuted(balls.position, old_of_new);
  b.velocity = permuted(balls.velocity, old_of_new);
  b.angular_velocity = permuted(balls.angular_velocity, old_of_new);
  b.force = permuted(balls.force, old_of_new);
  b.moment = permuted(balls.moment, old_of_new);
  b.radius = permuted(balls.radius, old_of_new);
  b.mass = permuted(balls.mass, old_of_new);
  b.inertial_mass = permuted(balls.inertial_mass, old_of_new);
  b.inertia = permuted(balls.inertia, old_of_new);
  b.material = permuted(balls.material, old_of_new);
  b.fixity = permuted(balls.fixity, old_of_new);
  b.tag = permuted(balls.tag, old_of_new);
  b.level = permuted(balls.level, old_of_new);
  b.clump = permuted(balls.clump, old_of_new);
  b.user_id = permuted(balls.user_id, old_of_new);
  b.contact_force_sum = permuted(balls.contact_force_sum, old_of_new);
  b.contact_force_max = permuted(balls.contact_force_max, old_of_new);
  b.contact_count = permuted(balls.contact_count, old_of_new);
  b.position_at_build = Vec3View("mixdem::Engine::position_at_build", n);
  Kokkos::deep_copy(b.position_at_build, b.position);
  balls = b;
  wall_contacts.state = permuted(wall_contacts.state, old_of_new);
  wall_contacts.force = permuted(wall_contacts.force, old_of_new);
  wall_contacts.active = permuted(wall_contacts.active, old_of_new);
  index_balls_by_tag(balls.tag, index_of_tag);
  wrap_clump_centres(clumps, p);

  NeighborList fresh;
  builder.build(balls, fresh, law->state_size());
  if (list.offsets.extent(0) == static_cast<std::size_t>(n + 1)) {
    transfer_history(list, old_tag, fresh, balls.tag, old_of_new);
    if (law->bonds()) bonds_lost += count_bonds(list) - count_bonds(fresh);
  }
  list = fresh;
  if (law->bonds() && !bonds_created) {
    bonds_made = law->create_bonds(*this);
    bonds_created = true;
    bond_log = allocate_bond_break_log(static_cast<int>(std::max(1L, bonds_made)));
  }
  wall_points_at_build.clear(); // derive_list_data records the walls where they are now
  derive_list_data();
  ++builds;
  need_rebuild = false;
}

void Engine::step(bool record) {
  if (need_rebuild) rebuild();
  motion.record = record || clumps.size() > 0 ? 1 : 0;
  // A list restored from a checkpoint carries no derived data.
  if (list.offsets.extent(0) > 0 &&
      (list.cross_slot.extent(0) != list.owned_entry.extent(0) || list.blocks == 0))
    derive_list_data();
  const CycleMotion balls_moved = law->run(*this);
  if (law->bonds()) drain_bond_breaks();
  double worst = balls_moved.displacement2;
  if (clumps.size() > 0)
    worst = std::max(worst, advance_clumps(clumps, balls, index_of_tag, box, motion));
  if (worst >= kFaultFlag) locate_fault();
  need_rebuild = worst > 0.25 * skin * skin; // half the skin, squared
  bool moved = false;
  for (std::size_t w = 0; w < walls_host.size(); ++w) {
    WallGeometry& g = walls_host[w];
    if (math::norm2(g.velocity) > 0.0) moved = true;
    g.point += dt * g.velocity;
    // The wall candidates hold while a wall has moved less than half the skin too.
    if (w < wall_points_at_build.size() &&
        math::norm2(g.point - wall_points_at_build[w]) > 0.25 * skin * skin)
      need_rebuild = true;
  }
  if (moved) {
    auto host = Kokkos::create_mirror_view(walls);
    for (std::size_t w = 0; w < walls_host.size(); ++w)
      host(w) = walls_host[w];
    Kokkos::deep_copy(walls, host);
  }
  if (!need_rebuild) plan_walk(dt * std::sqrt(balls_moved.speed2));
  ++cycle;
  time += dt;
}

void Engine::plan_walk(double travel) {
  // A pebble moves with its clump's rotation too, not by dt times its own speed (clump_pass.hpp).
  if (!walk_filter || clumps.size() > 0) return;
  const WalkPlan next = walk_policy.after_cycle(travel, skin);
  if (next.action == WalkPlan::Filter)
    walked_entries = filter_walk(list, balls, box, 2.0 * next.shift);
  if (next.action == WalkPlan::Whole) unwalk_filter();
}

void Engine::unwalk_filter() {
  unfilter_walk(list);
  walked_entries = static_cast<int>(list.owned_entry.extent(0));
}

void Engine::derive_list_data() {
  list.moments = law->has_moment(); // a restored list too
  assign_pair_blocks(list, balls.tag);
  walk_policy.built();
  walked_entries = static_cast<int>(list.owned_entry.extent(0));
  // Candidates from the positions of the last build, so a list restored from a checkpoint gets
  // the masks the uninterrupted run had. A build records the walls where they are (so does a
  // checkpoint older than the record of the wall points).
  if (wall_points_at_build.size() != walls_host.size()) {
    wall_points_at_build.clear();
    for (const WallGeometry& w : walls_host)
      wall_points_at_build.push_back(w.point);
  }
  WallView at_build("mixdem::Engine::walls_at_build", walls_host.size());
  auto host = Kokkos::create_mirror_view(at_build);
  for (std::size_t w = 0; w < walls_host.size(); ++w) {
    host(w) = walls_host[w];
    host(w).point = wall_points_at_build[w];
  }
  Kokkos::deep_copy(at_build, host);
  BallViews built = balls;
  built.position = balls.position_at_build;
  list.wall_candidates = mark_wall_candidates(built, at_build, wall_contacts, skin);
}

void Engine::drain_bond_breaks() {
  int appended = 0;
  Kokkos::deep_copy(appended, bond_log.count);
  if (appended == 0) return;
  // The log holds one row per bond made: every bond can break once.
  const int kept = std::min<int>(appended, static_cast<int>(bond_log.rows.extent(0)));
  auto rows = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), bond_log.rows);
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), balls.user_id);
  auto index = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), index_of_tag);
  std::vector<BondBreak> now;
  for (int r = 0; r < kept; ++r) {
    BondBreak b;
    b.cycle = cycle + 1;
    b.time = time + dt;
    b.id_a = id(index(static_cast<int>(rows(r, kBreakTagA))));
    b.id_b = id(index(static_cast<int>(rows(r, kBreakTagB))));
    b.point = {rows(r, kBreakX), rows(r, kBreakY), rows(r, kBreakZ)};
    now.push_back(b);
  }
  // The pass appends in schedule order; by ids the record is the same for any thread count.
  std::sort(now.begin(), now.end(), [](const BondBreak& a, const BondBreak& b) {
    return a.id_a != b.id_a ? a.id_a < b.id_a : a.id_b < b.id_b;
  });
  bond_breaks.insert(bond_breaks.end(), now.begin(), now.end());
  Kokkos::deep_copy(bond_log.count, 0);
}

void Engine::locate_fault() const {
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), balls.position);
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), balls.user_id);
  auto tag = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), balls.tag);
  // Report the faulty ball with the lowest construction index, whatever the internal order.
  int worst = -1;
  for (int i = 0; i < size(); ++i) {
    const math::Vec3 xi{x(i, 0), x(i, 1), x(i, 2)};
    if (ball_fault(xi, motion) && (worst < 0 || tag(i) < tag(worst))) worst = i;
  }
  if (worst < 0) worst = 0;
  const math::Vec3 xw{x(worst, 0), x(worst, 1), x(worst, 2)};
  const bool finite = std::isfinite(xw.x) && std::isfinite(xw.y) && std::isfinite(xw.z);
  throw SimulationFault(
      fmt::format(
          "ball {} at cycle {}: {}", id(worst), cycle + 1,
          finite ? fmt::format("left the domain at ({:.6g}, {:.6g}, {:.6g}) m", xw.x, xw.y, xw.z)
                 : std::string("position is not finite (NaN or overflow; time step "
                               "too large or overlaps too deep)")),
      cycle + 1, id(worst));
}

} // namespace mixdem::dem
