#include "host/dem/simulation.hpp"

#include "host/dem/clump_setup.hpp"
#include "host/dem/contact_stiffness.hpp"
#include "host/dem/energy_audit.hpp"
#include "host/dem/engine.hpp"
#include "host/dem/kokkos_session.hpp"
#include "host/dem/pair_law_coverage.hpp"
#include "kokkos_kernels/clump/clump_pass.hpp"
#include "math/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace mixdem::dem {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Neighbour skin as a fraction of the smallest radius: large enough that a settling bed rebuilds
// every few hundred cycles, small enough that fines do not collect dozens of non-touching
// neighbours (bench/dem_bench.cpp measures the trade-off).
constexpr double kSkinFraction = 0.3;

void validate_material(const Material& m, std::size_t index) {
  const std::string field = fmt::format("materials[{}]", index);
  if (!(m.density > 0.0))
    throw InputError(field + ".density", fmt::format("must be > 0, got {}", m.density));
  if (!(m.young_modulus > 0.0))
    throw InputError(field + ".young_modulus", fmt::format("must be > 0, got {}", m.young_modulus));
  if (!(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5))
    throw InputError(field + ".poisson_ratio",
                     fmt::format("must lie in (-1, 0.5), got {}", m.poisson_ratio));
  if (!(m.friction >= 0.0))
    throw InputError(field + ".friction", fmt::format("must be >= 0, got {}", m.friction));
  if (!(m.normal_damping_ratio >= 0.0 && m.normal_damping_ratio < 1.0))
    throw InputError(field + ".normal_damping_ratio",
                     fmt::format("must lie in [0, 1), got {}", m.normal_damping_ratio));
  if (!(m.shear_damping_ratio >= 0.0 && m.shear_damping_ratio < 1.0))
    throw InputError(field + ".shear_damping_ratio",
                     fmt::format("must lie in [0, 1), got {}", m.shear_damping_ratio));
}

WallGeometry wall_geometry(const Wall& w, std::size_t index) {
  const std::string field = fmt::format("walls[{}]", index);
  if (!(math::norm(w.normal) > 0.0)) throw InputError(field + ".normal", "must not be zero");
  WallGeometry g;
  g.point = w.point;
  g.normal = math::normalized(w.normal);
  g.velocity = w.velocity;
  g.material = w.material;
  if (w.u_axis) {
    math::Vec3 u = *w.u_axis - math::dot(*w.u_axis, g.normal) * g.normal;
    if (!(math::norm(u) > 0.0))
      throw InputError(field + ".u_axis", "must not be parallel to the normal");
    if (!(w.half_u > 0.0 && w.half_v > 0.0))
      throw InputError(field + ".half_u", fmt::format("rectangle half extents must be > 0, got "
                                                      "{} and {}",
                                                      w.half_u, w.half_v));
    g.u = math::normalized(u);
    g.v = math::cross(g.normal, g.u);
    g.half_u = w.half_u;
    g.half_v = w.half_v;
    g.finite = 1;
  }
  return g;
}

// PairLaw::bonding_gap by material pair (both orders), -1 where the pair makes no bonds.
GapTable bonding_gap_table(const Model& model) {
  const int nm = static_cast<int>(model.materials.size());
  GapTable gap("mixdem::Engine::bonding_gap", nm, nm);
  auto host = Kokkos::create_mirror_view(gap);
  Kokkos::deep_copy(host, -1.0);
  for (const PairLaw& p : model.pair_laws) {
    host(p.material_a, p.material_b) = p.bonding_gap;
    host(p.material_b, p.material_a) = p.bonding_gap;
  }
  Kokkos::deep_copy(gap, host);
  return gap;
}

template <class V> auto host_copy(const V& v) {
  return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
}

