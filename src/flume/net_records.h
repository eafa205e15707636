#pragma once
// what the flume records of a net each interval: each anchor's load (anchors.csv) and the
// net's row (net.csv): its deflection, the load its anchors carry in all and by edge, the
// energy its wires hold, spent and took as they broke, and the grains past it. the loads are
// the wires' pull at the interval's last step (a wall's are means over the interval).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/links.h"
#include "engine/state.h"
#include "flume/net.h"

namespace talus::flume {

// anchors.csv's header: t, then "<name>_a<k>_Fx", "_Fy", "_Fz" per anchor.
std::string anchors_header(const PlacedNet& net);

// an anchors.csv row (after t): each anchor's load, N, the wires' pull on it; the net's anchors
// are the world's from first_anchor on.
std::vector<double> anchors_row(const State& s, const PlacedNet& net, Index first_anchor);

// net.csv's header: t, then per net its columns (net_row).
std::string net_header(const PlacedNet& net);

// unit: m, per node in id order, the nodes' positions now: where the deflection counts from.
std::vector<Vec3> node_positions(const State& s);

// a net.csv row (after t): deflection (m, the largest node displacement from `start` along the
// net's normal, downslope), the anchors' load summed (Fx, Fy, Fz, N) and its magnitude by edge
// (bottom, left, right, top, N), the wires' energies (elastic, plastic, broken, J), the broken
// wires, and the grains' mass past the net (kg: centres downslope of every node).
std::vector<double> net_row(const State& s, const PlacedNet& net, Index first_anchor,
                            const std::vector<Vec3>& start, const LinkEnergies& energies);

// run.json's "net": the fitted mesh, its counts, its mass and its time scale.
nlohmann::json net_json(const PlacedNet& net, double time_scale_s);

}  // namespace talus::flume
