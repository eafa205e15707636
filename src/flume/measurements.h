#pragma once
// what the flume kind measures of the grains and the sensors each interval, as plain functions
// of the state, over the grains (a net's nodes are bodies too, of another shape): the settling
// speed, the x-momentum, the settled surface, the flow window, each
// barrier's row of forces and the overflow past it. sums run in stable-id order, so a thread
// count or a sort changes no number.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/sensors.h"
#include "engine/state.h"
#include "flume/geometry.h"
#include "flume/obstacles.h"

namespace talus::flume {

// the flow-thickness window of the paper: grains 0.40-0.50 m upstream of the wall, every 5 ms.
inline constexpr double window_upstream_far = 0.50, window_upstream_near = 0.40;  // m
inline constexpr double window_interval = 0.005;                                  // s

// m/s, the fastest grain's speed: settling ends when it falls below settling.speed_threshold.
double fastest_speed(const State& s);

// kg m/s, sum m v_x over the bodies: the grains and a net's nodes.
double momentum_x(const State& s);

// the highest grain top in 1 cm bins of x behind the gate (m): run.json's settled_surface.
nlohmann::json surface_profile(const State& s, double gate);

// the flow_window.csv rows at time t: each grain whose centre lies in [far, near] of x (m), by id.
std::string window_rows(const State& s, double t, double far, double near);

// a barrier's row: its segments, F_total = their sum, M = sum F_i h_i about its foot (N/m,
// N m/m); i is its sensor's index, width the flume's (m).
std::vector<double> barrier_row(const SensorSums& sums, size_t i, const Barrier& b, double width);

// an obstacles.csv row: per obstacle Fx, Fy, Fz (N), Mx, My, Mz (N m about its centre), the
// grains' force and moment on it, means over the steps summed; its sensors are the three from
// `first` + 3 o (obstacles.h).
std::vector<double> obstacle_row(const SensorSums& sums, size_t first, size_t count);

// obstacles.csv's header: t, then "<name>_Fx", ... "<name>_Mz" per obstacle.
std::string obstacles_header(const std::vector<PlacedObstacle>& obstacles);

// run.json's "obstacles": each one's name, walls, box, moment point and its columns' file.
nlohmann::json obstacles_json(const std::vector<PlacedObstacle>& obstacles);

// kg of grains whose centre lies downslope of each barrier's plane (past the end wall: thrown
// out of the flume).
std::vector<double> overflow(const State& state, const std::vector<Barrier>& barriers);

}  // namespace talus::flume
