#include "flume/keys.h"

#include "flume/key_rules.h"
#include "flume/spec.h"
#include "scenario/key_makers.h"
#include "scenario/shared_keys.h"

namespace talus::flume {
namespace {

using namespace scenario::key;
using scenario::Key;
using scenario::ScenarioSpec;

std::vector<Key> surface_keys(const std::string& surface, SurfaceSpec WallsSpec::*member) {
  return {
      angle("walls." + surface + ".friction_deg", "degree, grain-" + surface + " friction angle",
            [member](ScenarioSpec& s) -> double& {
              return (sections(s).walls.*member).friction_deg;
            }),
      optional_positive("walls." + surface + ".young_modulus",
                        "Pa, stiffness E of this surface (unset: walls.young_modulus)",
                        [member](ScenarioSpec& s) -> std::optional<double>& {
                          return (sections(s).walls.*member).young_modulus;
                        })};
}

// [[flume.obstacles]]: a box or a closed stl mesh, each with its force sensor (obstacles.csv).
Key obstacle_key() {
  using O = ObstacleSpec;
  using scenario::KeyKind;
  return table_list(
      "flume.obstacles",
      "solids in the flume, a box or a closed stl mesh, in the flume's frame (x downslope along "
      "the base, y across, z normal to it); each has a force sensor: obstacles.csv",
      {
          entry_key("name", KeyKind::text, "its name: its columns of obstacles.csv", -inf, inf,
                    false, false, {}, &O::name),
          entry_key("type", KeyKind::text,
                    "\"box\" (centre, size) or \"stl\" (file, scale, offset)", -inf, inf, false,
                    false, {"box", "stl"}, &O::type),
          entry_key("centre", KeyKind::number_list, "m, the box's centre [x, y, z]", -inf, inf,
                    false, false, {}, &O::centre),
          entry_key("size", KeyKind::number_list,
                    "m, the box's edges [along x, y, z] before its rotation", 0, inf, true, false,
                    {}, &O::size),
          entry_key("rotation_deg", KeyKind::number_list,
                    "degree, [a, b, c]: R = Rz(c) Ry(b) Rx(a), about the flume's fixed x, then y, "
                    "then z, about the box's centre or the stl file's origin (unset: none)",
                    -360, 360, false, false, {}, &O::rotation_deg),
          [] {
            Key k = entry_key("file", KeyKind::text,
                              "the stl file (ascii or binary, closed), from the scenario file's "
                              "folder",
                              -inf, inf, false, false, {}, &O::file);
            k.path = true;
            return k;
          }(),
          entry_key("scale", KeyKind::number, "m per stl unit (0.001: a file in mm)", 0, inf, true,
                    false, {}, &O::scale),
          entry_key("offset", KeyKind::number_list,
                    "m, [x, y, z] added to the stl's vertices after scale and rotation (unset: 0)",
                    -inf, inf, false, false, {}, &O::offset),
          entry_key("friction_deg", KeyKind::optional_number,
                    "degree, grain-obstacle friction angle (unset: walls.barrier.friction_deg)", 0,
                    90, false, true, {}, &O::friction_deg),
          entry_key("young_modulus", KeyKind::optional_number,
                    "Pa, its stiffness E (unset: walls.barrier's)", 0, inf, true, false, {},
                    &O::young_modulus),
      },
      [](ScenarioSpec& s) -> std::vector<ObstacleSpec>& { return sections(s).flume.obstacles; });
}

// [[flume.nets]]: a hexagonal double-twist wire net across the flume, clamped at its edges.
Key net_key() {
  using N = NetSpec;
  using scenario::KeyKind;
  auto length = [](const char* leaf, const char* meaning, double N::*member) {
    return entry_key(leaf, KeyKind::number, meaning, 0, inf, true, false, {}, member);
  };
  return table_list(
      "flume.nets",
      "a hexagonal double-twist wire net across the flume, its edges clamped to anchors (one "
      "net for now; docs/structures.md): anchors.csv, net.csv",
      {
          entry_key("name", KeyKind::text, "its name: its columns of anchors.csv and net.csv", -inf,
                    inf, false, false, {}, &N::name),
          entry_key("x", KeyKind::optional_number,
                    "m, its foot on the base, downstream of the gate (required)", 0, inf, false,
                    false, {}, &N::x),
          length("height", "m, its top edge above the base", &N::height),
          entry_key("mesh", KeyKind::text,
                    "\"hexagonal\" (double twist: twist_length, rise) or \"square\" (a grid of "
                    "single wires mesh_opening apart both ways, fitted to the width and the face)",
                    -inf, inf, false, false, {"hexagonal", "square"}, &N::mesh),
          entry_key("top", KeyKind::text,
                    "its top edge: \"clamped\" (held fixed, as the sides and the base) or "
                    "\"cable\" (free, held by its border wire, a support cable anchored at the "
                    "side walls)",
                    -inf, inf, false, false, {"clamped", "cable"}, &N::top),
          entry_key("inclination_deg", KeyKind::number,
                    "degree, its face against the downslope base: 90 normal to it, < 90 leaning "
                    "downslope",
                    1, 179, false, false, {}, &N::inclination_deg),
          length("mesh_opening",
                 "m, between two twists of a row (a hexagon's width), nominal: fitted so that "
                 "the edges meet the sides",
                 &N::mesh_opening),
          length("twist_length", "m, of a double twist (a hexagon's upright sides)",
                 &N::twist_length),
          length("rise",
                 "m, the height a single wire climbs between two rows, nominal: fitted so that "
                 "the top edge is at height",
                 &N::rise),
          length("wire_diameter", "m, of the mesh wire", &N::wire_diameter),
          length("border_diameter", "m, of the border wire", &N::border_diameter),
          length("node_diameter", "m, of the node spheres the grains touch", &N::node_diameter),
          length("wire_density", "kg/m^3, of the wire, lumped at the nodes", &N::wire_density),
          entry_key("node_mass_scale", KeyKind::number,
                    "the nodes' mass times this (mass scaling: a larger time step for a stiff "
                    "net, at the cost of its inertia)",
                    1, inf, false, false, {}, &N::node_mass_scale),
          entry_key("strain", KeyKind::number_list,
                    "the wire's stress-strain curve after (0, 0), strains increasing (unset: "
                    "steel, yade's checkWirePM points)",
                    0, inf, true, false, {}, &N::strain),
          entry_key("stress", KeyKind::number_list,
                    "Pa, the curve's stress at each strain, never decreasing (unset: steel)", 0,
                    inf, true, false, {}, &N::stress),
          entry_key("lambda_eps", KeyKind::number,
                    "the double twist's factor on the strains after the first point", 0, 1, true,
                    false, {}, &N::lambda_eps),
          entry_key("lambda_k", KeyKind::number,
                    "the double twist's weight of the helix stiffness (Bertrand et al. 2008)", 0, 1,
                    false, false, {}, &N::lambda_k),
          entry_key("poisson", KeyKind::number, "the wire's poisson ratio", 0, 0.5, false, true, {},
                    &N::poisson),
          entry_key("young_modulus", KeyKind::optional_number,
                    "Pa, the nodes' contact stiffness E, k = E d (unset: the curve's initial "
                    "slope)",
                    0, inf, true, false, {}, &N::young_modulus),
      },
      [](ScenarioSpec& s) -> std::vector<NetSpec>& { return sections(s).flume.nets; });
}

// the flume's own keys before the grain's: its geometry, barriers, walls and sample.
std::vector<Key> geometry_and_sample_keys() {
  using S = ScenarioSpec;
  return {
      positive("flume.length", "m, base 0 <= x <= length; the end wall stands at x = length",
               [](S& s) -> double& { return sections(s).flume.length; }),
      positive("flume.width", "m, between the side walls",
               [](S& s) -> double& { return sections(s).flume.width; }),
      positive("flume.height", "m, of the side, back and end walls",
               [](S& s) -> double& { return sections(s).flume.height; }),
      angle("flume.slope_deg", "degree, inclination: g = 9.81 (sin a, 0, -cos a) m/s^2",
            [](S& s) -> double& { return sections(s).flume.slope_deg; }),
      integer("flume.segment_count", "force-measuring segments of the end wall, 1 = bottom", 1,
              1000, [](S& s) -> std::int64_t& { return sections(s).flume.segment_count; }),
      positive("flume.segment_height", "m, height of each segment (along a barrier's face)",
               [](S& s) -> double& { return sections(s).flume.segment_height; }),
      obstacle_key(),
      net_key(),
      number_list("flume.barriers.x",
                  "m, foot of each barrier upstream of the end wall, downstream of the gate", 0,
                  inf, [](S& s) -> std::vector<double>& { return sections(s).flume.barriers.x; }),
      number_list("flume.barriers.height", "m, top of each barrier above the base", 0, inf,
                  [](S& s) -> std::vector<double>& { return sections(s).flume.barriers.height; }),
      number_list(
          "flume.barriers.inclination_deg",
          "degree, each face against the downslope base: 90 normal to it, < 90 leaning "
          "downslope (unset: 90)",
          1, 179,
          [](S& s) -> std::vector<double>& { return sections(s).flume.barriers.inclination_deg; }),
      number_list(
          "flume.barriers.segment_count",
          "sensor segments of each barrier from its foot (unset: as many of "
          "flume.segment_height as its face holds)",
          1, 1000,
          [](S& s) -> std::vector<double>& { return sections(s).flume.barriers.segment_count; }),
      optional_positive(
          "walls.young_modulus", "Pa, wall stiffness E_wall (unset: 10 x grain.young_modulus)",
          [](S& s) -> std::optional<double>& { return sections(s).walls.young_modulus; }),
      positive("sample.length", "m, L: length of the sample box behind the gate",
               [](S& s) -> double& { return sections(s).sample.length; }),
      positive("sample.height", "m, H: height of the sample box",
               [](S& s) -> double& { return sections(s).sample.height; }),
      positive("sample.unit_weight", "N/m^3, gamma_t: the sample's specific weight (eq. 6)",
               [](S& s) -> double& { return sections(s).sample.unit_weight; }),
      optional_positive(
          "sample.gate_position", "m, x of the gate (unset: sample.length)",
          [](S& s) -> std::optional<double>& { return sections(s).sample.gate_position; }),
      text("sample.mass_basis",
           "\"grading\": eq. 6's count of grains drawn from the grading, weighing what they "
           "weigh (1.11 x V_t gamma_t for 10-20 mm uniform in number; the readme's ensemble, "
           "calibration and campaign tables); \"eq6\": their sizes scaled by one factor so "
           "that the sample weighs the count x one D50 sphere = V_t gamma_t, as the paper "
           "states (the readme's paper tables, tools/reproduce.sh paper)",
           {"grading", "eq6"}, [](S& s) -> std::string& { return sections(s).sample.mass_basis; }),
      text("sample.packing",
           "a settled_grains.csv (as a run writes at the end of settling) to start the flow "
           "from, its grains as they lie, instead of placing and settling a sample; a path "
           "from the working directory (\"\": place and settle)",
           {}, [](S& s) -> std::string& { return sections(s).sample.packing; }),
  };
}

std::vector<Key> settling_keys() {
  using S = ScenarioSpec;
  return {
      number("settling.damping", "numerical damping while settling (yade's NewtonIntegrator)", 0, 1,
             false, true, [](S& s) -> double& { return sections(s).settling.damping; }),
      positive("settling.speed_threshold", "m/s, settling ends when the fastest grain is slower",
               [](S& s) -> double& { return sections(s).settling.speed_threshold; }),
      positive("settling.max_time", "s, settling ends at the latest after this",
               [](S& s) -> double& { return sections(s).settling.max_time; }),
  };
}

void append(std::vector<Key>& to, std::vector<Key> keys) {
  for (Key& k : keys) to.push_back(std::move(k));
}

// the order `talus keys` prints: the flume's geometry and sample, the shared grain and
// contact, settling, the shared run and report, then each wall surface's material.
std::vector<Key> build_keys() {
  std::vector<Key> k = {scenario::kind_key(
      "which scenario kind runs it (src/kinds/kinds.cpp): the flume test of the paper", {"flume"})};
  append(k, geometry_and_sample_keys());
  append(k, scenario::grain_keys());
  append(k, scenario::contact_keys());
  append(k, settling_keys());
  append(k, scenario::run_keys());
  append(k, scenario::report_keys());
  for (auto [name, member] : {std::pair{"base", &WallsSpec::base},
                              {"sides", &WallsSpec::sides},
                              {"back", &WallsSpec::back},
                              {"end", &WallsSpec::end},
                              {"gate", &WallsSpec::gate},
                              {"barrier", &WallsSpec::barrier}}) {
    append(k, surface_keys(name, member));
  }
  return k;
}

}  // namespace

scenario::KindTable kind_table() {
  return {"flume", build_keys(), key_rules()};
}

}  // namespace talus::flume
