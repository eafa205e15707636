#include "wire_net_tensile.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "engine/clump_template.h"
#include "engine/world.h"

namespace talus::verification {
namespace {

// a csv file of a header and rows of fields, as text: nodes.csv and links.csv hold words.
struct TextTable {
  std::filesystem::path file;
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // each row's line in the file

  int column(const std::string& name) const {
    for (size_t c = 0; c < names.size(); ++c)
      if (names[c] == name) return static_cast<int>(c);
    throw std::runtime_error(file.string() + ": no column '" + name + "'");
  }
  double number(size_t row, const std::string& name) const {
    const std::string& text = rows[row][column(name)];
    size_t used = 0;
    double x = 0;
    try {
      x = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || !std::isfinite(x))
      throw std::runtime_error(file.string() + ":" + std::to_string(lines[row]) + ": " + name +
                               " = '" + text + "' is not a finite number");
    return x;
  }
  const std::string& text(size_t row, const std::string& name) const {
    return rows[row][column(name)];
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

TextTable read_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  TextTable t{file, {}, {}, {}};
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields = split(line);
    if (t.names.empty()) {
      t.names = std::move(fields);
      continue;
    }
    if (fields.size() != t.names.size())
      throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": " +
                               std::to_string(fields.size()) + " fields, the header has " +
                               std::to_string(t.names.size()));
    t.rows.push_back(std::move(fields));
    t.lines.push_back(number);
  }
  if (t.names.empty()) throw std::runtime_error(file.string() + ": empty");
  return t;
}

const nlohmann::json& field(const nlohmann::json& j, const std::string& name,
                            const std::filesystem::path& file) {
  if (!j.is_object() || !j.contains(name))
    throw std::runtime_error(file.string() + ": no field '" + name + "'");
  return j.at(name);
}

WireSpec wire_from(const nlohmann::json& m, bool double_twist, const std::filesystem::path& file) {
  WireSpec w;
  w.diameter = field(m, "diameter_m", file).get<double>();
  for (const auto& p : field(m, "strain_stress_pa", file))
    w.curve.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
  w.double_twist = double_twist;
  w.twist.lambda_eps = field(m, "lambda_eps", file).get<double>();
  w.twist.lambda_k = field(m, "lambda_k", file).get<double>();
  w.twist.poisson = field(m, "poisson", file).get<double>();
  return w;
}

// the net in a talus world: free nodes as bodies, held and pulled nodes as anchors.
struct NetWorld {
  std::unique_ptr<World> world;
  std::vector<long> body_of;         // per yade node: its body, or -1
  std::vector<long> anchor_of;       // per yade node: its anchor, or -1
  std::vector<int> link_id;          // per talus link: yade's link id
  std::vector<Index> pulled, fixed;  // anchors, in yade's node order
  std::vector<Vec3> pulled_start;    // unit: m
  int left_out = 0;
};

NetWorld build_net(const NetRecord& r, double damping) {
  Model m;
  m.gravity = Vec3::Zero();  // as yade's check
  m.shapes = {node_template()};
  m.wires = {r.mesh, r.twist, r.border};
  m.skin = 0.01;  // unit: m; nodes touch no node, so lists only ever hold far pairs
  NetWorld net;
  net.world = std::make_unique<World>(m);
  World& w = *net.world;
  w.set_time_step(r.dt);
  w.set_numerical_damping(damping);
  const double modulus = r.mesh.curve.front().stress / r.mesh.curve.front().strain;  // Pa
  for (const NetNode& n : r.nodes) {
    long body = -1, anchor = -1;
    if (n.role == NodeRole::free) {
      BodyPose pose;
      pose.position = n.position;  // at rest: the start velocities come after a set-up step
      body = static_cast<long>(w.add_node(0, 2 * n.radius, n.mass, modulus, pose));
    } else {
      anchor = static_cast<long>(w.add_anchor(n.position));
      (n.role == NodeRole::pulled ? net.pulled : net.fixed).push_back(static_cast<Index>(anchor));
      if (n.role == NodeRole::pulled) net.pulled_start.push_back(n.position);
    }
    net.body_of.push_back(body);
    net.anchor_of.push_back(anchor);
  }
  for (const NetLink& l : r.links) {
    const long ba = net.body_of[l.a], bb = net.body_of[l.b];
    const Index wire = static_cast<Index>(wire_of(l));
    if (ba < 0 && bb < 0) {
      ++net.left_out;
      continue;
    }
    if (ba >= 0 && bb >= 0)
      w.add_link(static_cast<Index>(ba), static_cast<Index>(bb), wire, l.rest_length);
    else if (ba >= 0)
      w.add_anchor_link(static_cast<Index>(ba), static_cast<Index>(net.anchor_of[l.b]), wire,
                        l.rest_length);
    else
      w.add_anchor_link(static_cast<Index>(bb), static_cast<Index>(net.anchor_of[l.a]), wire,
                        l.rest_length);
    net.link_id.push_back(l.id);
  }
  return net;
}

// yade's segment points interpolated at elongation u (m), the last point's past it.
double interpolate(const std::vector<CurvePoint>& c, double u) {
  for (size_t i = 1; i < c.size(); ++i) {
    if (u <= c[i].elongation) {
      const double f = (u - c[i - 1].elongation) / (c[i].elongation - c[i - 1].elongation);
      return c[i - 1].force + f * (c[i].force - c[i - 1].force);
    }
  }
  return c.back().force;
}

}  // namespace

