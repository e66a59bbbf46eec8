#include "host/dem/snapshot.hpp"

#include "host/io/atomic_file.hpp"
#include "host/io/hdf5_file.hpp"
#include "mixdem_version.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace mixdem::dem {

namespace {

std::vector<double> flatten(const std::vector<math::Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const math::Vec3& x : v) {
    out.push_back(x.x);
    out.push_back(x.y);
    out.push_back(x.z);
  }
  return out;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    case '\n':
      out += "&#10;";
      break; // attribute values would fold raw newlines to spaces
    default:
      out += c;
    }
  }
  return out;
}

std::string grid(const SnapshotEntry& s, const std::string& indent) {
  const std::string f = xml_escape(s.h5_file);
  const auto item = [&](const char* dataset, std::size_t columns, const char* type, int bytes) {
    const std::string dims =
        columns > 1 ? fmt::format("{} {}", s.balls, columns) : fmt::format("{}", s.balls);
    return fmt::format("<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" "
                       "Format=\"HDF\">{}:/particles/{}</DataItem>",
                       dims, type, bytes, f, dataset);
  };
  std::string g;
  g += indent + fmt::format("<Grid Name=\"cycle_{}\" GridType=\"Uniform\">\n", s.cycle);
  g += indent + fmt::format("  <Time Value=\"{}\"/>\n", s.time);
  g += indent + fmt::format("  <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" "
                            "NodesPerElement=\"1\"/>\n",
                            s.balls);
  g += indent + "  <Geometry GeometryType=\"XYZ\">" + item("position", 3, "Float", 8) +
       "</Geometry>\n";
  g += indent + "  <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">" +
       item("radius", 1, "Float", 8) + "</Attribute>\n";
  g += indent + "  <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">" +
       item("velocity", 3, "Float", 8) + "</Attribute>\n";
  g += indent + "  <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">" +
       item("id", 1, "Int", 8) + "</Attribute>\n";
  g += indent + "</Grid>\n";
  return g;
}

} // namespace

SnapshotEntry write_snapshot(const std::string& h5_path, const ParticleSet& p, long cycle,
                             double time, const std::string& deck_text) {
  const std::size_t n = p.size();
  io::H5Writer w(h5_path);
  w.provenance(deck_text);
  w.attribute("/", "cycle", static_cast<double>(cycle));
  w.attribute("/", "time", time);
  w.write("particles/id", p.id, {n});
  w.write("particles/position", flatten(p.position), {n, 3});
  w.write("particles/velocity", flatten(p.velocity), {n, 3});
  w.write("particles/angular_velocity", flatten(p.angular_velocity), {n, 3});
  w.write("particles/radius", p.radius, {n});
  w.write("particles/material", std::vector<std::int64_t>(p.material.begin(), p.material.end()),
          {n});
  if (!p.clumps.empty()) {
    // Pebbles stay spheres in the XDMF point cloud; the clump poses sit beside them.
    std::vector<std::int64_t> owner(n, -1), id, shape;
    std::vector<double> position, orientation, scale;
    for (std::size_t i = 0; i < n && i < p.clump.size(); ++i)
      owner[i] = p.clump[i];
    for (const ClumpBody& c : p.clumps) {
      id.push_back(c.id);
      shape.push_back(c.shape);
      position.insert(position.end(), {c.position.x, c.position.y, c.position.z});
      orientation.insert(orientation.end(),
                         {c.orientation.w, c.orientation.x, c.orientation.y, c.orientation.z});
      scale.push_back(c.scale);
    }
    const std::size_t nc = p.clumps.size();
    w.write("particles/clump", owner, {n});
    w.write("clumps/id", id, {nc});
    w.write("clumps/template", shape, {nc});
    w.write("clumps/position", position, {nc, 3});
    w.write("clumps/orientation_wxyz", orientation, {nc, 4});
    w.write("clumps/scale", scale, {nc});
  }
  w.commit();
  return {std::filesystem::path(h5_path).filename().string(), n, cycle, time};
}

std::string xdmf_text(const std::vector<SnapshotEntry>& snapshots, const std::string& deck_text) {
  std::string x = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
  x += fmt::format("    <Information Name=\"mixdem_version\" Value=\"{}\"/>\n",
                   xml_escape(version_string));
  x += fmt::format("    <Information Name=\"input_deck\" Value=\"{}\"/>\n", xml_escape(deck_text));
  if (snapshots.size() == 1) {
    x += grid(snapshots.front(), "    ");
  } else {
    x += "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const SnapshotEntry& s : snapshots)
      x += grid(s, "      ");
    x += "    </Grid>\n";
  }
  x += "  </Domain>\n</Xdmf>\n";
  return x;
}

void write_xdmf(const std::string& path, const std::vector<SnapshotEntry>& snapshots,
                const std::string& deck_text) {
  io::write_file_atomically(path, xdmf_text(snapshots, deck_text));
}

} // namespace mixdem::dem
