// the "box" workload of bench/workloads.py: spheres of 10-20 mm settled in a closed
// 1.0 x 0.3 x 0.6 m box, then a fixed number of steps from rest, timed. yade (bench/box.yade.py)
// and lammps (bench/box.lammps) run the same settled file with the same dt and steps.
//   box_workload settle --spheres 10000 --out build/bench/box-settled.txt
//   box_workload time --in build/bench/box-settled.txt --steps 2000 --threads 1
//   box_workload law --in build/bench/box-settled.txt   (constants for the other codes)
#include <omp.h>
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/contact_law.h"
#include "engine/restitution.h"
#include "engine/time_step.h"
#include "engine/world.h"

namespace {

using namespace talus;
using Clock = std::chrono::steady_clock;

// the workload's constants; the other codes get theirs from `law` and the file header.
constexpr double box_x = 1.0, box_y = 0.3, box_z = 0.6;  // unit: m
constexpr double d_min = 0.010, d_max = 0.020;           // unit: m, uniform
constexpr double density = 2700;                         // unit: kg/m^3
constexpr double grain_modulus = 1e8;                    // unit: Pa, k_i = E d_i
constexpr double wall_modulus = 1e9;                     // unit: Pa, k_wall = E_wall d
constexpr double friction_deg = 30;                      // grain-grain and grain-wall
constexpr double restitution = 0.3;
constexpr double kt_over_kn = 2.0 / 7.0;
constexpr double dt_factor = 0.1;  // dt = 0.1 min sqrt(m_eff / k_n): the flume runs' c_dt until
// 503fe23 (0.3 since), kept so that the rows of bench/results.csv compare across commits

WallMaterial wall_material() {
  return {wall_modulus, friction_deg};
}

// tiles: the settled box copied tx x ty times side by side (the scaling runs, 10k/40k/160k
// spheres), in one box that holds them all; a tile's spheres keep clear of its old walls.
Model box_model(int tx = 1, int ty = 1, long long sort_interval = 1000) {
  Model m;
  m.contact.dashpot = DashpotStep::continuous;  // the plain dashpot, as lammps and yade run it
  m.gravity = Vec3(0, 0, -9.81);
  m.grain.density = density;
  m.grain.young_modulus = grain_modulus;
  m.grain.friction_deg = friction_deg;
  m.contact.restitution = restitution;
  m.contact.tangential_ratio = kt_over_kn;
  m.contact.damping_mass = DampingMass::body;  // a sphere's body is itself
  m.shapes = {sphere_template()};
  m.skin = 0.001;                   // the flume runs' default; lammps and yade get the same 1 mm
  m.sort_interval = sort_interval;  // 1000, the flume runs' default: a sort at the first step
  const double margin = 0.05;
  m.domain_lower = Vec3(-margin, -margin, -margin);
  m.domain_upper = Vec3(tx * box_x + margin, ty * box_y + margin, box_z + margin);
  return m;
}

Wall make_wall(const char* name, Vec3 origin, Vec3 u, Vec3 v) {
  Wall w;
  w.name = name;
  w.origin = origin;
  w.edge_u = u;
  w.edge_v = v;
  w.material = wall_material();
  return w;
}

// six walls, each normal u x v into the box (the lid is never touched once settled, but the
// other codes have it too).
std::vector<Wall> box_walls(int tx = 1, int ty = 1) {
  const double X = tx * box_x, Y = ty * box_y, Z = box_z;
  return {
      make_wall("base", {0, 0, 0}, {X, 0, 0}, {0, Y, 0}),
      make_wall("lid", {0, 0, Z}, {0, Y, 0}, {X, 0, 0}),
      make_wall("x=0", {0, 0, 0}, {0, Y, 0}, {0, 0, Z}),
      make_wall("x=X", {X, 0, 0}, {0, 0, Z}, {0, Y, 0}),
      make_wall("y=0", {0, 0, 0}, {0, 0, Z}, {X, 0, 0}),
      make_wall("y=Y", {0, Y, 0}, {X, 0, 0}, {0, 0, Z}),
  };
}

// the law's time step for the smallest sphere, as the flume runs choose it.
double law_time_step(const Model& model, double smallest) {
  const double contact = contact_time_scale(model, model.shapes[0], smallest, {wall_material()});
  return choose_time_step(contact, dt_factor, 1e-3).dt;
}

struct Sphere {
  Vec3 x;
  double r;
};

struct SettledFile {
  double dt = 0;
  std::vector<Sphere> spheres;
};

void write_settled(const std::string& path, const std::vector<Sphere>& spheres, double dt,
                   double settled_time) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  char line[160];
  out << "# talus box workload: settled state, one sphere a line: x y z radius (m)\n";
  std::snprintf(line, sizeof line, "# box %.6g %.6g %.6g\n", box_x, box_y, box_z);
  out << line;
  std::snprintf(line, sizeof line, "# dt %.9e\n", dt);
  out << line;
  out << "# spheres " << spheres.size() << "\n";
  std::snprintf(line, sizeof line,
                "# density %g young_modulus %g wall_young_modulus %g restitution %g "
                "friction_deg %g kt_over_kn %.9g gravity_z -9.81\n",
                density, grain_modulus, wall_modulus, restitution, friction_deg, kt_over_kn);
  out << line;
  std::snprintf(line, sizeof line, "# settled_for_s %.4f\n", settled_time);
  out << line;
  for (const Sphere& s : spheres) {
    std::snprintf(line, sizeof line, "%.9e %.9e %.9e %.9e\n", s.x.x(), s.x.y(), s.x.z(), s.r);
    out << line;
  }
  if (!out) throw std::runtime_error("error writing " + path);
}

