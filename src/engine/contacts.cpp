#include "engine/contacts.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/contact_kernels.h"
#include "engine/restitution.h"

namespace talus {

namespace contact_detail {

// the seam rule for triangle meshes. a sphere on the line where two facets of one mesh meet
// touches both, at the same point of their common edge (or vertex): without this it would be
// pushed twice. per sphere, over its touching pairs with triangles of one mesh, an edge or
// vertex contact is dropped when its closest point lies (within seam_tolerance) on another
// touching facet of the mesh whose contact is a face contact, or is also an edge or vertex
// contact with a lower wall index (so that coincident contacts on a convex edge or a vertex count
// once). a concave corner (two face contacts) keeps both. dropping makes the pair one apart:
// no force, no spring, nothing in its slot.
// cost: only seam spheres (>= 2 candidate facets of one mesh) are looked at, each facet pair a
// closest point; and a sphere that crosses a seam from one facet to the next loses its
// tangential spring there (the contact passes to another pair, which starts a new spring), so
// friction on a mesh is reset at every seam it crosses: a sliding grain hardly notices (its
// spring is at the coulomb limit again within k_t-limited steps), a sticking one slips a little.
void drop_seam_duplicates(State& state) {
  WallPairs& p = state.wall_pairs;
  const WallFrames& frames = p.frames;
  const long spheres = static_cast<long>(p.seam_spheres.size());
  constexpr double tolerance2 = seam_tolerance * seam_tolerance;  // unit: m^2
  struct Facet {
    Index pair;
    const TriangleFrame* frame;
    double point[3];  // unit: m, closest point on the facet
    TriangleRegion region;
    bool drop;
  };
  std::vector<Facet> facets;
#pragma omp parallel for schedule(static) firstprivate(facets)
  for (long q = 0; q < spheres; ++q) {
    const Index i = p.seam_spheres[q];
    const double* x = state.spheres.position[i].data();
    facets.clear();
    for (Index k = p.sphere_begin[i]; k < p.sphere_begin[i + 1]; ++k) {
      if (frames.type[p.wall[k]] != WallType::triangle || !p.touching[p.rank[k]]) continue;
      facets.push_back({k, &frames.triangles[frames.index[p.wall[k]]], {}, {}, false});
    }
    if (facets.size() < 2) continue;
    for (Facet& f : facets) f.region = triangle_closest_point(*f.frame, x, f.point);
    for (Facet& f : facets) {
      if (f.region == TriangleRegion::face) continue;
      for (const Facet& other : facets) {
        if (&other == &f || other.frame->mesh != f.frame->mesh) continue;
        if (other.region == TriangleRegion::boundary && p.wall[other.pair] > p.wall[f.pair])
          continue;
        double on_other[3];
        triangle_closest_point(*other.frame, f.point, on_other);
        double gap2 = 0;  // unit: m^2
        for (int c = 0; c < 3; ++c) gap2 += (on_other[c] - f.point[c]) * (on_other[c] - f.point[c]);
        if (gap2 < tolerance2) {
          f.drop = true;
          break;
        }
      }
    }
    for (const Facet& f : facets) {
      if (!f.drop) continue;
      const Index k = f.pair, rank = p.rank[k];
      p.touching[rank] = 0;
      p.force[rank].setZero();
      p.spring[k].setZero();
      state.loads.slot[p.slot[k]].force.setZero();
      state.loads.slot[p.slot[k]].torque.setZero();
    }
  }
}

}  // namespace contact_detail

// the kernels of every law of ContactLawKind.
#define TALUS_LAW_KERNELS(kind, Law)                                                              \
  template void set_pair_constants<Law>(State&, const Law::Constants&);                           \
  template void sphere_sphere_forces<Law, false>(State&, const Law::Constants&, double, double*); \
  template void sphere_sphere_forces<Law, true>(State&, const Law::Constants&, double, double*);  \
  template void sphere_wall_forces<Law, false>(State&, const Law::Constants&, double, double*);   \
  template void sphere_wall_forces<Law, true>(State&, const Law::Constants&, double, double*);
TALUS_LAWS(TALUS_LAW_KERNELS)
#undef TALUS_LAW_KERNELS

}  // namespace talus
