#pragma once
// paraview output: vtk xml unstructured grids with binary appended data (the documented
// format, raw encoding, UInt64 headers), one file per frame, and .pvd time series.
//   vtk/particles_NNNNNN.vtu: one vertex per sphere: radius, body_id, velocity,
//     angular_velocity, orientation (the body's quaternion w, x, y, z)
//   vtk/walls_NNNNNN.vtu: one quad per rectangle wall patch (a wall with a binned sensor cut at
//     its segments), six per box, one triangle per mesh facet: segment (1 = bottom, 0 off the
//     sensor), force_per_width (N/m, the sensor's load over the last sampling interval for a
//     segment, |force| / width for other walls)
//   vtk/wires_NNNNNN.vtu, where the world has links (a net): one line per wire between its
//     bodies' centres (or a body and its anchor), in link order: tension (N, at the last step;
//     0 slack or broken), broken (1 once broken), wire (its index into the model's wires)
#include <filesystem>
#include <string>
#include <vector>

#include "engine/sensors.h"
#include "engine/state.h"

namespace talus::runner {

struct WallPatchLoads {
  std::vector<Sensor> sensors;  // a rectangle wall with a binned sensor is drawn as its segments
  std::vector<std::vector<double>> segment_force_per_width;  // N/m, per sensor, per segment
  std::vector<double> wall_force_per_width;                  // N/m, per wall: |mean force| / width
};

void write_particles_vtu(const std::filesystem::path& file, const State& state);
void write_walls_vtu(const std::filesystem::path& file, const State& state,
                     const WallPatchLoads& loads);

void write_wires_vtu(const std::filesystem::path& file, const State& state);

// a .pvd collection listing (time, file relative to the pvd's folder) in order.
void write_pvd(const std::filesystem::path& file,
               const std::vector<std::pair<double, std::string>>& frames);

// one frame of a run: out/vtk/particles_NNNNNN.vtu and walls_NNNNNN.vtu, NNNNNN the frame's
// number, appended to `frames` (time, stem), and particles.pvd and walls.pvd rewritten to list
// every frame so far (a run stopped between frames leaves series that open); wires_NNNNNN.vtu
// and wires.pvd too where the world has links.
void write_vtk_frame(const std::filesystem::path& out, double t, const State& state,
                     const WallPatchLoads& loads,
                     std::vector<std::pair<double, std::string>>& frames);

}  // namespace talus::runner
