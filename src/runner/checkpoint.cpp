#include "runner/checkpoint.h"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <type_traits>

#include "runner/output_files.h"

namespace talus::runner {
namespace {

constexpr char magic[8] = {'T', 'A', 'L', 'U', 'S', 'C', 'K', 'P'};
// 2: stable ids of bodies and spheres; 3: the sensors' sums (a stop between two steps); 4: no
// per-sphere force and torque (the step keeps none).
constexpr std::uint32_t version = 4;

// fnv-1a, 64 bit: enough to catch truncation and flipped bytes.
std::uint64_t checksum(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void text(const std::string& s) {
    pod<std::uint64_t>(s.size());
    out += s;
  }
  template <class T>
  void list(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    for (const T& x : v) item(x);
  }
  std::string out;

 private:
  template <class T>
  void item(const T& x) {
    pod(x);
  }
  void item(const Vec3& x) { pod(x.x()), pod(x.y()), pod(x.z()); }
  void item(const Quat& q) { pod(q.w()), pod(q.x()), pod(q.y()), pod(q.z()); }
  void item(const SensorReading& r) {
    list(r.bin_load);
    item(r.force);
    pod(r.moment);
  }
};

class Reader {
 public:
  explicit Reader(const std::string& bytes) : in(bytes) {}
  template <class T>
  T pod() {
    T v;
    need(sizeof(T));
    std::memcpy(&v, in.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
  }
  std::string text() {
    const auto n = pod<std::uint64_t>();
    need(n);
    std::string s = in.substr(at, n);
    at += n;
    return s;
  }
  template <class T>
  void list(std::vector<T>& v) {
    const auto n = pod<std::uint64_t>();
    need(n);  // every item is at least a byte: a corrupt count cannot allocate wildly
    v.resize(n);
    for (T& x : v) item(x);
  }
  bool done() const { return at == in.size(); }

 private:
  void need(size_t n) const {
    if (in.size() - at < n) throw CheckpointError("truncated");
  }
  template <class T>
  void item(T& x) {
    x = pod<T>();
  }
  void item(Vec3& x) {
    const double a = pod<double>(), b = pod<double>(), c = pod<double>();
    x = Vec3(a, b, c);
  }
  void item(Quat& q) {
    const double w = pod<double>(), x = pod<double>(), y = pod<double>(), z = pod<double>();
    q = Quat(w, x, y, z);
  }
  void item(SensorReading& r) {
    list(r.bin_load);
    item(r.force);
    r.moment = pod<double>();
  }
  const std::string& in;
  size_t at = 0;
};

// one list of field pointers, so that writing and reading cannot drift apart.
template <class Io, class S>
void state_fields(Io& io, S& s) {
  for_each_body_array(s.bodies, [&](auto& v) { io.list(v); });
  for_each_sphere_array(s.spheres, [&](auto& v) { io.list(v); });
  io.list(s.pairs.a), io.list(s.pairs.b), io.list(s.pairs.spring);
  io.list(s.wall_pairs.sphere), io.list(s.wall_pairs.wall), io.list(s.wall_pairs.spring);
}

// a world's links (a net) as an optional section after everything else, behind its own tag,
// written only when the world has links or anchors: a checkpoint of a world without them
// keeps the bytes of this version, and a reader that knows no links refuses one with them
// ("trailing bytes") instead of dropping the net. a version number would have changed every
// checkpoint's header for a section most runs never write.
constexpr std::uint64_t links_tag = 0x31534b4e494c5441ull;  // "ATLINKS1"

template <class Io, class L>
void link_fields(Io& io, L& links) {
  for_each_link_array(links, [&](auto& v) { io.list(v); });
}

// the links' lists all of one length, and every index within the state it came with: a
// corrupt file could otherwise send the link stage outside its arrays.
void check_links(const State& s) {
  const LinkArrays& l = s.links;
  const size_t m = l.size();
  for (size_t n :
       {l.b.size(), l.to_anchor.size(), l.wire.size(), l.rest_length.size(), l.force_area.size(),
        l.plastic_strain.size(), l.largest_strain.size(), l.broken.size(), l.tension.size()})
    if (n != m) throw CheckpointError("link lists of different lengths");
  if (l.anchor_force.size() != l.anchor_position.size())
    throw CheckpointError("anchor lists of different lengths");
  const size_t bodies = s.bodies.size(), anchors = l.anchor_position.size();
  for (size_t k = 0; k < m; ++k) {
    if (l.a[k] >= bodies || l.b[k] >= (l.to_anchor[k] ? anchors : bodies))
      throw CheckpointError("a link to a body or anchor that does not exist");
  }
}

}  // namespace

std::string frame_checkpoint_payload(const std::string& payload) {
  std::string bytes(magic, sizeof magic);
  bytes.append(reinterpret_cast<const char*>(&version), sizeof version);
  const std::uint64_t sum = checksum(payload);
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return bytes + payload;
}

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c) {
  Writer w;
  w.text(c.scenario_json);
  w.text(c.progress_json);
  w.list(c.part_lengths);
  w.pod(c.state.time);
  w.pod(c.state.step);
  w.pod(c.state.neighbour_builds);
  state_fields(w, c.state);
  w.list(c.sensor_reading);
  w.list(c.wall_force);
  w.pod(c.sensor_steps);
  const LinkArrays& links = c.state.links;
  if (links.size() > 0 || !links.anchor_position.empty()) {
    w.pod(links_tag);
    link_fields(w, links);
    w.pod(links.broken_energy);
  }
  // through checkpoint.bin.part: a failed write keeps the last one.
  write_file(file, frame_checkpoint_payload(w.out));
}

Checkpoint parse_checkpoint(const std::string& bytes, const std::string& name) {
  const size_t header = sizeof magic + sizeof version + sizeof(std::uint64_t);
  if (bytes.size() < header || std::memcmp(bytes.data(), magic, sizeof magic) != 0)
    throw CheckpointError(fmt::format("{}: not a talus checkpoint", name));
  std::uint32_t found_version;
  std::uint64_t sum;
  std::memcpy(&found_version, bytes.data() + sizeof magic, sizeof found_version);
  std::memcpy(&sum, bytes.data() + sizeof magic + sizeof version, sizeof sum);
  if (found_version != version)
    throw CheckpointError(fmt::format("{}: checkpoint version {} (this talus reads {})", name,
                                      found_version, version));
  const std::string payload = bytes.substr(header);
  if (checksum(payload) != sum)
    throw CheckpointError(
        fmt::format("{}: checksum mismatch: the checkpoint is truncated or corrupted", name));
  Checkpoint c;
  try {
    Reader r(payload);
    c.scenario_json = r.text();
    c.progress_json = r.text();
    r.list(c.part_lengths);
    c.state.time = r.pod<double>();
    c.state.step = r.pod<long long>();
    c.state.neighbour_builds = r.pod<long long>();
    state_fields(r, c.state);
    r.list(c.sensor_reading);
    r.list(c.wall_force);
    c.sensor_steps = r.pod<long long>();
    if (!r.done()) {
      if (r.pod<std::uint64_t>() != links_tag) throw CheckpointError("trailing bytes");
      link_fields(r, c.state.links);
      c.state.links.broken_energy = r.pod<double>();
      check_links(c.state);
    }
    if (!r.done()) throw CheckpointError("trailing bytes");
  } catch (const CheckpointError& e) {
    throw CheckpointError(fmt::format("{}: unreadable checkpoint ({})", name, e.what()));
  }
  return c;
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(fmt::format("{}: no checkpoint to resume from", file.string()));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_checkpoint(bytes, file.string());
}

}  // namespace talus::runner