// Critical time step per ball and for the run (seed 4.1); sets dt_critical and dt from the
// engine's model. An explicit model time step above the critical one is refused. A pebble
// (clump_of_ball >= 0) takes its clump's step (clump_setup.hpp), so clumps, not their pebbles
// as free spheres, bound the step and set their density scaling.
struct BodySteps {
  std::vector<double> ball, clump;
};
BodySteps derive_time_step(Engine& e, const std::vector<double>& radius,
                           const std::vector<int>& material,
                           const std::vector<int>& clump_of_ball) {
  const Model& model = e.model;
  double wall_modulus = 0.0, wall_poisson = 0.0;
  for (const Wall& w : model.walls)
    if (model.materials[w.material].young_modulus > wall_modulus) {
      wall_modulus = model.materials[w.material].young_modulus;
      wall_poisson = model.materials[w.material].poisson_ratio;
    }
  BodySteps steps;
  steps.clump = clump_critical_time_steps(model, e.clump_bodies, wall_modulus, wall_poisson);
  std::vector<double>& ball_dt = steps.ball;
  ball_dt.resize(radius.size());
  double dt_min = std::numeric_limits<double>::infinity(), dt_max = 0.0;
  for (std::size_t i = 0; i < radius.size(); ++i) {
    if (clump_of_ball[i] >= 0) {
      ball_dt[i] = steps.clump[clump_of_ball[i]];
      continue;
    }
    ball_dt[i] = ball_critical_time_step(model, material[i], radius[i], wall_modulus, wall_poisson);
    dt_min = std::min(dt_min, ball_dt[i]);
    dt_max = std::max(dt_max, ball_dt[i]);
  }
  for (double dt : steps.clump) {
    dt_min = std::min(dt_min, dt);
    dt_max = std::max(dt_max, dt);
  }
  // Density scaling: every ball's inertia grows until its own critical step equals the largest
  // ball's; gravity still acts on the true mass, so forces are right but time is not physical.
  e.physical_time = !model.density_scaling;
  e.dt_critical = model.density_scaling ? dt_max : dt_min;
  e.dt_largest_ball = dt_max;
  if (model.time_step) {
    if (!(*model.time_step > 0.0))
      throw InputError("time_step", fmt::format("must be > 0, got {} s", *model.time_step));
    if (*model.time_step > e.dt_critical)
      throw InputError("time_step", fmt::format("{:.6g} s exceeds the critical time step {:.6g} s",
                                                *model.time_step, e.dt_critical));
    e.dt = *model.time_step;
  } else {
    e.dt = model.time_step_safety * e.dt_critical;
  }
  e.motion.dt = e.dt;
  return steps;
}

// Over the balls' contacts (walls included). A free function, not a private member: CUDA
// forbids extended lambdas in private member functions.
double largest_contact_force(const BallViews& b) {
  double largest = 0.0;
  Kokkos::parallel_reduce(
      "mixdem::Simulation::contact_max", StaticRange(0, b.size()),
      KOKKOS_LAMBDA(int i, double& c) {
        c = b.contact_force_max(i) > c ? b.contact_force_max(i) : c;
      },
      Kokkos::Max<double>(largest));
  return largest;
}

} // namespace

