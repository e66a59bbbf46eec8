#include "host/dem/particle_csv.hpp"

#include "host/io/atomic_file.hpp"
#include "math/error.hpp"
#include "math/units.hpp"
#include "mixdesign/text_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string_view>
#include <unordered_map>

namespace mixdem::dem {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())))
    s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
    s.remove_suffix(1);
  return s;
}

bool parse_double(std::string_view s, double& out) {
  s = trim(s);
  if (s.empty()) return false;
  const std::string copy(s);
  char* end = nullptr;
  out = std::strtod(copy.c_str(), &end);
  return end == copy.c_str() + copy.size();
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string lower(std::string_view s) {
  std::string c(trim(s));
  for (char& ch : c)
    ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return c;
}

bool is_header(const std::vector<std::string_view>& cells) {
  static const char* names[] = {"x", "y", "z", "d"};
  for (std::size_t i = 0; i < 4; ++i)
    if (lower(cells[i]).rfind(names[i], 0) != 0) return false; // "x", "x_m", "d [m]" all do
  return cells.size() == 4 || lower(cells[4]) == "clump";
}

// The clump column: the id of the ball's clump, -1 for a free ball.
std::int64_t parse_clump_id(std::string_view cell, const std::string& where) {
  const std::string c(trim(cell));
  char* end = nullptr;
  errno = 0;
  const long long id = std::strtoll(c.c_str(), &end, 10);
  if (c.empty() || end != c.c_str() + c.size() || errno == ERANGE || id < -1)
    throw InputError(where, fmt::format("column clump ('{}') is not a clump id (an integer >= 0, "
                                        "or -1 for a free ball)",
                                        c));
  return id;
}

// Metres per unit of each header column: "x" and "x_m" are metres, "x_mm", "x [mm]", "x (in)"
// are converted (a header in mm was read as metres before). An unknown unit is an InputError.
std::array<double, 4> header_scales(const std::vector<std::string_view>& cells,
                                    const std::string& where) {
  std::array<double, 4> scale{};
  for (std::size_t i = 0; i < 4; ++i) {
    std::string unit(trim(cells[i]).substr(1));
    for (char& ch : unit)
      if (ch == '_' || ch == '[' || ch == ']' || ch == '(' || ch == ')') ch = ' ';
    scale[i] = std::string(trim(unit)).empty()
                   ? 1.0
                   : math::units::to_si(1.0, trim(unit), math::units::Dimension::Length,
                                        where + " header '" + std::string(trim(cells[i])) + "'");
  }
  return scale;
}

} // namespace

ParticleSet parse_particle_csv(const std::string& text, const std::string& name, int material) {
  ParticleSet p;
  std::istringstream in(text);
  std::string raw;
  long line_no = 0;
  std::size_t columns = 0; // 4 (x,y,z,d) or 5 (x,y,z,d,clump), fixed by the first line
  std::array<double, 4> scale{1.0, 1.0, 1.0, 1.0};
  std::unordered_map<std::int64_t, int> clump_of_id; // file's clump id -> index into p.clumps
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const std::string where = name + " line " + std::to_string(line_no);
    const auto cells = split(line);
    const bool first = columns == 0;
    if (first && (cells.size() == 4 || cells.size() == 5)) columns = cells.size();
    if (cells.size() != (columns == 5 ? 5 : 4))
      throw InputError(where, columns == 5 ? fmt::format("expected 5 comma-separated values "
                                                         "x,y,z,d,clump, found {}",
                                                         cells.size())
                                           : fmt::format("expected 4 comma-separated values "
                                                         "x,y,z,d, found {}",
                                                         cells.size()));
    if (first && columns == 5 && !is_header(cells) && is_header({cells.begin(), cells.end() - 1}))
      throw InputError(where, fmt::format("the fifth column is '{}'; only 'clump' (the ball's "
                                          "clump id) may follow x,y,z,d",
                                          std::string(trim(cells[4]))));
    if (first && is_header(cells)) {
      scale = header_scales(cells, where);
      continue;
    }
    double v[4];
    for (int i = 0; i < 4; ++i)
      if (!parse_double(cells[i], v[i]) || !std::isfinite(v[i] *= scale[i]))
        throw InputError(where, fmt::format("column {} ('{}') is not a finite number", "xyzd"[i],
                                            std::string(trim(cells[i]))));
    if (!(v[3] > 0.0))
      throw InputError(where, fmt::format("diameter must be positive, got {:g} m", v[3]));
    p.add(static_cast<std::int64_t>(p.size() + 1), {v[0], v[1], v[2]}, 0.5 * v[3], material);
    if (columns == 5) {
      const std::int64_t id = parse_clump_id(cells[4], where);
      if (id < 0) continue;
      const auto [it, added] = clump_of_id.emplace(id, static_cast<int>(p.clumps.size()));
      if (added) p.clumps.push_back({id, 0, {}, {}, {}, {}, 1.0, material});
      p.clump.back() = it->second;
    }
  }
  if (p.size() == 0) throw InputError(name, "no particles in the file");
  return p;
}

void require_distinct_centres(const ParticleSet& p, const std::string& name) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  const auto key = [&](std::size_t i) {
    return std::array<double, 3>{p.position[i].x, p.position[i].y, p.position[i].z};
  };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return key(a) != key(b) ? key(a) < key(b) : a < b;
  });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (key(order[k]) == key(order[k - 1]))
      throw InputError(name, fmt::format("balls {} and {} have the same centre ({:g}, {:g}, {:g}) "
                                         "m: their contact has no normal; remove one",
                                         p.id[order[k - 1]], p.id[order[k]], p.position[order[k]].x,
                                         p.position[order[k]].y, p.position[order[k]].z));
}

ParticleSet read_particle_csv(const std::string& path, int material) {
  return parse_particle_csv(mix::read_text_file(path), path, material);
}

std::string particle_csv_text(const ParticleSet& particles, const std::string& comment) {
  std::string s;
  s.reserve(particles.size() * 80 + comment.size() + 64);
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);)
    s += "# " + line + "\n";
  bool pebbles = false;
  for (std::size_t i = 0; i < particles.size() && !pebbles; ++i)
    pebbles = is_pebble(particles, i);
  s += pebbles ? "x,y,z,d,clump\n" : "x,y,z,d\n";
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const math::Vec3& x = particles.position[i];
    s += fmt::format("{},{},{},{}", x.x, x.y, x.z, 2.0 * particles.radius[i]);
    if (pebbles)
      s += is_pebble(particles, i)
               ? fmt::format(",{}\n",
                             particles.clumps.at(static_cast<std::size_t>(particles.clump[i])).id)
               : std::string(",-1\n");
    else
      s += "\n";
  }
  return s;
}

void write_particle_csv(const std::string& path, const ParticleSet& particles,
                        const std::string& comment) {
  io::write_file_atomically(path, particle_csv_text(particles, comment));
}

} // namespace mixdem::dem
