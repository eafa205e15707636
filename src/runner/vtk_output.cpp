#include "runner/vtk_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <utility>

#include "engine/spatial_sort.h"
#include "runner/output_files.h"

namespace talus::runner {
namespace {

// one appended block per array: the xml names its offset, the data follow after "_".
class AppendedArrays {
 public:
  template <class T>
  void add(const std::string& name, const char* vtk_type, int components, const std::vector<T>& v) {
    xml_ += fmt::format(
        "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" "
        "offset=\"{}\"/>\n",
        vtk_type, name, components, data_.size());
    const std::uint64_t bytes = v.size() * sizeof(T);
    data_.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    data_.append(reinterpret_cast<const char*>(v.data()), bytes);
  }
  std::string take_xml() { return std::exchange(xml_, {}); }
  const std::string& data() const { return data_; }

 private:
  std::string xml_, data_;
};

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

std::string grid(std::size_t points, std::size_t cells, const std::string& point_data,
                 const std::string& cell_data, const std::string& points_xml,
                 const std::string& cells_xml, const std::string& appended) {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n  <UnstructuredGrid>\n";
  out += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", points, cells);
  out += "      <PointData>\n" + point_data + "      </PointData>\n";
  out += "      <CellData>\n" + cell_data + "      </CellData>\n";
  out += "      <Points>\n" + points_xml + "      </Points>\n";
  out += "      <Cells>\n" + cells_xml + "      </Cells>\n";
  out += "    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  out += appended;
  out += "\n  </AppendedData>\n</VTKFile>\n";
  return out;
}

void cells_of(AppendedArrays& a, std::size_t cells, int corners, std::uint8_t type) {
  std::vector<std::int64_t> connectivity(cells * corners), offsets(cells);
  for (std::size_t i = 0; i < connectivity.size(); ++i)
    connectivity[i] = static_cast<std::int64_t>(i);
  for (std::size_t c = 0; c < cells; ++c) offsets[c] = static_cast<std::int64_t>((c + 1) * corners);
  a.add("connectivity", "Int64", 1, connectivity);
  a.add("offsets", "Int64", 1, offsets);
  a.add("types", "UInt8", 1, std::vector<std::uint8_t>(cells, type));
}

// cells of mixed corner counts (quads and triangles), each with its own corners in sequence:
// for quads only, the same arrays as cells_of(a, cells, 4, VTK_QUAD).
void mixed_cells_of(AppendedArrays& a, const std::vector<int>& corners) {
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  std::int64_t next = 0;
  for (const int count : corners) {
    for (int k = 0; k < count; ++k) connectivity.push_back(next++);
    offsets.push_back(next);
    types.push_back(count == 3 ? 5 : 9);  // VTK_TRIANGLE, VTK_QUAD
  }
  a.add("connectivity", "Int64", 1, connectivity);
  a.add("offsets", "Int64", 1, offsets);
  a.add("types", "UInt8", 1, types);
}

}  // namespace

void write_particles_vtu(const std::filesystem::path& file, const State& state) {
  const SphereArrays& s = state.spheres;
  const BodyArrays& b = state.bodies;
  const std::size_t n = s.size();
  // spheres in id order, so that a point keeps its index from frame to frame.
  std::vector<std::int64_t> body(n);
  std::vector<double> radius(n);
  std::vector<Vec3> position(n), velocity(n), omega(n);
  std::vector<double> orientation;
  orientation.reserve(4 * n);
  const std::vector<Index> order = index_by_id(s.id);
  for (std::size_t j = 0; j < n; ++j) {
    const Index k = order[j], owner = s.body[k];
    body[j] = b.id[owner];
    radius[j] = s.radius[k];
    position[j] = s.position[k];
    velocity[j] = s.velocity[k];
    omega[j] = b.angular_velocity[owner];
    const Quat& q = b.orientation[owner];
    orientation.insert(orientation.end(), {q.w(), q.x(), q.y(), q.z()});
  }
  AppendedArrays a;
  a.add("radius", "Float64", 1, radius);
  a.add("body_id", "Int64", 1, body);
  a.add("velocity", "Float64", 3, flat(velocity));
  a.add("angular_velocity", "Float64", 3, flat(omega));
  a.add("orientation", "Float64", 4, orientation);
  const std::string point_data = a.take_xml();
  a.add("Points", "Float64", 3, flat(position));
  const std::string points = a.take_xml();
  cells_of(a, n, 1, 1);  // VTK_VERTEX
  const std::string cells = a.take_xml();
  write_file(file, grid(n, n, point_data, "", points, cells, a.data()));
}

void write_walls_vtu(const std::filesystem::path& file, const State& state,
                     const WallPatchLoads& loads) {
  std::vector<Vec3> corners;
  std::vector<std::int64_t> segment;
  std::vector<double> force;
  std::vector<int> cell_corners;
  auto quad = [&](const Vec3& o, const Vec3& u, const Vec3& v, std::int64_t id, double f) {
    corners.insert(corners.end(), {o, Vec3(o + u), Vec3(o + u + v), Vec3(o + v)});
    segment.push_back(id);
    force.push_back(f);
    cell_corners.push_back(4);
  };
  for (std::size_t w = 0; w < state.walls.size(); ++w) {
    const Wall& wall = state.walls[w];
    if (wall.type == WallType::triangle) {
      corners.insert(corners.end(), wall.vertex.begin(), wall.vertex.end());
      segment.push_back(0);
      force.push_back(loads.wall_force_per_width.at(w));
      cell_corners.push_back(3);
      continue;
    }
    if (wall.type == WallType::box) {
      // six faces, each normal u x v pointing out of the box.
      for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        const Vec3 u = 2 * wall.half_extent[j] * wall.axes[j];
        const Vec3 v = 2 * wall.half_extent[k] * wall.axes[k];
        for (const double side : {-1.0, 1.0}) {
          const Vec3 centre = wall.centre + side * wall.half_extent[i] * wall.axes[i];
          const Vec3 corner = centre - 0.5 * u - 0.5 * v;
          if (side > 0) {
            quad(corner, u, v, 0, loads.wall_force_per_width.at(w));
          } else {
            quad(corner, v, u, 0, loads.wall_force_per_width.at(w));
          }
        }
      }
      continue;
    }
    // the first sensor with bins on this wall cuts it.
    std::size_t binned = loads.sensors.size();
    for (std::size_t s = 0; s < loads.sensors.size() && binned == loads.sensors.size(); ++s) {
      const Sensor& sensor = loads.sensors[s];
      const bool on_wall =
          std::find(sensor.walls.begin(), sensor.walls.end(), w) != sensor.walls.end();
      if (on_wall && sensor.bins > 0) binned = s;
    }
    if (binned == loads.sensors.size()) {
      quad(wall.origin, wall.edge_u, wall.edge_v, 0, loads.wall_force_per_width.at(w));
      continue;
    }
    // the wall as its segments, then the unmeasured rest above them.
    const Sensor& sensor = loads.sensors[binned];
    const Vec3 up = sensor.axis;
    for (int i = 0; i < sensor.bins; ++i) {
      quad(wall.origin + i * sensor.bin_size * up, wall.edge_u, sensor.bin_size * up, i + 1,
           loads.segment_force_per_width.at(binned).at(i));
    }
    const double measured = sensor.bins * sensor.bin_size;
    const double rest = wall.edge_v.norm() - measured;
    if (rest > 0) quad(wall.origin + measured * up, wall.edge_u, rest * up, 0, 0.0);
  }
  const std::size_t cells = segment.size();
  AppendedArrays a;
  a.add("segment", "Int64", 1, segment);
  a.add("force_per_width", "Float64", 1, force);
  const std::string cell_data = a.take_xml();
  a.add("Points", "Float64", 3, flat(corners));
  const std::string points = a.take_xml();
  mixed_cells_of(a, cell_corners);
  const std::string cells_xml = a.take_xml();
  write_file(file, grid(corners.size(), cells, "", cell_data, points, cells_xml, a.data()));
}