Simulation::Simulation(std::unique_ptr<Engine> engine) : m_engine(std::move(engine)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

Simulation::Simulation(const Model& model, const ParticleSet& input)
    : m_engine(std::make_unique<Engine>()) {
  ensure_kokkos_initialized();
  Engine& e = *m_engine;
  e.model = model;
  if (input.id.size() != input.size() || input.position.size() != input.size() ||
      input.velocity.size() != input.size() || input.angular_velocity.size() != input.size() ||
      input.material.size() != input.size())
    throw InputError("particles", "columns differ in length");
  // Free balls first, then the clumps' pebbles (tags in this order).
  const ParticleSet particles = with_pebbles(model, input);
  e.clump_bodies = particles.clumps;
  const std::size_t n = particles.size();
  if (n == 0) throw InputError("particles", "no balls to simulate");
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max() / 64))
    throw InputError("particles", fmt::format("{} balls exceed the engine's index range", n));
  if (model.materials.empty()) throw InputError("materials", "at least one material is needed");
  for (std::size_t m = 0; m < model.materials.size(); ++m)
    validate_material(model.materials[m], m);
  if (!(model.local_damping >= 0.0 && model.local_damping < 1.0))
    throw InputError("local_damping",
                     fmt::format("must lie in [0, 1), got {}", model.local_damping));
  if (!(model.time_step_safety > 0.0 && model.time_step_safety <= 1.0))
    throw InputError("time_step_safety",
                     fmt::format("must lie in (0, 1], got {}", model.time_step_safety));
  if (model.contact_stiffness_scaling && !model.density_scaling)
    throw InputError("density_scaling_from", "contact_stiffness needs density scaling");
  // The clump pass moves a clump with the inertia of its body (clump/clump_pass.hpp), not from
  // its pebbles' contacts, so the two would mix two scalings in one bed.
  if (model.contact_stiffness_scaling && !input.clumps.empty())
    throw InputError("density_scaling_from",
                     "contact_stiffness is not available with clumps (they keep the Rayleigh "
                     "scaling)");
  const int nm = static_cast<int>(model.materials.size());
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = particles.radius[i];
    if (!(r > 0.0) || !std::isfinite(r))
      throw InputError(fmt::format("particles[{}].radius", i),
                       fmt::format("must be > 0, got {} (ball id {})", r, particles.id[i]));
    if (particles.material[i] < 0 || particles.material[i] >= nm)
      throw InputError(
          fmt::format("particles[{}].material", i),
          fmt::format("no material {} (ball id {})", particles.material[i], particles.id[i]));
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
  }
  for (std::size_t w = 0; w < model.walls.size(); ++w) {
    if (model.walls[w].material < 0 || model.walls[w].material >= nm)
      throw InputError(fmt::format("walls[{}].material", w),
                       fmt::format("no material {}", model.walls[w].material));
    e.walls_host.push_back(wall_geometry(model.walls[w], w));
  }
  e.skin = kSkinFraction * r_min;

  // Domain: as given, or (all zero) the particles' bounding box grown by two largest diameters.
  double lower[3], upper[3];
  const bool given = math::norm2(model.domain_max - model.domain_min) > 0.0;
  for (int k = 0; k < 3; ++k) {
    if (given) {
      lower[k] = model.domain_min[k];
      upper[k] = model.domain_max[k];
      if (!(upper[k] > lower[k]))
        throw InputError("domain", fmt::format("domain_max must exceed domain_min on axis {}", k));
    } else {
      if (model.periodic[k])
        throw InputError("domain", "a periodic axis needs domain_min and domain_max");
      lower[k] = upper[k] = particles.position[0][k];
      for (const math::Vec3& x : particles.position) {
        lower[k] = std::min(lower[k], x[k]);
        upper[k] = std::max(upper[k], x[k]);
      }
      lower[k] -= 4.0 * r_max;
      upper[k] += 4.0 * r_max;
    }
    if (model.periodic[k]) {
      e.box.length[k] = upper[k] - lower[k];
      if (e.box.length[k] <= 2.0 * (2.0 * r_max + e.skin))
        throw InputError("domain", fmt::format("periodic length {} m on axis {} must exceed twice "
                                               "the neighbour cutoff {} m",
                                               e.box.length[k], k, 2.0 * r_max + e.skin));
    }
    e.motion.lower[k] = lower[k];
    e.motion.upper[k] = upper[k];
    e.motion.periodic[k] = model.periodic[k] ? 1 : 0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const math::Vec3& x = particles.position[i];
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(x[k]) || (!model.periodic[k] && (x[k] < lower[k] || x[k] > upper[k])))
        throw InputError(fmt::format("particles[{}].position", i),
                         fmt::format("ball id {} at ({}, {}, {}) m lies outside the domain",
                                     particles.id[i], x.x, x.y, x.z));
  }

  for (int m : particles.material)
    e.ball_materials.push_back(m);
  for (const ClumpBody& c : particles.clumps)
    e.ball_materials.push_back(c.material);
  std::sort(e.ball_materials.begin(), e.ball_materials.end());
  e.ball_materials.erase(std::unique(e.ball_materials.begin(), e.ball_materials.end()),
                         e.ball_materials.end());
  require_pair_law_parameters(model, e.ball_materials);

  const BodySteps steps =
      derive_time_step(e, particles.radius, particles.material, particles.clump);
  const std::vector<double>& ball_dt = steps.ball;
  e.motion.dt = e.dt;
  e.motion.gravity = model.gravity;
  e.motion.local_damping = model.local_damping;
  e.motion.contact_inertia = model.contact_stiffness_scaling ? 1 : 0;

  e.plan = plan_levels(particles.radius, lower, upper, model.periodic, e.skin);
  e.builder = NeighborBuilder(e.plan, e.box);
  e.law = make_law_pass(model, e.walls_host, e.ball_materials);
  e.bonding_gap = bonding_gap_table(model);

  const int nb = static_cast<int>(n);
  e.balls = allocate_balls(nb);
  e.wall_contacts =
      allocate_wall_contacts(nb, static_cast<int>(e.walls_host.size()), e.law->wall_state_size());
  e.walls = WallView("mixdem::Engine::walls", e.walls_host.size());
  {
    auto host = Kokkos::create_mirror_view(e.walls);
    for (std::size_t w = 0; w < e.walls_host.size(); ++w)
      host(w) = e.walls_host[w];
    Kokkos::deep_copy(e.walls, host);
  }
  auto x = Kokkos::create_mirror_view(e.balls.position);
  auto v = Kokkos::create_mirror_view(e.balls.velocity);
  auto w = Kokkos::create_mirror_view(e.balls.angular_velocity);
  auto r = Kokkos::create_mirror_view(e.balls.radius);
  auto mass = Kokkos::create_mirror_view(e.balls.mass);
  auto inertial = Kokkos::create_mirror_view(e.balls.inertial_mass);
  auto inertia = Kokkos::create_mirror_view(e.balls.inertia);
  auto mat = Kokkos::create_mirror_view(e.balls.material);
  auto tag = Kokkos::create_mirror_view(e.balls.tag);
  auto level = Kokkos::create_mirror_view(e.balls.level);
  auto id = Kokkos::create_mirror_view(e.balls.user_id);
  auto fixity = Kokkos::create_mirror_view(e.balls.fixity);
  auto clump = Kokkos::create_mirror_view(e.balls.clump);
  std::vector<double> clump_mass_of(particles.clumps.size());
  for (std::size_t k = 0; k < particles.clumps.size(); ++k)
    clump_mass_of[k] = clump_mass(model, particles.clumps[k]);
  int first_pebble = nb;
  for (int i = 0; i < nb; ++i) {
    for (int k = 0; k < 3; ++k) {
      x(i, k) = particles.position[i][k];
      v(i, k) = particles.velocity[i][k];
      w(i, k) = particles.angular_velocity[i][k];
    }
    const double ri = particles.radius[i];
    r(i) = ri;
    mass(i) = model.materials[particles.material[i]].density * 4.0 / 3.0 * kPi * ri * ri * ri;
    // A pebble carries its clump's mass: contact damping then sees the body that moves.
    clump(i) = particles.clump[i];
    fixity(i) = clump(i) >= 0 ? (FixedTranslation | FixedRotation | ClumpPebble) : FreeMotion;
    if (clump(i) >= 0) {
      mass(i) = clump_mass_of[clump(i)];
      first_pebble = std::min(first_pebble, i);
    }
    inertial(i) = inertia_scale(e, ball_dt[i]) * mass(i);
    inertia(i) = 0.4 * inertial(i) * ri * ri;
    mat(i) = particles.material[i];
    tag(i) = i;
    level(i) = e.plan.level_of_ball[i];
    id(i) = particles.id[i];
  }
  Kokkos::deep_copy(e.balls.position, x);
  Kokkos::deep_copy(e.balls.velocity, v);
  Kokkos::deep_copy(e.balls.angular_velocity, w);
  Kokkos::deep_copy(e.balls.radius, r);
  Kokkos::deep_copy(e.balls.mass, mass);
  Kokkos::deep_copy(e.balls.inertial_mass, inertial);
  Kokkos::deep_copy(e.balls.inertia, inertia);
  Kokkos::deep_copy(e.balls.material, mat);
  Kokkos::deep_copy(e.balls.tag, tag);
  Kokkos::deep_copy(e.balls.level, level);
  Kokkos::deep_copy(e.balls.user_id, id);
  Kokkos::deep_copy(e.balls.fixity, fixity);
  Kokkos::deep_copy(e.balls.clump, clump);
  e.index_of_tag = IndexView("mixdem::Engine::index_of_tag", nb);
  index_balls_by_tag(e.balls.tag, e.index_of_tag);
  upload_clumps(e, particles.clumps, first_pebble, steps.clump);
  e.need_rebuild = true;
}

