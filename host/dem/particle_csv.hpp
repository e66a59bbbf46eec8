#pragma once
// Particle files any peer code can write: CSV with one ball per line, `x,y,z,d` in metres
// (centre and diameter). A header line naming the columns is optional and may give a length unit
// per column ("x_mm", "d [mm]", "x (in)"; none = metres); blank lines and lines starting with '#'
// are skipped. Ids are the 1-based line order of the balls.
// A fifth column `clump` (named in the header) gives each ball's clump id, -1 for a free ball:
// balls with one id are the pebbles of one clump (ParticleSet::clump, and a ClumpBody with that
// id and no pose in ParticleSet::clumps), which measurements count by their union. `pack` writes
// it for clump beds. Such a set describes a bed to measure; it cannot start a run (a Simulation
// places pebbles from clump poses, which the file does not hold).
#include "host/dem/particle_set.hpp"

#include <string>

namespace mixdem::dem {

// Two balls with the same centre have no contact normal (the engine's forces become NaN):
// InputError naming both ids (the file's line order) and the centre.
void require_distinct_centres(const ParticleSet& particles, const std::string& name);

// Throws InputError naming "<file> line N" for an unreadable file, a malformed line, or a zero,
// negative or non-finite diameter.
ParticleSet read_particle_csv(const std::string& path, int material = 0);
ParticleSet parse_particle_csv(const std::string& text, const std::string& name, int material = 0);

// Optional '#' comment lines (provenance: version, deck), the header and one line per ball at
// shortest round-trip precision, with the clump column when any ball is a pebble; written
// atomically.
std::string particle_csv_text(const ParticleSet& particles, const std::string& comment = "");
void write_particle_csv(const std::string& path, const ParticleSet& particles,
                        const std::string& comment = "");

} // namespace mixdem::dem