SettledFile read_settled(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  SettledFile f;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream words(line);
    if (line[0] == '#') {
      std::string hash, key;
      words >> hash >> key;
      if (key == "dt") words >> f.dt;
      continue;
    }
    Sphere s;
    if (!(words >> s.x.x() >> s.x.y() >> s.x.z() >> s.r) || !(s.r > 0))
      throw std::runtime_error("bad sphere line in " + path + ": " + line);
    f.spheres.push_back(s);
  }
  if (f.spheres.empty()) throw std::runtime_error("no spheres in " + path);
  if (!(f.dt > 0)) throw std::runtime_error("no '# dt' line in " + path);
  return f;
}

// a uniform draw in [0, 1) from the top 53 bits: the same numbers on every standard library
// (std::uniform_real_distribution is not specified bit for bit).
double uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

struct Speeds {
  double fastest = 0, rms = 0;  // unit: m/s
};

Speeds speeds(const World& w) {
  double top = 0, sum = 0;
  for (const Vec3& v : w.state().bodies.velocity) {
    top = std::max(top, v.squaredNorm());
    sum += v.squaredNorm();
  }
  return {std::sqrt(top), std::sqrt(sum / static_cast<double>(w.state().bodies.size()))};
}

// every body to rest, springs kept: a grain rolling on the floor or on the heap's surface would
// go on for seconds under the numerical damping alone, which acts on forces, not on a roll.
void quench(World& w) {
  BodyArrays& b = w.state().bodies;
  for (size_t i = 0; i < b.size(); ++i) {
    b.velocity[i].setZero();
    b.angular_momentum[i].setZero();
    b.angular_velocity[i].setZero();
  }
}

// translational only, as lammps' thermo ke: a check that the codes did the same thing.
double kinetic_energy(const World& w) {
  const BodyArrays& b = w.state().bodies;
  double e = 0;
  for (size_t i = 0; i < b.size(); ++i) e += 0.5 * b.mass[i] * b.velocity[i].squaredNorm();
  return e;
}

long touching(const std::vector<Vec3>& forces) {
  long n = 0;
  for (const Vec3& f : forces) n += f.squaredNorm() > 0;
  return n;
}
long touching_pairs(const World& w) {
  long n = 0;
  for (const std::uint8_t t : w.state().pairs.touching) n += t;
  return n;
}
long touching_walls(const World& w) {
  return touching(w.state().wall_pairs.force);
}

