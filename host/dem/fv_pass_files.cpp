#include "host/dem/fv_pass_files.hpp"

#include "host/dem/particle_csv.hpp"
#include "host/io/atomic_file.hpp"
#include "math/error.hpp"
#include "mixdem_version.hpp"
#include "mixdesign/text_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace mixdem::dem {

namespace fs = std::filesystem;

std::optional<PassResult> finished_pass(const fs::path& dir, const char* field,
                                        const nlohmann::json& settings) {
  if (!fs::exists(dir / "pass.json") || !fs::exists(dir / "particles.csv")) return std::nullopt;
  PassResult p{(dir / "particles.csv").string(),
               nlohmann::json::parse(mix::read_text_file((dir / "pass.json").string()))};
  if (p.summary.value("settings", nlohmann::json()) != settings)
    throw InputError(field, fmt::format("{} ran with other settings ({}): remove it or choose "
                                        "another output folder",
                                        dir.string(),
                                        p.summary.value("settings", nlohmann::json()).dump()));
  return p;
}

PassResult write_pass(const fs::path& dir, const FvDeck& d, const Simulation& sim,
                      const nlohmann::json& settings, nlohmann::json summary) {
  summary["settings"] = settings;
  fs::create_directories(dir);
  const std::string csv = (dir / "particles.csv").string();
  write_particle_csv(csv, sim.particles(),
                     std::string("mixdem ") + version_string + " fv-dem " +
                         summary.value("pass", "") + " pass\ninput deck " + d.pack.file + ":\n" +
                         d.pack.text);
  summary["mixdem_version"] = version_string;
  if (!summary.contains("cycles")) summary["cycles"] = sim.cycle_count();
  io::write_file_atomically((dir / "pass.json").string(), summary.dump(2) + "\n");
  return {csv, summary};
}

Model with_lid(const Model& model, double z) {
  Model m = model;
  Wall lid = m.walls.at(floor_wall);
  lid.name = "fv_lid";
  lid.point = {0.0, 0.0, z};
  lid.normal = {0.0, 0.0, -1.0};
  m.walls.push_back(lid);
  return m;
}

double lid_stress(const Simulation& sim, const FvDeck& d) {
  const math::Vec3 box = d.pack.box.size;
  return std::max(0.0, sim.wall_forces().back().z) / (box.x * box.y);
}

bool servo_lid(Simulation& sim, const FvDeck& d, const LidServo& s) {
  constexpr long interval = 10;
  const std::size_t lid = sim.model().walls.size() - 1;
  const long end = sim.cycle_count() + s.max_cycles;
  double step = s.max_step;
  const double min_step = 1e-3 * s.max_step;
  int side = 0; // -1 below the band, +1 above, 0 inside
  bool held = false;
  while (!held && sim.cycle_count() < end) {
    const double stress = lid_stress(sim, d);
    const int now = stress < s.stress * (1.0 - s.tolerance)   ? -1
                    : stress > s.stress * (1.0 + s.tolerance) ? 1
                                                              : 0;
    if (now != 0 && side != 0)
      step = now == side ? std::min(1.2 * step, s.max_step) : std::max(0.5 * step, min_step);
    if (now != 0) side = now;
    // Down (negative z) below the band, up above it.
    sim.set_wall_velocity(lid, {0.0, 0.0, now * step / sim.time_step()});
    sim.cycle(std::min(interval, end - sim.cycle_count()));
    const double after = lid_stress(sim, d);
    held = sim.cycle_count() % d.pack.limits.check_interval == 0 &&
           std::fabs(after - s.stress) <= s.tolerance * s.stress &&
           (!d.pack.limits.unbalanced_ratio ||
            sim.unbalanced_ratio(d.pack.limits.measure) <= *d.pack.limits.unbalanced_ratio);
  }
  sim.set_wall_velocity(lid, {0.0, 0.0, 0.0});
  return held;
}

} // namespace mixdem::dem
