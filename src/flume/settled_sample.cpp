#include "flume/settled_sample.h"

#include <fmt/format.h>

#include "engine/spatial_sort.h"
#include "flume/geometry.h"

namespace talus::flume {

std::string settled_grains_csv(const State& s) {
  std::string out =
      "id,diameter_m,mass_kg,inertia_1_kg_m2,inertia_2_kg_m2,inertia_3_kg_m2,x_m,y_m,z_m,q_w,q_x,"
      "q_y,q_z,v_x_mps,v_y_mps,v_z_mps,omega_x_rad_s,omega_y_rad_s,omega_z_rad_s\n";
  const BodyArrays& b = s.bodies;
  for (const Index i : index_by_id(b.id)) {
    if (b.shape[i] != grain_shape) continue;  // a net's nodes are no sample
    const Vec3 &x = b.position[i], &v = b.velocity[i], &w = b.angular_velocity[i],
               &I = b.inertia[i];
    const Quat& q = b.orientation[i];
    out += fmt::format(
        "{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
        "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
        b.id[i], b.diameter[i], b.mass[i], I.x(), I.y(), I.z(), x.x(), x.y(), x.z(), q.w(), q.x(),
        q.y(), q.z(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
  }
  return out;
}

std::string settled_spheres_csv(const State& s) {
  std::string out = "id,grain,radius_m,x_m,y_m,z_m\n";
  const SphereArrays& p = s.spheres;
  for (const Index k : index_by_id(p.id)) {
    if (s.bodies.shape[p.body[k]] != grain_shape) continue;
    const Vec3& x = p.position[k];
    out += fmt::format("{},{},{:.17g},{:.17g},{:.17g},{:.17g}\n", p.id[k], s.bodies.id[p.body[k]],
                       p.radius[k], x.x(), x.y(), x.z());
  }
  return out;
}

}  // namespace talus::flume