void set_threads(int threads) {
  if (threads > 0) omp_set_num_threads(threads);
}

struct SettleOptions {
  long spheres = 10000;
  std::string out = "build/bench/box-settled.txt";
  std::uint64_t seed = 1;
  double damping = 0.3;       // numerical damping while settling (the flume runs' default)
  double dt_multiple = 2;     // settling dt / workload dt: still 10x below the stability limit
  double quiet_speed = 0.02;  // unit: m/s; settled once the rms speed is lower
  double max_time = 0.6;      // unit: s of simulated time, a cap
  int threads = 0;
};

int settle(const SettleOptions& o) {
  set_threads(o.threads);
  const auto began = Clock::now();
  // a loose lattice: cells of the largest diameter plus a 1 mm gap, a random diameter and a
  // horizontal jitter that stays inside the cell, so that nothing overlaps at the start.
  const double gap = 0.001, cell = d_max + gap;
  const long nx = static_cast<long>(box_x / cell), ny = static_cast<long>(box_y / cell);
  const long per_layer = nx * ny;
  const long layers = (o.spheres + per_layer - 1) / per_layer;
  if (layers * cell > box_z) {
    throw std::runtime_error("the box holds at most " +
                             std::to_string(per_layer * static_cast<long>(box_z / cell)) +
                             " spheres on the starting lattice");
  }
  std::mt19937_64 rng(o.seed);
  World w(box_model());
  double smallest = d_max, top = 0;
  for (long i = 0; i < o.spheres; ++i) {
    const long layer = i / per_layer, ix = (i % per_layer) % nx, iy = (i % per_layer) / nx;
    const double d = d_min + (d_max - d_min) * uniform(rng);
    const double slack = 0.5 * (cell - d);
    BodyPose pose;
    pose.position = Vec3((ix + 0.5) * cell + slack * (2 * uniform(rng) - 1),
                         (iy + 0.5) * cell + slack * (2 * uniform(rng) - 1), (layer + 0.5) * cell);
    w.add_body(0, d, pose);
    smallest = std::min(smallest, d);
    top = std::max(top, pose.position.z());
  }
  w.set_walls(box_walls());
  const double dt = law_time_step(w.model(), smallest);
  const double dt_settle = o.dt_multiple * dt;
  w.set_time_step(dt_settle);
  w.set_numerical_damping(o.damping);
  // the speed test counts once the top layer could have fallen (slower under the damping,
  // which takes a share of gravity away from a falling grain).
  const double fall_time = std::sqrt(2 * top / ((1 - o.damping) * 9.81));
  const long chunk = std::max(1L, std::lround(0.01 / dt_settle));  // 10 ms of simulated time
  std::cerr << "box_workload settle: " << o.spheres << " spheres in " << layers
            << " lattice layers, dt " << dt << " s (settling at " << dt_settle << " s, damping "
            << o.damping << "), " << omp_get_max_threads() << " threads\n";
  Speeds v;
  while (w.state().time < o.max_time) {
    for (long k = 0; k < chunk; ++k) w.step();
    v = speeds(w);
    const double t = w.state().time;
    const bool fallen = t > fall_time;
    std::fprintf(stderr,
                 "  t %.3f s  rms speed %.4f m/s  fastest %.4f m/s  touching %ld  wall %.1f s%s\n",
                 t, v.rms, v.fastest, touching_pairs(w),
                 std::chrono::duration<double>(Clock::now() - began).count(),
                 fallen && v.rms >= o.quiet_speed ? "  (to rest)" : "");
    if (!fallen) continue;
    if (v.rms < o.quiet_speed) break;
    // once the heap has formed, each chunk starts from rest: it ends when 10 ms under gravity
    // from rest leave the heap quiet.
    quench(w);
  }
  if (v.rms >= o.quiet_speed)
    std::cerr << "box_workload settle: not quiet at the cap --max-time " << o.max_time
              << " s (rms speed " << v.rms << " m/s); writing the state anyway\n";
  // damping off, velocities dropped: the timed runs start from rest on these positions.
  w.set_numerical_damping(0);
  std::vector<Sphere> out;
  const auto& s = w.state().spheres;
  for (size_t i = 0; i < s.size(); ++i) out.push_back({s.position[i], s.radius[i]});
  write_settled(o.out, out, dt, w.state().time);
  std::cerr << "box_workload settle: wrote " << o.out << " after "
            << std::chrono::duration<double>(Clock::now() - began).count() << " s\n";
  return 0;
}