void write_wires_vtu(const std::filesystem::path& file, const State& state) {
  const LinkArrays& l = state.links;
  std::vector<Vec3> ends;
  ends.reserve(2 * l.size());
  for (std::size_t k = 0; k < l.size(); ++k) {
    ends.push_back(state.bodies.position[l.a[k]]);
    ends.push_back(l.to_anchor[k] ? l.anchor_position[l.b[k]] : state.bodies.position[l.b[k]]);
  }
  std::vector<std::int64_t> wire(l.wire.begin(), l.wire.end());
  AppendedArrays a;
  a.add("tension", "Float64", 1, l.tension);
  a.add("broken", "UInt8", 1, l.broken);
  a.add("wire", "Int64", 1, wire);
  const std::string cell_data = a.take_xml();
  a.add("Points", "Float64", 3, flat(ends));
  const std::string points = a.take_xml();
  cells_of(a, l.size(), 2, 3);  // VTK_LINE
  const std::string cells = a.take_xml();
  write_file(file, grid(ends.size(), l.size(), "", cell_data, points, cells, a.data()));
}

void write_pvd(const std::filesystem::path& file,
               const std::vector<std::pair<double, std::string>>& frames) {
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n  <Collection>\n";
  for (const auto& [t, name] : frames)
    out += fmt::format("    <DataSet timestep=\"{:.9g}\" file=\"{}\"/>\n", t, name);
  out += "  </Collection>\n</VTKFile>\n";
  write_file(file, out);
}

void write_vtk_frame(const std::filesystem::path& out, double t, const State& state,
                     const WallPatchLoads& loads,
                     std::vector<std::pair<double, std::string>>& frames) {
  const std::string stem = fmt::format("{:06d}", frames.size());
  std::filesystem::create_directories(out / "vtk");
  write_particles_vtu(out / "vtk" / ("particles_" + stem + ".vtu"), state);
  write_walls_vtu(out / "vtk" / ("walls_" + stem + ".vtu"), state, loads);
  const bool wires = state.links.size() > 0;
  if (wires) write_wires_vtu(out / "vtk" / ("wires_" + stem + ".vtu"), state);
  frames.emplace_back(t, stem);
  for (const char* kind : {"particles", "walls", "wires"}) {
    if (std::string(kind) == "wires" && !wires) continue;
    std::vector<std::pair<double, std::string>> files;
    for (const auto& [time, name] : frames)
      files.emplace_back(time, fmt::format("vtk/{}_{}.vtu", kind, name));
    write_pvd(out / (std::string(kind) + ".pvd"), files);
  }
}

}  // namespace talus::runner
