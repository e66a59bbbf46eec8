#pragma once
// Makes a virtual specimen (seed 9.4): clumps placed loose in a column inside the side walls,
// compacted by the top platen to the height of the target air voids, settled, measured, and
// saved (HDF5 checkpoint + snapshot with its XDMF sidecar + results.json) so that every test of a
// study starts from the same one.
#include "host/dem/simulation.hpp"
#include "host/lab/specimen_deck.hpp"
#include "host/lab/specimen_geometry.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace mixdem::lab {

// Wall order of a specimen model: platens first, then the side walls.
constexpr std::size_t bottom_platen = 0, top_platen = 1, first_side_wall = 2;

struct SpecimenRunOptions {
  std::string output_directory; // overrides the deck's [output] directory when set
  bool progress = false;        // a line per stage on stderr (where the time goes)
};

struct SpecimenResult {
  nlohmann::json results; // also <output>/results.json
  std::string report;
  std::filesystem::path checkpoint;
};

// The air voids as the engine measures them: the platen gap gives the specimen volume, a lattice
// of points over the prism (host/dem/clump_deck.hpp, lattice_porosity) the volume the clumps'
// union fills (overlaps counted once), and the mastic takes its share of the nominal coarse
// volume (specimen_geometry.hpp).
struct AirVoids {
  double height = 0.0;                // platen gap, m
  double specimen_volume = 0.0;       // m^3
  double coarse_solid_fraction = 0.0; // lattice, of the specimen volume
  double air_voids = 0.0;             // lattice measurement
  double air_voids_nominal = 0.0;     // from the clumps' nominal volumes
};
AirVoids measure_air_voids(const dem::Simulation& sim, const PolygonPrism& prism,
                           double coarse_volume, double mastic_ratio);

// InputError naming specimen.target_air_voids when the compaction cannot reach the target within
// the tolerance (nothing is written then); NumericalError on a simulation fault.
SpecimenResult run_specimen(const SpecimenDeck& deck, const SpecimenRunOptions& options);

std::filesystem::path specimen_output_directory(const SpecimenDeck& deck,
                                                const SpecimenRunOptions& options);

// The prism of a deck's specimen (axis at x = y = its inradius x sqrt(2) / 2).
PolygonPrism specimen_prism(const SpecimenSpec& s);

} // namespace mixdem::lab