// shuffle: the spheres added in a random order (seeded), as grains end up after mixing in a
// flow without a sort; 0 keeps the file's order.
World world_from(const SettledFile& f, double dt, int tiles, long long sort_interval,
                 unsigned shuffle) {
  World w(box_model(tiles, tiles, sort_interval));
  std::vector<BodyPose> poses;
  std::vector<double> diameters;
  for (int ty = 0; ty < tiles; ++ty) {
    for (int tx = 0; tx < tiles; ++tx) {
      for (const Sphere& s : f.spheres) {
        BodyPose pose;  // at rest
        pose.position = s.x + Vec3(tx * box_x, ty * box_y, 0);
        poses.push_back(pose);
        diameters.push_back(2 * s.r);
      }
    }
  }
  std::vector<size_t> order(poses.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (shuffle != 0) std::shuffle(order.begin(), order.end(), std::mt19937_64(shuffle));
  for (size_t i : order) w.add_body(0, diameters[i], poses[i]);
  w.set_walls(box_walls(tiles, tiles));
  w.set_time_step(dt);
  w.set_numerical_damping(0);
  return w;
}

// peak resident set of this process so far.
long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // unit: KiB on linux
}

int time_steps(const std::string& in, long steps, int threads, int tiles, long long sort_interval,
               unsigned shuffle) {
  set_threads(threads);
  const SettledFile f = read_settled(in);
  World w = world_from(f, f.dt, tiles, sort_interval, shuffle);
  // one untimed step builds the neighbour lists and first forces (lammps' setup, yade's first
  // collider pass); then the timed steps.
  w.step();
  const auto began = Clock::now();
  for (long k = 0; k < steps; ++k) w.step();
  const double wall = std::chrono::duration<double>(Clock::now() - began).count();
  const size_t count = w.state().spheres.size();
  const double n = static_cast<double>(count);
  std::printf("talus box: %zu spheres (%d x %d tiles), %ld steps of %.6e s, %d threads\n", count,
              tiles, tiles, steps, f.dt, omp_get_max_threads());
  const Speeds v = speeds(w);
  std::printf(
      "  at the end: %ld touching sphere pairs of %zu candidates + %ld sphere-wall of %zu, rms "
      "speed %.4f m/s, fastest %.4f m/s, neighbour builds %lld\n",
      touching_pairs(w), w.state().pairs.size(), touching_walls(w), w.state().wall_pairs.size(),
      v.rms, v.fastest, w.state().neighbour_builds);
  std::printf("  stage seconds:");
  for (size_t s = 0; s < stage_names.size(); ++s)
    std::printf(" %s %.3f", std::string(stage_names[s]).c_str(), w.stage_seconds()[s]);
  std::printf("\n  wall %.4f s, %.2f ns per sphere-step\n", wall, wall * 1e9 / (n * steps));
  // the line bench/workloads.py reads.
  std::printf(
      "BENCH code=talus threads=%d spheres=%zu steps=%ld dt_s=%.9e wall_s=%.6f ke_j=%.4e "
      "rss_kb=%ld\n",
      omp_get_max_threads(), count, steps, f.dt, wall, kinetic_energy(w), peak_rss_kb());
  return 0;
}

