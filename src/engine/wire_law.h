#pragma once
// the wire law, after yade's WireMat / Law2_ScGeom_WirePhys_WirePM (Bertrand et al. 2008,
// Thoeni et al. 2013): a wire is a tension-only link whose force-elongation curve is the
// material's stress-strain curve times the link's rest length (strain) and the wire's
// cross-section (stress), piecewise linear from (0, 0) through the given points. it unloads
// and reloads along a line of the initial slope from the largest elongation reached (the
// plastic offset is where that line meets zero force), carries no force slack or compressed,
// and breaks past the last point: from then on its force is zero. pure functions over plain
// structs; the link stage (links.h) runs wire_step over its arrays.
//
// the double twist (two wires twisted together, yade's isDoubleTwist with type 0, after
// Bertrand et al. 2008): the curve's first point keeps its strain, every later point's strain
// is multiplied by lambda_eps (the twisted pair fails at a smaller strain), and every force is
// multiplied by k_D / k_S, the ratio of the double twist's initial stiffness
//   k_D = 2 (lambda_k k_h + (1 - lambda_k) k_S)
// to the single wire's k_S = A E_0 / L_0 (E_0 = stress / strain of the first point): lambda_k
// weighs the helix's stiffness k_h = E_0 d / (48 cos a (41/9 (1 + nu) + 17/4 tan^2 a)),
// a = atan(L_0 / (3 pi d)), against the straight wire's, and the factor 2 is the two wires.
// k_h depends on the rest length, so the force scale is the link's (wire_force_area).
#include <string>
#include <string_view>
#include <vector>

namespace talus {

struct StrainStress {
  double strain;  // unit: 1, engineering strain
  double stress;  // unit: Pa
};

struct DoubleTwist {
  double lambda_eps = 0.47;  // unit: 1, in (0, 1]: the strains after the first point scaled
  double lambda_k = 0.73;    // unit: 1, in [0, 1]: the weight of the helix's stiffness
  double poisson = 0.3;      // unit: 1, the wire's poisson ratio, in k_h
};

struct WireSpec {
  // the curve's points after (0, 0), which is implied: strains increasing strictly from > 0,
  // stresses from > 0 and never decreasing (a plateau is allowed, as yade's own curves have).
  std::vector<StrainStress> curve;
  double diameter = 0.0027;  // unit: m, of one wire
  bool double_twist = false;
  DoubleTwist twist;  // read only when double_twist
};

// "" for a spec the law can run, else a message naming the field (after `name`, e.g.
// "net.mesh_wire") and its value.
std::string wire_spec_error(const WireSpec& spec, std::string_view name);

// a curve as the link stage reads it: (0, 0) then the points (the double twist's strains
// mapped), every curve padded to `points` by repeating its last point, so that the stage's
// loop over segments has one length for all links. slope[j] is segment j's, zero past the
// curve's own end.
struct WireTable {
  int points = 0;  // stride of the rows below
  int curves = 0;
  std::vector<double> strain;        // (curves, points), unit: 1
  std::vector<double> stress;        // (curves, points), unit: Pa
  std::vector<double> slope;         // (curves, points), unit: Pa, d stress / d strain
  std::vector<double> modulus;       // (curves), unit: Pa, the initial slope E_0
  std::vector<double> last_strain;   // (curves), unit: 1, past which a link breaks
  std::vector<double> work_density;  // (curves, points), unit: Pa (J/m^3), the area under the
                                     // curve from 0 to point j
};

// every spec's curve in one table (specs valid: wire_spec_error).
WireTable wire_table(const std::vector<WireSpec>& specs);

// unit: m^2; the link's force per stress: the wire's cross-section pi d^2 / 4, times
// k_D / k_S for a double twist (which depends on the rest length, m).
double wire_force_area(const WireSpec& spec, double rest_length);

// what a link keeps from step to step, in strain (elongation / rest length).
struct WireState {
  double plastic_strain = 0;  // unit: 1, where the unloading line meets zero force
  double largest_strain = 0;  // unit: 1, the largest reached (the unloading line's top)
  bool broken = false;
};

// unit: Pa; the curve's stress at strain e by its segments: the loading curve, without
// unloading or breaking. for tests and energies.
double wire_envelope_stress(const WireTable& table, int curve, double strain);

// a table's rows by raw pointer, as the link stage's loop reads them: loads through vectors
// would be repeated after every store of a double (which may alias their pointers).
struct WireTableView {
  int points;
  const double *strain, *stress, *slope, *modulus, *last_strain;
  explicit WireTableView(const WireTable& t)
      : points(t.points),
        strain(t.strain.data()),
        stress(t.stress.data()),
        slope(t.slope.data()),
        modulus(t.modulus.data()),
        last_strain(t.last_strain.data()) {}
};

// unit: N; the tension at `strain` (elongation / rest length) of a link of force area
// `area` (m^2), and its state moved on: the curve on loading past the largest strain, the
// line of slope E_0 through the plastic offset below it, zero when slack and once broken.
// no branches (selects only): the link stage runs it in its loop over links.
inline double wire_step(const WireTableView& table, int curve, double area, double strain,
                        WireState& state) {
  const int n = table.points;
  const double* e = table.strain + static_cast<long>(curve) * n;
  const double* s = table.stress + static_cast<long>(curve) * n;
  const double* k = table.slope + static_cast<long>(curve) * n;
  // the segment: how many interior points lie below the strain.
  int j = 0;
  for (int i = 1; i < n - 1; ++i) j += strain > e[i];
  const double envelope = s[j] + (strain - e[j]) * k[j];
  const double modulus = table.modulus[curve];
  const bool breaks = strain > table.last_strain[curve];
  // a broken link keeps the state it broke from: its plastic work stays what it was.
  const bool loading = (strain > state.largest_strain) & !breaks & !state.broken;
  const double elastic = modulus * (strain - state.plastic_strain);
  const double stress = loading ? envelope : elastic;
  const bool carries = !(state.broken | breaks) & (stress > 0);
  // on the first segment the unloading line is the curve itself: the offset stays 0 exactly.
  const double offset = j > 0 ? strain - envelope / modulus : 0.0;
  state.plastic_strain = loading ? offset : state.plastic_strain;
  state.largest_strain = loading ? strain : state.largest_strain;
  state.broken = state.broken | breaks;
  return carries ? area * stress : 0.0;
}

inline double wire_step(const WireTable& table, int curve, double area, double strain,
                        WireState& state) {
  return wire_step(WireTableView(table), curve, area, strain, state);
}

// unit: J; a link's elastic energy at tension t (N): t^2 / (2 k_0), k_0 = area E_0 / L_0.
inline double wire_elastic_energy(const WireTable& table, int curve, double area,
                                  double rest_length, double tension) {
  return 0.5 * tension * tension * rest_length / (area * table.modulus[curve]);
}

// unit: J; the work the link dissipated plastically once it reached `largest_strain`: the
// area under the curve up to it less the elastic triangle below its unloading line.
double wire_plastic_work(const WireTable& table, int curve, double area, double rest_length,
                         double largest_strain);

}  // namespace talus
