#pragma once
// yade's wire-net tensile check (data/yade-wire-net: a hexagonal double-twist net, one edge
// held, the opposite edge pulled at a constant speed) rebuilt node for node and link for link
// in a talus world, its run, and the comparison of the two force-displacement curves
// (docs/verification.md, "A wire net pulled apart").
//
// the mapping: a free node is a node body of its own mass and radius; a held or pulled node is
// an anchor (the pulled ones moved by the record's speed before every step, as yade's strainer
// moves them); a wire is a link of the record's rest length, of one of three wires: the mesh
// wire single, the mesh wire double twist (yade's lambda_eps, lambda_k and poisson ratio), the
// border wire single. a link between two anchors would carry nothing (its length never
// changes) and is left out; this net has none. no gravity, yade's dt, damping and start
// velocities.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/vec.h"
#include "engine/wire_law.h"

namespace talus {
class World;
}

namespace talus::verification {

enum class NodeRole { fixed, pulled, free };

struct NetNode {
  Vec3 position{0, 0, 0};  // unit: m, as made
  double radius = 0;       // unit: m
  double mass = 0;         // unit: kg
  NodeRole role = NodeRole::free;
  double vy0 = 0;  // unit: m/s, the y velocity yade starts the node with
};

struct NetLink {
  int id = 0, a = 0, b = 0;  // yade's link and node ids
  double rest_length = 0;    // unit: m
  bool border = false;       // the border wire (else the mesh wire)
  bool double_twist = false;
  double kn = 0;  // unit: N/m, yade's elastic (first-segment and unloading) stiffness
};

struct CurvePoint {
  double elongation;  // unit: m
  double force;       // unit: N
};

// one record of a pull, either code's: the pulled edge's displacement and the net's pull on
// each edge (sums over the edge's nodes along y, > 0 in tension), the links broken so far.
struct PullRow {
  double time = 0;          // unit: s, from the start of the pull
  long step = 0;            // the code's own step count
  double displacement = 0;  // unit: m
  double force_pulled = 0;  // unit: N
  double force_fixed = 0;   // unit: N
  int broken = 0;
};

struct PullBreak {
  int link = 0;  // yade's link id
  double time = 0, displacement = 0;
  long step = 0;  // of the first record that misses the link
};

struct NetRecord {
  std::vector<NetNode> nodes;                   // by yade's id
  std::vector<NetLink> links;                   // by yade's link id
  std::vector<std::vector<CurvePoint>> curves;  // per link, yade's points from the origin
  WireSpec mesh, twist, border;                 // single mesh, double-twist mesh, border wire
  double dt = 0;                                // unit: s
  double speed = 0;                             // unit: m/s, of the pulled edge along y
  double damping = 0;                           // cundall's, yade's NewtonIntegrator
  long record_every = 0;                        // steps
  std::vector<PullRow> yade;                    // force_displacement.csv
  std::vector<PullBreak> yade_breaks;           // breaks.csv, in order
};

// the record's files in `folder`; throws std::runtime_error naming the file (and line) that
// is missing or malformed.
NetRecord read_net_record(const std::filesystem::path& folder);

// the wire each link is made of in the world: 0 mesh single, 1 mesh double twist, 2 border.
int wire_of(const NetLink& link);

// every link's talus curve against yade's: the force of a fresh link (the engine's own wire
// step and force area) at the middle and at the end (1 - 1e-6) of each of yade's segments,
// against yade's points interpolated there, and the elastic stiffness against yade's kn; and
// that each link breaks just past (1 + 1e-6) yade's last point.
struct CurveCheck {
  int links = 0, points = 0;
  double worst_relative = 0;  // the largest |talus - yade| / yade over forces and stiffnesses
  int worst_link = -1;
  int unbroken_past_the_end = 0;  // links still carrying past their last point (0 expected)
};
CurveCheck check_link_curves(const NetRecord& record);

struct PullOptions {
  double max_displacement = 0.10;  // unit: m, of the pulled edge
  bool stop_at_first_break = false;
  int threads = 1;
  double damping = -1;  // cundall's damping; < 0: the record's
};

struct PullRun {
  std::vector<PullRow> rows;  // every record_every steps, from step 0
  std::vector<PullBreak> breaks;
  int links = 0, left_out = 0;  // links made, links between two anchors left out
  int bodies = 0, anchors = 0;
  long steps = 0;
  double wall_seconds = 0;  // of the stepping alone
};

// talus' pull of the record's net, recorded at the record's steps.
PullRun run_pull(const NetRecord& record, const PullOptions& options);

// two curves side by side: the force at each of yade's records from just past 0 to
// `fraction` of yade's peak displacement, talus' interpolated at the same displacement.
struct PullComparison {
  double peak_yade = 0, peak_talus = 0;  // unit: N, the largest force before the first break
  double peak_displacement_yade = 0, peak_displacement_talus = 0;      // unit: m
  double break_displacement_yade = -1, break_displacement_talus = -1;  // first break record, m
  int first_link_yade = -1, first_link_talus = -1;
  double worst_relative = 0;  // the largest |talus - yade| / yade on the rise
  double worst_at = 0;        // unit: m, where
  double mean_relative = 0;   // the mean of (talus - yade) / yade on the rise
  int compared = 0;           // records compared
};
PullComparison compare_pulls(const NetRecord& record, const PullRun& talus, double fraction);

// the force of a record at displacement u (m), linear between records; the last one's past it.
double force_at(const std::vector<PullRow>& rows, double u);

}  // namespace talus::verification