int wire_of(const NetLink& link) {
  if (link.border) return 2;
  return link.double_twist ? 1 : 0;
}

NetRecord read_net_record(const std::filesystem::path& folder) {
  NetRecord r;
  const std::filesystem::path meta_file = folder / "materials.json";
  std::ifstream meta_in(meta_file);
  if (!meta_in) throw std::runtime_error(meta_file.string() + ": cannot be read");
  nlohmann::json meta;
  try {
    meta = nlohmann::json::parse(meta_in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(meta_file.string() + ": " + e.what());
  }
  try {
    std::map<std::string, nlohmann::json> materials;
    for (const auto& m : field(meta, "materials", meta_file))
      materials[field(m, "name", meta_file).get<std::string>()] = m;
    if (!materials.count("mesh") || !materials.count("border"))
      throw std::runtime_error(meta_file.string() + ": materials 'mesh' and 'border' needed");
    r.mesh = wire_from(materials["mesh"], false, meta_file);
    r.twist = wire_from(materials["mesh"], true, meta_file);
    r.border = wire_from(materials["border"], false, meta_file);
    const nlohmann::json& loading = field(meta, "loading", meta_file);
    r.dt = field(loading, "dt_s", meta_file).get<double>();
    r.speed = field(loading, "speed_mps", meta_file).get<double>();
    r.damping = field(loading, "cundall_damping", meta_file).get<double>();
    r.record_every = field(loading, "record_every_steps", meta_file).get<long>();
    if (field(loading, "gravity", meta_file).get<double>() != 0)
      throw std::runtime_error(meta_file.string() + ": loading.gravity must be 0");
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(meta_file.string() + ": " + e.what());
  }
  if (!(r.dt > 0) || !(r.speed > 0) || !(r.record_every > 0) || !(r.damping >= 0))
    throw std::runtime_error(meta_file.string() + ": dt, speed, record_every must be > 0");

  const TextTable nodes = read_table(folder / "nodes.csv");
  for (size_t i = 0; i < nodes.rows.size(); ++i) {
    if (nodes.number(i, "id") != static_cast<double>(i))
      throw std::runtime_error(nodes.file.string() + ":" + std::to_string(nodes.lines[i]) +
                               ": ids must run 0, 1, ... in order");
    NetNode n;
    n.position = Vec3(nodes.number(i, "x_m"), nodes.number(i, "y_m"), nodes.number(i, "z_m"));
    n.radius = nodes.number(i, "radius_m");
    n.mass = nodes.number(i, "mass_kg");
    n.vy0 = nodes.number(i, "vy0_mps");
    const std::string& role = nodes.text(i, "role");
    if (role == "fixed")
      n.role = NodeRole::fixed;
    else if (role == "pulled")
      n.role = NodeRole::pulled;
    else if (role == "free")
      n.role = NodeRole::free;
    else
      throw std::runtime_error(nodes.file.string() + ":" + std::to_string(nodes.lines[i]) +
                               ": role = '" + role + "', not fixed, pulled or free");
    r.nodes.push_back(n);
  }
  const TextTable links = read_table(folder / "links.csv");
  for (size_t i = 0; i < links.rows.size(); ++i) {
    NetLink l;
    l.id = static_cast<int>(links.number(i, "link"));
    l.a = static_cast<int>(links.number(i, "a"));
    l.b = static_cast<int>(links.number(i, "b"));
    l.rest_length = links.number(i, "rest_length_m");
    l.border = links.text(i, "material") == "border";
    l.double_twist = links.number(i, "double_twist") != 0;
    l.kn = links.number(i, "kn_n_per_m");
    const int n = static_cast<int>(r.nodes.size());
    if (l.id != static_cast<int>(i) || l.a < 0 || l.a >= n || l.b < 0 || l.b >= n || l.a == l.b)
      throw std::runtime_error(links.file.string() + ":" + std::to_string(links.lines[i]) +
                               ": link ids must run 0, 1, ... and join two different nodes");
    r.links.push_back(l);
  }
  const TextTable curves = read_table(folder / "link_curves.csv");
  r.curves.resize(r.links.size());
  for (size_t i = 0; i < curves.rows.size(); ++i) {
    const int k = static_cast<int>(curves.number(i, "link"));
    if (k < 0 || k >= static_cast<int>(r.links.size()))
      throw std::runtime_error(curves.file.string() + ":" + std::to_string(curves.lines[i]) +
                               ": no link " + std::to_string(k));
    r.curves[k].push_back({curves.number(i, "elongation_m"), curves.number(i, "force_n")});
  }
  const TextTable record = read_table(folder / "force_displacement.csv");
  for (size_t i = 0; i < record.rows.size(); ++i) {
    PullRow row;
    row.time = record.number(i, "time_s");
    row.step = static_cast<long>(record.number(i, "step"));
    row.displacement = record.number(i, "displacement_m");
    row.force_pulled = record.number(i, "force_pulled_n");
    row.force_fixed = record.number(i, "force_fixed_n");
    row.broken = static_cast<int>(record.number(i, "broken_links"));
    r.yade.push_back(row);
  }
  const TextTable breaks = read_table(folder / "breaks.csv");
  for (size_t i = 0; i < breaks.rows.size(); ++i)
    r.yade_breaks.push_back({static_cast<int>(breaks.number(i, "link")), breaks.number(i, "time_s"),
                             breaks.number(i, "displacement_m"),
                             static_cast<long>(breaks.number(i, "step"))});
  return r;
}

CurveCheck check_link_curves(const NetRecord& record) {
  NetWorld net = build_net(record, record.damping);
  const World& w = *net.world;
  const LinkArrays& l = w.state().links;
  const WireTableView table(w.wire_table());
  CurveCheck check;
  auto note = [&](double talus, double yade, int link) {
    const double rel = std::abs(talus - yade) / std::abs(yade);
    if (!(rel <= check.worst_relative)) {
      check.worst_relative = rel;
      check.worst_link = link;
    }
  };
  for (size_t k = 0; k < l.size(); ++k) {
    const int id = net.link_id[k];
    const std::vector<CurvePoint>& c = record.curves[id];
    const int curve = static_cast<int>(l.wire[k]);
    const double rest = l.rest_length[k], area = l.force_area[k];
    note(area * table.modulus[curve] / rest, record.links[id].kn, id);
    for (size_t i = 1; i < c.size(); ++i) {
      for (double f : {0.5, 1 - 1e-6}) {
        const double u = c[i - 1].elongation + f * (c[i].elongation - c[i - 1].elongation);
        WireState fresh;
        note(wire_step(table, curve, area, u / rest, fresh), interpolate(c, u), id);
        ++check.points;
      }
    }
    WireState fresh;
    check.unbroken_past_the_end +=
        wire_step(table, curve, area, c.back().elongation * (1 + 1e-6) / rest, fresh) != 0;
    ++check.links;
  }
  return check;
}

PullRun run_pull(const NetRecord& r, const PullOptions& options) {
  const int threads_before = omp_get_max_threads();
  omp_set_num_threads(options.threads);
  NetWorld net = build_net(r, options.damping < 0 ? r.damping : options.damping);
  World& w = *net.world;
  PullRun run;
  run.links = static_cast<int>(net.link_id.size());
  run.left_out = net.left_out;
  run.bodies = static_cast<int>(w.state().bodies.size());
  run.anchors = static_cast<int>(w.state().links.anchor_position.size());
  // a set-up step at rest (yade's two): the world's first force pass is made at the start,
  // before any anchor moves. then the start velocities, as yade's strainer sets them.
  w.step();
  {
    BodyArrays& b = w.state().bodies;
    for (size_t i = 0; i < r.nodes.size(); ++i)
      if (net.body_of[i] >= 0) b.velocity[net.body_of[i]] = Vec3(0, r.nodes[i].vy0, 0);
  }
  std::vector<std::uint8_t> seen(net.link_id.size(), 0);
  auto record = [&](long n) {
    PullRow row;
    row.step = n;
    row.time = static_cast<double>(n) * r.dt;
    row.displacement = row.time * r.speed;
    const std::vector<Vec3>& f = w.anchor_forces();
    for (Index a : net.pulled) row.force_pulled -= f[a].y();
    for (Index a : net.fixed) row.force_fixed += f[a].y();
    const LinkArrays& l = w.state().links;
    std::vector<PullBreak> now;
    for (size_t k = 0; k < l.size(); ++k) {
      row.broken += l.broken[k];
      if (l.broken[k] && !seen[k]) {
        seen[k] = 1;
        now.push_back({net.link_id[k], row.time, row.displacement, n});
      }
    }
    std::sort(now.begin(), now.end(), [](auto& x, auto& y) { return x.link < y.link; });
    run.breaks.insert(run.breaks.end(), now.begin(), now.end());
    run.rows.push_back(row);
  };
  const double per_step = r.dt * r.speed;  // unit: m
  long steps = static_cast<long>(std::ceil(options.max_displacement / per_step));
  steps += (r.record_every - steps % r.record_every) % r.record_every;  // end on a record
  const auto start = std::chrono::steady_clock::now();
  record(0);
  long n = 0;
  while (n < steps) {
    ++n;
    const double y = static_cast<double>(n) * per_step;
    for (size_t j = 0; j < net.pulled.size(); ++j)
      w.set_anchor_position(net.pulled[j], net.pulled_start[j] + Vec3(0, y, 0));
    w.step();
    if (n % r.record_every == 0) {
      record(n);
      if (options.stop_at_first_break && run.rows.back().broken > 0) break;
    }
  }
  run.steps = n;
  run.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  omp_set_num_threads(threads_before);
  return run;
}

double force_at(const std::vector<PullRow>& rows, double u) {
  if (rows.empty()) return 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    if (u <= rows[i].displacement) {
      const double span = rows[i].displacement - rows[i - 1].displacement;
      const double f = span > 0 ? (u - rows[i - 1].displacement) / span : 1.0;
      return rows[i - 1].force_pulled + f * (rows[i].force_pulled - rows[i - 1].force_pulled);
    }
  }
  return rows.back().force_pulled;
}