// the constants the other codes need, as shell assignments. lammps' gran/hooke/history has ONE
// kn and one gamman (per unit m_eff) for every pair: they are talus' values for a pair of
// spheres of the mean diameter (and such a sphere against a wall); yade's ViscElMat takes E, kt/kn
// and epsilon itself, per pair.
int law(const std::string& in) {
  const SettledFile f = read_settled(in);
  double mean_d = 0;
  for (const Sphere& s : f.spheres) mean_d += 2 * s.r;
  mean_d /= static_cast<double>(f.spheres.size());
  const double zeta = damping_ratio_for_restitution(restitution);
  const double mass = density * std::numbers::pi / 6 * mean_d * mean_d * mean_d;
  const double k = grain_modulus * mean_d;
  const double kn = series_stiffness(k, k);
  const double kn_wall = series_stiffness(k, wall_modulus * mean_d);
  const double meff = 0.5 * mass;  // two equal spheres; against a wall, the sphere's mass
  std::printf("dt=%.9e\n", f.dt);
  std::printf("spheres=%zu\n", f.spheres.size());
  std::printf("mean_diameter=%.9e\n", mean_d);
  std::printf("damping_ratio=%.9e\n", zeta);
  std::printf("friction=%.9e\n", std::tan(friction_deg * std::numbers::pi / 180));
  std::printf("kt_over_kn=%.9e\n", kt_over_kn);
  std::printf("lmp_kn=%.9e\n", kn);
  std::printf("lmp_kt=%.9e\n", kt_over_kn * kn);
  std::printf("lmp_gamman=%.9e\n", 2 * zeta * std::sqrt(kn / meff));  // c_n / m_eff, 1/s
  std::printf("lmp_kn_wall=%.9e\n", kn_wall);
  std::printf("lmp_kt_wall=%.9e\n", kt_over_kn * kn_wall);
  std::printf("lmp_gamman_wall=%.9e\n", 2 * zeta * std::sqrt(kn_wall / mass));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"talus box workload: settle, time, and the law constants for yade and lammps"};
  app.require_subcommand(1);

  SettleOptions so;
  auto* s = app.add_subcommand("settle", "settle the box once and write the state");
  s->add_option("--spheres", so.spheres, "sphere count")->check(CLI::Range(1L, 100000L));
  s->add_option("--out", so.out, "settled state file");
  s->add_option("--seed", so.seed, "random seed of diameters and jitter");
  s->add_option("--damping", so.damping, "numerical damping while settling")
      ->check(CLI::Range(0.0, 0.9));
  s->add_option("--dt-multiple", so.dt_multiple, "settling dt / workload dt")
      ->check(CLI::Range(0.1, 4.0));
  s->add_option("--quiet-speed", so.quiet_speed, "m/s: settled below this rms speed");
  s->add_option("--max-time", so.max_time, "s: simulated time cap")->check(CLI::PositiveNumber);
  s->add_option("--threads", so.threads, "threads (default: OMP_NUM_THREADS or all)");

  std::string in = "build/bench/box-settled.txt";
  long steps = 2000;
  int threads = 0;
  auto* t = app.add_subcommand("time", "time steps from rest on the settled state");
  t->add_option("--in", in, "settled state file");
  t->add_option("--steps", steps, "timed steps")->check(CLI::PositiveNumber);
  t->add_option("--threads", threads, "threads (default: OMP_NUM_THREADS or all)");
  int tiles = 1;
  t->add_option("--tiles", tiles, "N: time N x N copies of the settled box side by side")
      ->check(CLI::Range(1, 8));
  long long sort_interval = 1000;
  t->add_option("--sort-interval", sort_interval, "steps between spatial sorts (0: never)")
      ->check(CLI::NonNegativeNumber);
  unsigned shuffle = 0;
  t->add_option("--shuffle", shuffle, "seed: add the spheres in a random order (0: file order)");

  auto* l = app.add_subcommand("law", "print the contact constants for lammps, as sh");
  l->add_option("--in", in, "settled state file");

  CLI11_PARSE(app, argc, argv);
  try {
    if (s->parsed()) return settle(so);
    if (t->parsed()) return time_steps(in, steps, threads, tiles, sort_interval, shuffle);
    if (l->parsed()) return law(in);
  } catch (const std::exception& e) {
    std::cerr << "box_workload: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