double Simulation::time_step() const {
  return m_engine->dt;
}
double Simulation::critical_time_step() const {
  return m_engine->dt_critical;
}
long Simulation::cycle_count() const {
  return m_engine->cycle;
}
double Simulation::time() const {
  return m_engine->time;
}
const Model& Simulation::model() const {
  return m_engine->model;
}
bool Simulation::physical_time() const {
  return m_engine->physical_time;
}
void Simulation::request_rebuild() {
  m_engine->need_rebuild = true;
}
long Simulation::neighbor_builds() const {
  return m_engine->builds;
}

long Simulation::neighbor_entries() const {
  return m_engine->list.entries();
}
long Simulation::walked_pairs() const {
  return m_engine->walked_entries;
}
void Simulation::set_walk_filter(bool on) {
  m_engine->walk_filter = on;
  if (m_engine->list.blocks > 0) m_engine->unwalk_filter();
  m_engine->walk_policy.built();
}

void Simulation::cycle(long n) {
  // Forces and contact statistics are read only between calls: the last cycle records them.
  for (long c = 0; c < n; ++c)
    m_engine->step(c == n - 1);
  Kokkos::fence();
}

void Simulation::set_material(int index, const Material& material) {
  Engine& e = *m_engine;
  if (index < 0 || index >= static_cast<int>(e.model.materials.size()))
    throw InputError("material", fmt::format("no material {} (the model has {})", index,
                                             e.model.materials.size()));
  validate_material(material, static_cast<std::size_t>(index));
  const Model before = e.model;
  e.model.materials[index] = material;
  auto radius = host_copy(e.balls.radius);
  auto mat = host_copy(e.balls.material);
  auto mass = host_copy(e.balls.mass);
  auto clump = host_copy(e.balls.clump);
  std::vector<double> r(radius.extent(0));
  std::vector<int> m(radius.extent(0)), c(radius.extent(0));
  for (std::size_t i = 0; i < r.size(); ++i) {
    r[i] = radius(i);
    m[i] = mat(i);
    c[i] = clump(i);
  }
  BodySteps steps;
  try {
    steps = derive_time_step(e, r, m, c);
  } catch (...) {
    e.model = before;
    derive_time_step(e, r, m, c);
    throw;
  }
  const std::vector<double>& ball_dt = steps.ball;
  rescale_clump_inertia(e, steps.clump);
  e.law = make_law_pass(e.model, e.walls_host, e.ball_materials);
  auto inertial = Kokkos::create_mirror_view(e.balls.inertial_mass);
  auto inertia = Kokkos::create_mirror_view(e.balls.inertia);
  const std::vector<ClumpBody>& bodies = e.clump_bodies;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (c[i] >= 0) mass(i) = clump_mass(e.model, bodies[c[i]]); // density may have changed
    inertial(i) = inertia_scale(e, ball_dt[i]) * mass(i);
    inertia(i) = 0.4 * inertial(i) * r[i] * r[i];
  }
  Kokkos::deep_copy(e.balls.mass, mass);
  Kokkos::deep_copy(e.balls.inertial_mass, inertial);
  Kokkos::deep_copy(e.balls.inertia, inertia);
}

