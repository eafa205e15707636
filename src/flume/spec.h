#pragma once
// the flume's own sections of a scenario (DESIGN 2): its geometry and barriers, its walls'
// materials, the sample and its settling. they ride in ScenarioSpec::sections; the flume's key
// table (keys.h) reads and writes them there, and the flume's code reads them through
// sections().
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenario/spec.h"

namespace talus::flume {

// barriers across the flume upstream of the end wall, one entry of each list per barrier; the
// end wall is the last barrier of every flume. each is a plate the flume's width wide, with
// sensor segments of flume.segment_height along its face from its foot.
struct BarriersSpec {
  std::vector<double> x;                // flume.barriers.x, m: foot of each, ascending
  std::vector<double> height;           // flume.barriers.height, m: top above the base
  std::vector<double> inclination_deg;  // flume.barriers.inclination_deg, degree (empty: all 90)
  std::vector<double> segment_count;    // flume.barriers.segment_count (empty: those that fit)
};

// a solid placed in the flume from its size or a closed stl mesh, in the flume's frame (x
// downslope along the base from its upslope end, y across from the side y = 0, z normal to
// the base); one entry of [[flume.obstacles]]. its rotation R = Rz(c) Ry(b) Rx(a) of
// rotation_deg = [a, b, c]: about the flume's x, then y, then z (fixed axes).
struct ObstacleSpec {
  std::string name;                     // name: its columns in obstacles.csv
  std::string type = "box";             // type: "box" or "stl"
  std::vector<double> centre;           // centre, m: the box's centre (box)
  std::vector<double> size;             // size, m: the box's three edges before rotation (box)
  std::vector<double> rotation_deg;     // rotation_deg, degree: [a, b, c] (empty: none)
  std::string file;                     // file: the stl, from the scenario file's folder (stl)
  double scale = 1;                     // scale, m per file unit (stl)
  std::vector<double> offset;           // offset, m: added after scale and rotation (stl)
  std::optional<double> friction_deg;   // friction_deg, degree (unset: walls.barrier's)
  std::optional<double> young_modulus;  // young_modulus, Pa (unset: walls.barrier's)
};

// a hexagonal double-twist wire net spanned across the flume (one entry of [[flume.nets]]):
// its foot on the base at x, its face leaning as a barrier's, its four edges clamped to
// anchors (the side walls, the base and a top cable held fixed). the mesh is fitted to the
// flume: as many twists across as the width holds at mesh_opening, the opening then widened
// or narrowed so that the edges meet the sides; as many rows up as the face holds, the rise
// fitted so that the top edge is at height. nodes are spheres the grains touch (the contact
// law, with the net's stiffness); the wires are links (wire_law.h).
struct NetSpec {
  std::string name = "net";         // name: its columns in anchors.csv and net.csv
  std::optional<double> x;          // x, m: its foot on the base (required)
  std::string mesh = "hexagonal";   // mesh: "hexagonal" (double twist) or "square" (a grid of
                                    // single wires, mesh_opening both ways)
  std::string top = "clamped";      // top: "clamped" (held fixed) or "cable" (its border wire free
                                    // between the side walls' anchors)
  double height = 0.15;             // height, m: its top edge above the base
  double inclination_deg = 90;      // inclination_deg, degree: as flume.barriers'
  double mesh_opening = 0.03;       // mesh_opening, m: between two twists of a row, nominal
  double twist_length = 0.015;      // twist_length, m: of a double twist
  double rise = 0.015;              // rise, m: a single wire's climb between rows, nominal
  double wire_diameter = 0.0027;    // wire_diameter, m: of the mesh wire
  double border_diameter = 0.0034;  // border_diameter, m: of the border wire
  double node_diameter = 0.01;      // node_diameter, m: of the node spheres
  double wire_density = 7850;       // wire_density, kg/m^3: the wire lumped at the nodes
  double node_mass_scale = 1;       // node_mass_scale: the nodes' mass times this (>= 1)
  std::vector<double> strain;       // strain: the wire's curve after (0, 0) (unset: steel)
  std::vector<double> stress;       // stress, Pa: at each strain (unset: steel)
  double lambda_eps = 0.4;          // lambda_eps: the double twist's strain factor
  double lambda_k = 0.66;           // lambda_k: the double twist's stiffness weight
  double poisson = 0.3;             // poisson: the wire's, in the double twist's stiffness
  std::optional<double> young_modulus;  // young_modulus, Pa: the nodes' contact stiffness E
                                        // (unset: the curve's initial slope)
};

struct FlumeSpec {
  double length = 2.19;            // flume.length, m: base 0 <= x <= length, end wall at x = length
  double width = 0.30;             // flume.width, m
  double height = 0.35;            // flume.height, m: side, back and end walls
  double slope_deg = 40;           // flume.slope_deg, degree: g = 9.81 (sin a, 0, -cos a)
  std::int64_t segment_count = 6;  // flume.segment_count: end-wall sensor segments, 1 = bottom
  double segment_height = 0.05;    // flume.segment_height, m
  BarriersSpec barriers;
  std::vector<ObstacleSpec> obstacles;  // [[flume.obstacles]]
  std::vector<NetSpec> nets;            // [[flume.nets]]: one at most for now
};

struct SurfaceSpec {
  double friction_deg;                  // walls.<surface>.friction_deg, degree
  std::optional<double> young_modulus;  // walls.<surface>.young_modulus, Pa (unset: walls')
};

struct WallsSpec {
  std::optional<double> young_modulus;  // walls.young_modulus, Pa (unset: 10 x grain E)
  SurfaceSpec base{25, {}};
  SurfaceSpec sides{15, {}};
  SurfaceSpec back{15, {}};
  SurfaceSpec end{21, {}};
  SurfaceSpec gate{15, {}};
  SurfaceSpec barrier{21, {}};  // the barriers upstream of the end wall
};

struct SampleSpec {
  double length = 0.44;                 // sample.length, m: L of the box behind the gate
  double height = 0.15;                 // sample.height, m: H
  double unit_weight = 13500;           // sample.unit_weight, N/m^3: gamma_t of eq. 6
  std::optional<double> gate_position;  // sample.gate_position, m (unset: sample.length)
  std::string mass_basis = "grading";   // sample.mass_basis: "grading" or "eq6"
  std::string packing;  // sample.packing: a settled_grains.csv to start the flow from ("": none)
};

struct SettlingSpec {
  double damping = 0.3;           // settling.damping: numerical damping while settling
  double speed_threshold = 0.01;  // settling.speed_threshold, m/s: fastest grain below it ends it
  double max_time = 1.0;          // settling.max_time, s
};

struct FlumeSections {
  FlumeSpec flume;
  WallsSpec walls;
  SampleSpec sample;
  SettlingSpec settling;
};

// the spec's flume sections, made with their defaults when it holds none (a spec built in code).
FlumeSections& sections(scenario::ScenarioSpec& spec);
// the same, read only: the defaults when it holds none.
const FlumeSections& sections(const scenario::ScenarioSpec& spec);

}  // namespace talus::flume