namespace {

// the peak of the rise (the largest force before the first record with a broken link) and
// the first break's record.
void rise_of(const std::vector<PullRow>& rows, double& peak, double& at, double& first_break) {
  peak = 0, at = 0, first_break = -1;
  for (const PullRow& row : rows) {
    if (row.broken > 0) {
      first_break = row.displacement;
      return;
    }
    if (row.force_pulled > peak) peak = row.force_pulled, at = row.displacement;
  }
}

}  // namespace

PullComparison compare_pulls(const NetRecord& record, const PullRun& talus, double fraction) {
  PullComparison c;
  rise_of(record.yade, c.peak_yade, c.peak_displacement_yade, c.break_displacement_yade);
  rise_of(talus.rows, c.peak_talus, c.peak_displacement_talus, c.break_displacement_talus);
  if (!record.yade_breaks.empty()) c.first_link_yade = record.yade_breaks.front().link;
  if (!talus.breaks.empty()) c.first_link_talus = talus.breaks.front().link;
  double sum = 0;
  for (const PullRow& row : record.yade) {
    if (!(row.displacement > 0) || row.displacement > fraction * c.peak_displacement_yade) continue;
    const double rel =
        (force_at(talus.rows, row.displacement) - row.force_pulled) / row.force_pulled;
    sum += rel;
    ++c.compared;
    if (std::abs(rel) > c.worst_relative)
      c.worst_relative = std::abs(rel), c.worst_at = row.displacement;
  }
  c.mean_relative = c.compared > 0 ? sum / c.compared : 0;
  return c;
}

}  // namespace talus::verification
