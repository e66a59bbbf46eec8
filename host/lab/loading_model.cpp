#include "host/lab/loading_model.hpp"

#include "host/io/output_folder.hpp"
#include "host/lab/specimen_fingerprint.hpp"
#include "host/lab/specimen_run.hpp"
#include "math/error.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>

namespace mixdem::lab {

dem::Model loading_model(const dem::Model& specimen, int aggregate, const dem::PairLaw& mastic,
                         const std::vector<dem::Wall>& walls, std::optional<int> side_material,
                         double aggregate_modulus, const std::vector<dem::PairLaw>& wall_laws) {
  dem::Model m = specimen;
  m.law = dem::ContactLaw::Linear;
  m.materials[aggregate].young_modulus = aggregate_modulus;
  m.walls = walls;
  for (std::size_t k = 0; k < m.walls.size(); ++k) {
    m.walls[k].velocity = {0, 0, 0};
    if (k >= first_side_wall && side_material) m.walls[k].material = *side_material;
  }
  m.gravity = {0, 0, 0};
  m.local_damping = 0.0;
  m.density_scaling = false;
  m.contact_stiffness_scaling = false;
  m.time_step.reset();
  std::vector<dem::PairLaw> laws = wall_laws;
  laws.push_back(mastic);
  laws.back().material_a = laws.back().material_b = aggregate;
  const auto replaced = [&](const dem::PairLaw& q) {
    return std::any_of(laws.begin(), laws.end(), [&](const dem::PairLaw& l) {
      return (q.material_a == l.material_a && q.material_b == l.material_b) ||
             (q.material_a == l.material_b && q.material_b == l.material_a);
    });
  };
  m.pair_laws.erase(std::remove_if(m.pair_laws.begin(), m.pair_laws.end(), replaced),
                    m.pair_laws.end());
  m.pair_laws.insert(m.pair_laws.end(), laws.begin(), laws.end());
  return m;
}

double platen_gap(const std::vector<dem::Wall>& w) {
  return w[top_platen].point.z - w[bottom_platen].point.z;
}

namespace {

void require_same_specimen(const std::filesystem::path& specimen_dir, const SpecimenDeck& deck) {
  std::ifstream in(specimen_dir / "results.json");
  const nlohmann::json made = nlohmann::json::parse(in, nullptr, false);
  const bool same = !made.is_discarded() && made.contains("specimen_fingerprint") &&
                    made["specimen_fingerprint"] == specimen_fingerprint(deck.text);
  if (!same)
    throw InputError("output.directory",
                     fmt::format("the specimen saved in '{}' was not made from this deck's "
                                 "specimen keys; delete that folder (and the results beside it) "
                                 "or choose another output directory",
                                 specimen_dir.string()));
}

} // namespace

TestSpecimen test_specimen(const SpecimenDeck& deck, const std::filesystem::path& dir) {
  io::require_output_folder(dir, "output.directory");
  const std::filesystem::path folder = dir / "specimen";
  if (std::filesystem::exists(folder / "results.json"))
    require_same_specimen(folder, deck);
  else
    run_specimen(deck, {folder.string()});
  const std::filesystem::path checkpoint = folder / "checkpoint.h5";
  return {checkpoint, dem::Simulation::restart(checkpoint.string())};
}

} // namespace mixdem::lab