void Simulation::fix_particle(std::int64_t user_id, bool translation, bool rotation) {
  auto id = host_copy(m_engine->balls.user_id);
  auto fix = host_copy(m_engine->balls.fixity);
  bool found = false;
  for (std::size_t i = 0; i < id.extent(0); ++i)
    if (id(i) == user_id) {
      if (fix(i) & ClumpPebble)
        throw InputError(
            "fix_particle",
            fmt::format("ball {} is a clump's pebble; it moves with its clump", user_id));
      fix(i) = (translation ? FixedTranslation : 0) | (rotation ? FixedRotation : 0);
      found = true;
    }
  if (!found) throw InputError("fix_particle", fmt::format("no ball with id {}", user_id));
  Kokkos::deep_copy(m_engine->balls.fixity, fix);
}

void Simulation::set_local_damping(double alpha) {
  if (!(alpha >= 0.0 && alpha < 1.0))
    throw InputError("local_damping", fmt::format("must lie in [0, 1), got {}", alpha));
  m_engine->motion.local_damping = alpha;
}

void Simulation::set_weight_scaling(double s) {
  Engine& e = *m_engine;
  if (!(s >= 0.0 && s <= 1.0))
    throw InputError("weight_scaling", fmt::format("must lie in [0, 1], got {}", s));
  if (s > 0.0 && !e.model.density_scaling)
    throw InputError("weight_scaling", "needs density scaling (without it the inertial mass is "
                                       "the true mass)");
  if (s > 0.0 && e.clumps.size() > 0)
    throw InputError("weight_scaling", "not available with clumps (they keep true weights)");
  e.motion.weight_scaling = s;
}

double Simulation::local_damping() const {
  return m_engine->motion.local_damping;
}
double Simulation::weight_scaling() const {
  return m_engine->motion.weight_scaling;
}

void Simulation::set_wall_velocity(std::size_t wall, const math::Vec3& velocity) {
  Engine& e = *m_engine;
  if (wall >= e.walls_host.size())
    throw InputError("wall",
                     fmt::format("no wall {} (the model has {})", wall, e.walls_host.size()));
  e.walls_host[wall].velocity = velocity;
  auto host = Kokkos::create_mirror_view(e.walls);
  for (std::size_t w = 0; w < e.walls_host.size(); ++w)
    host(w) = e.walls_host[w];
  Kokkos::deep_copy(e.walls, host);
}

std::vector<Wall> Simulation::walls() const {
  std::vector<Wall> out = m_engine->model.walls;
  for (std::size_t w = 0; w < out.size(); ++w) {
    out[w].point = m_engine->walls_host[w].point;
    out[w].velocity = m_engine->walls_host[w].velocity;
  }
  return out;
}

ParticleSet Simulation::particles() const {
  const Engine& e = *m_engine;
  auto x = host_copy(e.balls.position);
  auto v = host_copy(e.balls.velocity);
  auto w = host_copy(e.balls.angular_velocity);
  auto r = host_copy(e.balls.radius);
  auto mat = host_copy(e.balls.material);
  auto tag = host_copy(e.balls.tag);
  auto id = host_copy(e.balls.user_id);
  auto clump = host_copy(e.balls.clump);
  const int n = e.size();
  ParticleSet out;
  out.resize(n);
  out.clumps = download_clumps(e);
  for (int i = 0; i < n; ++i) {
    const int t = tag(i);
    out.id[t] = id(i);
    out.position[t] = {x(i, 0), x(i, 1), x(i, 2)};
    out.velocity[t] = {v(i, 0), v(i, 1), v(i, 2)};
    out.angular_velocity[t] = {w(i, 0), w(i, 1), w(i, 2)};
    out.radius[t] = r(i);
    out.material[t] = mat(i);
    out.clump[t] = clump(i);
  }
  return out;
}

std::vector<ClumpBody> Simulation::clumps() const {
  return download_clumps(*m_engine);
}

