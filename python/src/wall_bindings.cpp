// walls and sensors for a world built by hand: rectangles from a corner and two edges, solid
// boxes, the triangles of an stl file (read by the scenario layer's reader), and a rectangle's
// binned sensor, each the engine's own struct (wall.h, sensors.h); talus.World keeps them in a
// list and hands the whole list to the world when it changes.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "engine/sensors.h"
#include "engine/wall.h"
#include "errors.h"
#include "scenario/stl.h"

namespace talus::python {
namespace {

Vec3 vec3(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}

WallMaterial material_of(double young_modulus, double friction_deg) {
  if (!(young_modulus > 0)) throw py::value_error("young_modulus must be > 0");
  return {young_modulus, friction_deg};
}

}  // namespace

void bind_walls(py::module_& m) {
  py::class_<Wall>(m, "Wall", "one engine wall (rectangle, box or mesh triangle)")
      .def_readonly("name", &Wall::name)
      .def_property_readonly("type", [](const Wall& w) {
        return w.type == WallType::rectangle ? "rectangle"
               : w.type == WallType::box     ? "box"
                                             : "triangle";
      });
  py::class_<Sensor>(m, "Sensor", "a force sensor on walls");

  m.def(
      "rectangle_wall",
      [](const std::string& name, const std::array<double, 3>& origin,
         const std::array<double, 3>& u, const std::array<double, 3>& v, double young_modulus,
         double friction_deg) {
        if (!(vec3(u).cross(vec3(v)).norm() > 0))
          throw py::value_error("a rectangle needs two edges that are not parallel");
        Wall w;
        w.name = name;
        w.origin = vec3(origin);
        w.edge_u = vec3(u);
        w.edge_v = vec3(v);
        w.material = material_of(young_modulus, friction_deg);
        return w;
      },
      py::arg("name"), py::arg("origin"), py::arg("u"), py::arg("v"), py::arg("young_modulus"),
      py::arg("friction_deg"));
  m.def(
      "box_wall",
      [](const std::string& name, const std::array<double, 3>& centre,
         const std::array<std::array<double, 3>, 3>& axes, const std::array<double, 3>& half_extent,
         double young_modulus, double friction_deg) {
        return box_wall(name, vec3(centre), {vec3(axes[0]), vec3(axes[1]), vec3(axes[2])},
                        vec3(half_extent), material_of(young_modulus, friction_deg));
      },
      py::arg("name"), py::arg("centre"), py::arg("axes"), py::arg("half_extent"),
      py::arg("young_modulus"), py::arg("friction_deg"));
  m.def(
      "stl_walls",
      [](const std::filesystem::path& file, double scale, const std::array<double, 3>& offset,
         double young_modulus, double friction_deg, std::uint32_t mesh, const std::string& name) {
        try {
          const auto mesh_data = scenario::read_stl(file, {scale, vec3(offset)});
          return scenario::mesh_walls(mesh_data, material_of(young_modulus, friction_deg), mesh,
                                      name);
        } catch (const scenario::StlError& e) {
          raise_input_error(e.what(), "");
        }
      },
      py::arg("file"), py::arg("scale"), py::arg("offset"), py::arg("young_modulus"),
      py::arg("friction_deg"), py::arg("mesh"), py::arg("name"));
  m.def(
      "rectangle_sensor",
      [](const std::string& name, Index wall_index, const Wall& wall, int bins, double bin_size) {
        return rectangle_sensor(name, wall_index, wall, bins, bin_size);
      },
      py::arg("name"), py::arg("wall_index"), py::arg("wall"), py::arg("bins"),
      py::arg("bin_size"));
}

}  // namespace talus::python
