#include "host/lab/loading_model.hpp"

#include "host/lab/specimen_run.hpp"

#include <algorithm>

namespace mixdem::lab {

dem::Model loading_model(const dem::Model& specimen, int aggregate, const dem::PairLaw& mastic,
                         const std::vector<dem::Wall>& walls, std::optional<int> side_material,
                         double aggregate_modulus) {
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
  m.pair_laws.erase(std::remove_if(m.pair_laws.begin(), m.pair_laws.end(),
                                   [&](const dem::PairLaw& q) {
                                     return q.material_a == aggregate && q.material_b == aggregate;
                                   }),
                    m.pair_laws.end());
  dem::PairLaw p = mastic;
  p.material_a = p.material_b = aggregate;
  m.pair_laws.push_back(p);
  return m;
}

double platen_gap(const std::vector<dem::Wall>& w) {
  return w[top_platen].point.z - w[bottom_platen].point.z;
}

TestSpecimen test_specimen(const SpecimenDeck& deck, const std::filesystem::path& dir) {
  SpecimenRunOptions so;
  so.output_directory = (dir / "specimen").string();
  const std::filesystem::path checkpoint = dir / "specimen" / "checkpoint.h5";
  if (!std::filesystem::exists(checkpoint)) run_specimen(deck, so);
  return {checkpoint, dem::Simulation::restart(checkpoint.string())};
}

} // namespace mixdem::lab