std::vector<ContactRecord> Simulation::contacts() const {
  const Engine& e = *m_engine;
  auto x = host_copy(e.balls.position);
  auto r = host_copy(e.balls.radius);
  auto id = host_copy(e.balls.user_id);
  auto material = host_copy(e.balls.material);
  auto owned_start = host_copy(e.list.owned_start);
  auto partner = host_copy(e.list.owned_partner);
  auto active = host_copy(e.list.active);
  auto state = host_copy(e.list.state);
  auto normal_force = host_copy(e.list.normal_force);
  auto wall_active = host_copy(e.wall_contacts.active);
  auto wall_force = host_copy(e.wall_contacts.force);
  std::vector<ContactRecord> out;
  const int n = e.size();
  const bool listed = owned_start.extent(0) == static_cast<std::size_t>(n + 1);
  for (int i = 0; i < n; ++i) {
    const math::Vec3 xi{x(i, 0), x(i, 1), x(i, 2)};
    // Each contact once, from its canonical a (the owner); no list before the first cycle.
    const int owned_end = listed ? owned_start(i + 1) : 0;
    for (int k = listed ? owned_start(i) : 0; k < owned_end; ++k) {
      const int j = partner(k);
      if (!active(k)) continue;
      const math::Vec3 d = e.box.minimum_image(math::Vec3{x(j, 0), x(j, 1), x(j, 2)} - xi);
      const double dist = math::norm(d);
      ContactRecord c;
      c.id_a = id(i);
      c.id_b = id(j);
      c.normal = d / dist;
      c.overlap = r(i) + r(j) - dist;
      c.point = xi + (r(i) - 0.5 * c.overlap) * c.normal;
      // The law's force acts on b; the record gives the force on a.
      const ContactLaw law = e.model.law_between(material(i), material(j));
      c.force = -(normal_force(k) * c.normal + e.law->shear_force(&state(k, 0), law));
      out.push_back(c);
    }
    for (std::size_t w = 0; w < e.walls_host.size(); ++w) {
      if (!wall_active(i, w)) continue;
      const WallTouch touch = wall_touch(e.walls_host[w], xi, r(i));
      ContactRecord c;
      c.id_a = id(i);
      c.id_b = -1 - static_cast<std::int64_t>(w);
      c.normal = -touch.normal; // from the ball towards the wall
      c.overlap = touch.overlap;
      c.point = xi + (r(i) - 0.5 * c.overlap) * c.normal;
      c.force = {wall_force(i, 3 * w), wall_force(i, 3 * w + 1), wall_force(i, 3 * w + 2)};
      out.push_back(c);
    }
  }
  return out;
}

BondCounts Simulation::bond_counts() const {
  const Engine& e = *m_engine;
  BondCounts c;
  c.made = e.bonds_made;
  c.intact = e.list.bonded.extent(0) > 0 ? count_bonds(e.list) : 0;
  c.broken = static_cast<long>(e.bond_breaks.size());
  c.lost = e.bonds_lost;
  return c;
}

const std::vector<BondBreak>& Simulation::bond_breaks() const {
  return m_engine->bond_breaks;
}

std::size_t Simulation::contact_count() const {
  const Engine& e = *m_engine;
  auto count = host_copy(e.balls.contact_count);
  auto wall_active = host_copy(e.wall_contacts.active);
  long ends = 0, walls = 0;
  for (std::size_t i = 0; i < count.extent(0); ++i) {
    ends += count(i);
    for (std::size_t w = 0; w < wall_active.extent(1); ++w)
      walls += wall_active(i, w);
  }
  // Ball-ball contacts are counted by both balls, ball-wall ones by the ball only.
  return static_cast<std::size_t>((ends - walls) / 2 + walls);
}

std::vector<math::Vec3> Simulation::wall_forces() const {
  const Engine& e = *m_engine;
  auto force = host_copy(e.wall_contacts.force);
  auto tag = host_copy(e.balls.tag);
  const std::size_t nw = e.walls_host.size();
  // Summed in construction order so the total does not depend on the internal ordering.
  std::vector<int> by_tag(tag.extent(0));
  for (std::size_t i = 0; i < tag.extent(0); ++i)
    by_tag[tag(i)] = static_cast<int>(i);
  std::vector<math::Vec3> out(nw);
  for (int i : by_tag)
    for (std::size_t w = 0; w < nw; ++w)
      out[w] -= math::Vec3{force(i, 3 * w), force(i, 3 * w + 1), force(i, 3 * w + 2)};
  return out;
}

double Simulation::kinetic_energy() const {
  const BallViews b = m_engine->balls;
  const bool physical = m_engine->physical_time;
  double energy = 0.0;
  Kokkos::parallel_reduce(
      "mixdem::Simulation::kinetic_energy", StaticRange(0, b.size()),
      KOKKOS_LAMBDA(int i, double& sum) {
        if (b.fixity(i) & ClumpPebble) return; // counted with its clump
        const double r = b.radius(i);
        const double m = physical ? b.mass(i) : b.inertial_mass(i);
        sum += 0.5 * m * math::norm2(load3(b.velocity, i)) +
               0.5 * 0.4 * m * r * r * math::norm2(load3(b.angular_velocity, i));
      },
      energy);
  return energy + clump_kinetic_energy(*m_engine);
}

