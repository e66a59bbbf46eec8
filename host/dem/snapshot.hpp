#pragma once
// Particle snapshots: an HDF5 file per snapshot (ids, positions, velocities, radii, materials,
// with the MixDEM version and the full deck) and an XDMF sidecar that ParaView opens as a point
// cloud (Polyvertex topology, radius/velocity/id attributes). A series sidecar lists every
// snapshot of a run as a temporal collection. With clumps, /particles/clump gives each ball's
// clump (-1 free) and /clumps holds the poses: id, template (Model::clump_shapes index), centre
// of mass, orientation quaternion (w, x, y, z; body principal frame -> world) and scale.
#include "host/dem/particle_set.hpp"

#include <string>
#include <vector>

namespace mixdem::dem {

struct SnapshotEntry {
  std::string h5_file; // file name, relative to the sidecar's folder
  std::size_t balls = 0;
  long cycle = 0;
  double time = 0.0; // s (pseudo-time under density scaling)
};

// Writes `h5_path` atomically; returns its entry for the series sidecar.
SnapshotEntry write_snapshot(const std::string& h5_path, const ParticleSet& particles, long cycle,
                             double time, const std::string& deck_text);

// XDMF 3 text for the given snapshots: one grid, or a temporal collection when several.
std::string xdmf_text(const std::vector<SnapshotEntry>& snapshots, const std::string& deck_text);
void write_xdmf(const std::string& path, const std::vector<SnapshotEntry>& snapshots,
                const std::string& deck_text);

} // namespace mixdem::dem