UnbalancedBall Simulation::most_unbalanced_ball() const {
  const BallViews b = m_engine->balls;
  const math::Vec3 g = m_engine->model.gravity;
  const MotionParams p = m_engine->motion; // the weights the cycle applies
  const auto unbalanced = KOKKOS_LAMBDA(int i) {
    return math::norm(load3(b.force, i) + weight_mass(b.mass(i), b.inertial_mass(i), p) * g);
  };
  // Two deterministic reductions: the largest force, then the lowest construction index (tag)
  // among the balls that have it, whatever the internal order and thread count.
  double largest = -1.0;
  Kokkos::parallel_reduce(
      "mixdem::Simulation::most_unbalanced", StaticRange(0, b.size()),
      KOKKOS_LAMBDA(int i, double& u) {
        if (b.fixity(i) & FixedTranslation) return;
        const double f = unbalanced(i);
        u = f > u ? f : u;
      },
      Kokkos::Max<double>(largest));
  UnbalancedBall out;
  if (largest < 0.0) return out; // no free ball
  int tag = 0;
  Kokkos::parallel_reduce(
      "mixdem::Simulation::most_unbalanced_tag", StaticRange(0, b.size()),
      KOKKOS_LAMBDA(int i, int& t) {
        if (!(b.fixity(i) & FixedTranslation) && unbalanced(i) == largest)
          t = b.tag(i) < t ? b.tag(i) : t;
      },
      Kokkos::Min<int>(tag));
  // Copies of one element, so nothing but that ball leaves the device.
  const auto at = [](const auto& view, int k) {
    return Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(),
                                               Kokkos::subview(view, std::make_pair(k, k + 1)))(0);
  };
  const int i = at(m_engine->index_of_tag, tag);
  const auto x = Kokkos::create_mirror_view_and_copy(
      Kokkos::HostSpace(), Kokkos::subview(b.position, std::make_pair(i, i + 1), Kokkos::ALL));
  out.id = at(b.user_id, i);
  out.radius = at(b.radius, i);
  out.position = math::Vec3{x(0, 0), x(0, 1), x(0, 2)};
  out.contacts = at(b.contact_count, i);
  out.unbalanced_force = largest;
  out.weight = weight_mass(at(b.mass, i), at(b.inertial_mass, i), p) * math::norm(g);
  return out;
}

UnbalancedCensus Simulation::unbalanced_census(double ratio) const {
  const BallViews b = m_engine->balls;
  const math::Vec3 g = m_engine->model.gravity;
  const MotionParams p = m_engine->motion;
  UnbalancedCensus out;
  out.tolerance_force = ratio * largest_contact_force(b);
  const double bound = out.tolerance_force;
  const double gn = math::norm(g);
  long* bins = out.above_by_contacts;
  Kokkos::parallel_reduce(
      "mixdem::Simulation::census", StaticRange(0, b.size()),
      KOKKOS_LAMBDA(int i, long& above, long& c0, long& c1, long& c2, long& c3, long& c4,
                    long& loose) {
        if (b.fixity(i) & FixedTranslation) return;
        const double w = weight_mass(b.mass(i), b.inertial_mass(i), p);
        const double f = math::norm(load3(b.force, i) + w * g);
        if (!(f > bound)) return;
        ++above;
        const int c = b.contact_count(i);
        c0 += c == 0;
        c1 += c == 1;
        c2 += c == 2;
        c3 += c == 3;
        c4 += c >= 4;
        loose += f > 0.5 * w * gn;
      },
      out.above, bins[0], bins[1], bins[2], bins[3], bins[4], out.unsupported);
  return out;
}

double Simulation::unbalanced_ratio(UnbalancedMeasure measure) const {
  const BallViews b = m_engine->balls;
  const math::Vec3 g = m_engine->model.gravity;
  const MotionParams p = m_engine->motion; // a deposition stage may scale the weights
  double unbalanced = 0.0, contact = 0.0;
  long free_balls = 0, ends = 0;
  if (measure == UnbalancedMeasure::Max) {
    Kokkos::parallel_reduce(
        "mixdem::Simulation::unbalanced_max", StaticRange(0, b.size()),
        KOKKOS_LAMBDA(int i, double& u) {
          if (b.fixity(i) & FixedTranslation) return;
          const double w = weight_mass(b.mass(i), b.inertial_mass(i), p);
          const double f = math::norm(load3(b.force, i) + w * g);
          u = f > u ? f : u;
        },
        Kokkos::Max<double>(unbalanced));
    unbalanced = std::max(unbalanced, clump_unbalanced(*m_engine).max);
    contact = largest_contact_force(b);
    return contact > 0.0 ? unbalanced / contact : std::numeric_limits<double>::infinity();
  }
  // The mean contact force over contacts, each counted once: the balls' sums hold each contact
  // once, their counts a ball-ball contact twice (both balls) and a wall contact once, so the
  // count adds the wall contacts again and halves.
  const auto wall_active = m_engine->wall_contacts.active;
  const int walls = static_cast<int>(wall_active.extent(1));
  Kokkos::parallel_reduce(
      "mixdem::Simulation::unbalanced_mean", StaticRange(0, b.size()),
      KOKKOS_LAMBDA(int i, double& u, double& c, long& nf, long& ne) {
        c += b.contact_force_sum(i);
        ne += b.contact_count(i);
        for (int w = 0; w < walls; ++w)
          ne += wall_active(i, w);
        if (b.fixity(i) & FixedTranslation) return;
        u += math::norm(load3(b.force, i) + weight_mass(b.mass(i), b.inertial_mass(i), p) * g);
        ++nf;
      },
      unbalanced, contact, free_balls, ends);
  // Pebbles are fixed balls to this sum; their clumps are the free bodies.
  const ClumpUnbalanced bodies = clump_unbalanced(*m_engine);
  unbalanced += bodies.sum;
  free_balls += bodies.count;
  if (contact <= 0.0 || free_balls == 0) return std::numeric_limits<double>::infinity();
  return (unbalanced / static_cast<double>(free_balls)) /
         (contact / (0.5 * static_cast<double>(ends)));
}

double run_eta_seconds(long cycle, double cycles_per_s, std::optional<long> max_cycles,
                       std::optional<double> wall_seconds_left) {
  double eta = -1.0;
  if (max_cycles && cycles_per_s > 0.0)
    eta = static_cast<double>(*max_cycles - cycle) / cycles_per_s;
  if (wall_seconds_left) {
    const double wall = std::max(0.0, *wall_seconds_left);
    eta = eta < 0.0 ? wall : std::min(eta, wall);
  }
  return eta;
}

RunReport Simulation::run(const RunLimits& limits,
                          const std::function<void(const Progress&)>& on_progress) {
  if (!limits.max_cycles && !limits.max_wall_seconds && !limits.unbalanced_ratio)
    throw InputError("run", "give a cycle limit, a wall-clock limit or an unbalanced-force ratio");
  if (limits.check_interval < 1)
    throw InputError("check_interval", fmt::format("must be >= 1, got {}", limits.check_interval));
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const long first = m_engine->cycle;
  RunReport report{StopReason::CycleLimit, 0, 0.0, 0.0, 0.0, 0.0};
  double ratio = std::numeric_limits<double>::infinity();
  // The first check of a run has no ledger to compare with (nor contact forces before the first
  // cycle), so energy is audited from the second check on.
  std::optional<EnergyLedger> ledger;
  for (;;) {
    const long done = m_engine->cycle - first;
    long chunk = limits.check_interval;
    if (limits.max_cycles) chunk = std::min(chunk, *limits.max_cycles - done);
    if (chunk > 0) {
      cycle(chunk);
      const EnergyLedger now = energy_ledger(*m_engine);
      if (ledger) check_energy_jump(*m_engine, *ledger, now);
      ledger = now;
    }
    const long total = m_engine->cycle - first;
    const double seconds = std::chrono::duration<double>(clock::now() - start).count();
    ratio = unbalanced_ratio(limits.measure);
    const double rate = seconds > 0.0 ? total / seconds : 0.0;
    if (on_progress) {
      std::optional<double> wall_left;
      if (limits.max_wall_seconds) wall_left = *limits.max_wall_seconds - seconds;
      on_progress({m_engine->cycle, rate, ratio,
                   run_eta_seconds(total, rate, limits.max_cycles, wall_left), m_engine->time});
    }
    bool stop = false;
    if (limits.unbalanced_ratio && ratio <= *limits.unbalanced_ratio) {
      report.reason = StopReason::Equilibrium;
      stop = true;
    } else if (limits.max_cycles && total >= *limits.max_cycles) {
      report.reason = StopReason::CycleLimit;
      stop = true;
    } else if (limits.max_wall_seconds && seconds >= *limits.max_wall_seconds) {
      report.reason = StopReason::WallClock;
      stop = true;
    }
    if (stop) {
      report.cycles = total;
      report.wall_seconds = seconds;
      report.particle_steps_per_s =
          seconds > 0.0 ? static_cast<double>(total) * m_engine->size() / seconds : 0.0;
      report.unbalanced_ratio = ratio;
      report.simulated_time = m_engine->time;
      return report;
    }
  }
}

} // namespace mixdem::dem
