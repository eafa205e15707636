// wall types (rectangle, box, triangle): each one's closest point, a sphere resting on each,
// the seam rule on meshes, and a heap on a mesh box against the same heap on a built-in box.
#include <gtest/gtest.h>

#include <random>

#include "engine/contact_law.h"
#include "engine/wall_frames.h"
#include "scenario/stl.h"
#include "scene.h"
#include "support/stl_files.h"

namespace talus {
namespace {

using testing::box_facets;
using testing::dyad_shape;
using testing::Facet;
using testing::floor_wall;
using testing::sphere_shape;
using testing::test_model;

const WallMaterial wall_material{1e9, 21};

std::vector<Wall> facet_walls(const std::vector<Facet>& facets, std::uint32_t mesh = 1) {
  std::vector<Wall> out;
  for (const Facet& f : facets)
    out.push_back(triangle_wall("facet", f[0], f[1], f[2], mesh, wall_material));
  return out;
}

// ---- closest points ----

TEST(ClosestPoint, RectangleClampsInItsFrame) {
  const Wall w = floor_wall(1.0);  // z = 0, [-1, 1]^2
  EXPECT_TRUE(closest_point_of(w, Vec3(0.3, -0.2, 0.5)).isApprox(Vec3(0.3, -0.2, 0)));
  EXPECT_TRUE(closest_point_of(w, Vec3(1.5, -0.2, 0.5)).isApprox(Vec3(1, -0.2, 0)));  // edge
  EXPECT_TRUE(closest_point_of(w, Vec3(1.5, -1.7, -0.5)).isApprox(Vec3(1, -1, 0)));   // corner
  // the kernel's frame and the wall's own clamp agree.
  EXPECT_TRUE(
      closest_point_of(w, Vec3(1.5, -1.7, -0.5)).isApprox(closest_point(w, Vec3(1.5, -1.7, -0.5))));
}

TEST(ClosestPoint, BoxOutsideFaceEdgeVertexAndInside) {
  // a box rotated 30 degrees about z: half extents 0.2, 0.1, 0.05.
  const double a = testing::radians(30);
  const Vec3 ex(std::cos(a), std::sin(a), 0), ey(-std::sin(a), std::cos(a), 0), ez(0, 0, 1);
  const Vec3 centre(1, 2, 3);
  const Wall box = box_wall("b", centre, {ex, ey, ez}, Vec3(0.2, 0.1, 0.05), wall_material);
  auto at = [&](double u, double v, double w) { return Vec3(centre + u * ex + v * ey + w * ez); };
  bool inside = true;
  EXPECT_LT((closest_point_of(box, at(0.05, 0.02, 0.3), &inside) - at(0.05, 0.02, 0.05)).norm(),
            1e-12);
  EXPECT_FALSE(inside);
  EXPECT_LT((closest_point_of(box, at(0.3, 0.02, 0.3)) - at(0.2, 0.02, 0.05)).norm(),
            1e-12);  // edge
  EXPECT_LT((closest_point_of(box, at(-0.5, -0.4, -0.3)) - at(-0.2, -0.1, -0.05)).norm(), 1e-12);
  // inside: pushed out through the nearest face (here -y, 0.02 away), flagged.
  EXPECT_LT((closest_point_of(box, at(0.1, -0.08, 0.01), &inside) - at(0.1, -0.1, 0.01)).norm(),
            1e-12);
  EXPECT_TRUE(inside);
  double n[3];
  const BoxFrame frame = box_frame(box);
  const Vec3 on_face = at(0.1, -0.1, 0.01);
  fallback_normal(frame, on_face.data(), n);
  EXPECT_LT((Vec3(n[0], n[1], n[2]) + ey).norm(), 1e-12);
}

TEST(ClosestPoint, TriangleRegionsFaceEdgesVertices) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const TriangleFrame f = triangle_frame(triangle_wall("t", a, b, c, 0, wall_material));
  struct Case {
    Vec3 x, expect;
    TriangleRegion region;
  };
  const Case cases[] = {
      {{0.2, 0.3, 0.7}, {0.2, 0.3, 0}, TriangleRegion::face},
      {{0.2, 0.3, -0.7}, {0.2, 0.3, 0}, TriangleRegion::face},                     // the other side
      {{0.4, -0.5, 0.1}, {0.4, 0, 0}, TriangleRegion::boundary},                   // edge ab
      {{-0.5, 0.4, 0.1}, {0, 0.4, 0}, TriangleRegion::boundary},                   // edge ac
      {{0.8, 0.8, 0.3}, {0.5, 0.5, 0}, TriangleRegion::boundary},                  // edge bc
      {{-0.3, -0.2, 0.1}, {0, 0, 0}, TriangleRegion::boundary},                    // vertex a
      {{1.5, -0.1, 0.2}, {1, 0, 0}, TriangleRegion::boundary},                     // vertex b
      {{-0.1, 1.4, -0.2}, {0, 1, 0}, TriangleRegion::boundary},                    // vertex c
      {{0.5, 0.5 - 1e-12, 0.1}, {0.5, 0.5 - 1e-12, 0}, TriangleRegion::boundary},  // within tol
  };
  for (const Case& k : cases) {
    double out[3];
    const TriangleRegion region = triangle_closest_point(f, k.x.data(), out);
    EXPECT_LT((Vec3(out[0], out[1], out[2]) - k.expect).norm(), 1e-12) << k.x.transpose();
    EXPECT_EQ(region, k.region) << k.x.transpose();
  }
}

// against a dense sampling of the surface: nothing sampled is nearer than the closest point
// (less the sampling's resolution), and the closest point is itself on the triangle.
TEST(ClosestPoint, TriangleBeatsDenseSampling) {
  const Vec3 a(0.1, -0.2, 0.3), b(0.9, 0.1, -0.1), c(-0.3, 0.7, 0.2);
  const Wall w = triangle_wall("t", a, b, c, 0, wall_material);
  const int grid = 300;
  std::vector<Vec3> samples;
  for (int i = 0; i <= grid; ++i)
    for (int j = 0; i + j <= grid; ++j)
      samples.push_back(a + (b - a) * i / double(grid) + (c - a) * j / double(grid));
  const double resolution = ((b - a).norm() + (c - a).norm()) / grid;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> around(-1.0, 1.5);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 x(around(random), around(random), around(random));
    const Vec3 p = closest_point_of(w, x);
    double nearest = 1e300;
    for (const Vec3& s : samples) nearest = std::min(nearest, (x - s).norm());
    EXPECT_LE((x - p).norm(), nearest + 1e-12);
    EXPECT_GE((x - p).norm(), nearest - resolution);
    // on the triangle: in its plane and with barycentric coordinates in [0, 1].
    const Vec3 n = (b - a).cross(c - a).normalized();
    EXPECT_NEAR((p - a).dot(n), 0, 1e-12);
    const double area = (b - a).cross(c - a).norm();
    const double wa = (b - p).cross(c - p).norm() / area, wb = (c - p).cross(a - p).norm() / area,
                 wc = (a - p).cross(b - p).norm() / area;
    EXPECT_NEAR(wa + wb + wc, 1, 1e-9);
  }
}

TEST(WallTypes, BoxesNeedAVolume) {
  World world(test_model());
  EXPECT_THROW(world.set_walls({box_wall("flat", Vec3(0, 0, 0), Vec3(1, 1, 0), wall_material)}),
               std::invalid_argument);
  EXPECT_NO_THROW(world.set_walls({box_wall("b", Vec3(0, 0, 0), Vec3(1, 1, 1), wall_material)}));
}

// ---- a sphere resting under gravity ----

struct Rest {
  double load = 0;     // N, mean grains' force on all walls, -z
  double weight = 0;   // N
  double overlap = 0;  // m, r - (z - surface)
  int contacts = 0;    // pairs carrying a force at the end
};

constexpr double D = 0.01;  // unit: m

// a sphere dropped from just above `surface_z` at (x, y), settled with damping, then 2000 more
// steps whose mean wall load is read from the sensors.
Rest rest_on(const std::vector<Wall>& walls, double x, double y, double surface_z) {
  Model model = test_model(0.3);
  model.gravity = Vec3(0, 0, -9.81);
  World world(model);
  world.set_walls(walls);
  BodyPose pose;
  pose.position = Vec3(x, y, surface_z + D / 2 + 1e-6);
  world.add_body(sphere_shape, D, pose);
  world.set_time_step(4e-6);
  world.set_numerical_damping(0.3);
  for (int i = 0; i < 6000; ++i) world.step();  // 24 ms: some 100 contact times
  world.sensors().reset();
  for (int i = 0; i < 1000; ++i) world.step();
  Rest r;
  const State& s = world.state();
  r.weight = s.bodies.mass[0] * 9.81;
  for (const Vec3& f : world.sensors().wall_force) r.load -= f.z() / world.sensors().steps;
  r.overlap = D / 2 - (s.bodies.position[0].z() - surface_z);
  for (size_t k = 0; k < s.wall_pairs.size(); ++k) r.contacts += s.wall_pairs.force[k].norm() > 0;
  return r;
}

// the static overlap m g / k_n of one contact of a D sphere with a wall.
double one_contact_overlap(double weight) {
  const Model m = test_model();
  const double k = series_stiffness(wall_material.young_modulus * D, m.grain.young_modulus * D);
  return weight / k;
}

void expect_carried_by_one_contact(const Rest& r) {
  EXPECT_NEAR(r.load, r.weight, 1e-3 * r.weight);
  EXPECT_EQ(r.contacts, 1);
  // two coincident contacts would carry it at half this overlap.
  EXPECT_NEAR(r.overlap, one_contact_overlap(r.weight), 1e-2 * one_contact_overlap(r.weight));
}

TEST(WallTypes, SphereRestsOnARectangle) {
  Wall floor = floor_wall(0.1);
  floor.material = wall_material;
  expect_carried_by_one_contact(rest_on({floor}, 0.013, -0.02, 0));
}

TEST(WallTypes, SphereRestsOnABoxTopFace) {
  const Wall box =
      box_wall("box", Vec3(-0.05, -0.05, -0.03), Vec3(0.05, 0.05, 0.02), wall_material);
  expect_carried_by_one_contact(rest_on({box}, 0.013, -0.02, 0.02));
}

TEST(WallTypes, SphereRestsInsideATriangle) {
  const Wall t = triangle_wall("t", Vec3(-0.05, -0.05, 0.01), Vec3(0.06, -0.04, 0.01),
                               Vec3(0, 0.07, 0.01), 1, wall_material);
  expect_carried_by_one_contact(rest_on({t}, 0.002, -0.003, 0.01));
}

TEST(WallTypes, SphereRestsOverTheDiagonalOfATwoTriangleSquare) {
  // the top face of a box mesh: two facets meeting along the diagonal x = y.
  std::vector<Facet> square;
  for (const Facet& f : box_facets(Vec3(-0.05, -0.05, -0.02), Vec3(0.05, 0.05, 0)))
    if (f[0].z() == 0 && f[1].z() == 0 && f[2].z() == 0) square.push_back(f);
  ASSERT_EQ(square.size(), 2u);
  expect_carried_by_one_contact(rest_on(facet_walls(square), 0.0, 0.0, 0));
  expect_carried_by_one_contact(rest_on(facet_walls(square), 0.0123, 0.0123, 0));
  // just off it: a face contact on one facet, an edge contact on the other, dropped.
  expect_carried_by_one_contact(rest_on(facet_walls(square), 0.0123 + 1e-6, 0.0123, 0));
}

TEST(WallTypes, SphereRestsOnAMeshBoxFace) {
  const auto walls = facet_walls(box_facets(Vec3(-0.05, -0.05, -0.03), Vec3(0.05, 0.05, 0.02)));
  expect_carried_by_one_contact(rest_on(walls, 0.013, -0.02, 0.02));
}

// ---- the seam rule, one static contact at a time ----

struct Touch {
  int contacts = 0;
  Vec3 force = Vec3::Zero();  // N, on the sphere from all walls
};

// a sphere at rest at `centre`, no gravity: the wall forces of the first steps.
Touch touch(const std::vector<Wall>& walls, const Vec3& centre) {
  World world(test_model(0.3));
  world.set_walls(walls);
  BodyPose pose;
  pose.position = centre;
  world.add_body(sphere_shape, D, pose);
  world.set_time_step(
      1e-12);  // so short that the dashpot of the step's velocity is ~1e-8 of k delta
  world.step();
  Touch t;
  const WallPairs& p = world.state().wall_pairs;
  for (size_t k = 0; k < p.size(); ++k) {
    t.contacts += p.force[k].norm() > 0;
    t.force += p.force[k];
  }
  return t;
}

double contact_stiffness() {
  return series_stiffness(wall_material.young_modulus * D, test_model().grain.young_modulus * D);
}

TEST(SeamRule, ConvexEdgeAndVertexOfAMeshBoxGiveOneContact) {
  const Vec3 lower(-0.05, -0.05, -0.03), upper(0.05, 0.05, 0.02);
  const auto mesh = facet_walls(box_facets(lower, upper));
  const Wall solid = box_wall("box", lower, upper, wall_material);
  const double overlap = 1e-4;  // unit: m
  const Vec3 edge_dir = Vec3(1, 0, 1).normalized(), corner_dir = Vec3(1, 1, 1).normalized();
  for (const Vec3& centre : {Vec3(Vec3(0.05, 0.011, 0.02) + (D / 2 - overlap) * edge_dir),
                             Vec3(Vec3(0.05, 0.05, 0.02) + (D / 2 - overlap) * corner_dir)}) {
    const Touch on_mesh = touch(mesh, centre), on_box = touch({solid}, centre);
    EXPECT_EQ(on_mesh.contacts, 1) << centre.transpose();
    EXPECT_EQ(on_box.contacts, 1);
    const double expected = contact_stiffness() * overlap;
    EXPECT_NEAR(on_mesh.force.norm(), expected, 1e-6 * expected);
    EXPECT_LT((on_mesh.force - on_box.force).norm(), 1e-9 * expected);
  }
  // over the top face near the edge, touching the side facet's edge too: the face wins.
  const Vec3 near_edge(0.05 - 1e-3, 0.011, 0.02 + D / 2 - overlap);
  const Touch t = touch(mesh, near_edge);
  EXPECT_EQ(t.contacts, 1);
  EXPECT_NEAR(t.force.z(), contact_stiffness() * overlap, 1e-6 * contact_stiffness() * overlap);
}

TEST(SeamRule, ConcaveCornerKeepsBothFaceContactsAndMeshesAreToldApart) {
  // an l of one mesh: floor z = 0 (x >= 0) and wall x = 0, a sphere in the corner touching both.
  const std::vector<Facet> floor = {{Vec3(0, -0.1, 0), Vec3(0.1, -0.1, 0), Vec3(0.1, 0.1, 0)},
                                    {Vec3(0, -0.1, 0), Vec3(0.1, 0.1, 0), Vec3(0, 0.1, 0)}};
  const std::vector<Facet> wall = {{Vec3(0, -0.1, 0), Vec3(0, 0.1, 0.1), Vec3(0, 0.1, 0)},
                                   {Vec3(0, -0.1, 0), Vec3(0, -0.1, 0.1), Vec3(0, 0.1, 0.1)}};
  std::vector<Wall> walls = facet_walls(floor, 1);
  for (const Wall& w : facet_walls(wall, 1)) walls.push_back(w);
  const double overlap = 1e-4;
  const Vec3 corner(D / 2 - overlap, 0.013, D / 2 - overlap);
  const Touch t = touch(walls, corner);
  EXPECT_EQ(t.contacts, 2);
  const double f = contact_stiffness() * overlap;
  EXPECT_LT((t.force - Vec3(f, 0, f)).norm(), 1e-6 * f);
  // two meshes sharing a seam are not compared: a sphere over it is pushed by both.
  std::vector<Wall> two = facet_walls({floor[0]}, 1);
  two.push_back(facet_walls({floor[1]}, 2)[0]);
  const Vec3 on_diagonal(0.05, 0, D / 2 - overlap);
  EXPECT_EQ(touch(two, on_diagonal).contacts, 2);
  EXPECT_EQ(touch(facet_walls(floor, 1), on_diagonal).contacts, 1);
}

// ---- a heap on a mesh box against the same heap on a built-in box ----

struct Heap {
  Vec3 obstacle_load = Vec3::Zero();  // N, grains on the obstacle, mean over the last steps
  double weight = 0;                  // N
  double centre_height = 0;           // m, mean body centre z
  double fastest = 0;                 // m/s
};

// the obstacle: a 12.5 x 12.5 x 3.125 cm box (corners exact in float, so that a binary stl holds
// the same mesh as an ascii one), the floor of a bin whose four rectangle sides stand on it.
const Vec3 obstacle_lower(-0.0625, -0.0625, 0), obstacle_upper(0.0625, 0.0625, 0.03125);

// 64 dyads dropped onto the obstacle inside the bin, settled with damping, then 2000 steps whose
// mean load on the obstacle (`obstacle` are its walls) is read from the sensors. the sides
// take part of the weight by friction (15 degrees), so the obstacle's share depends on the
// packing. `shift` (m) moves the whole drop up: a copy of the run that differs in rounding.
Heap settle_heap(const std::vector<Wall>& obstacle, double shift = 0) {  // shift: unit m
  Model model = test_model(0.3);
  model.grain.young_modulus = 1e7;  // softer grains: a larger step, a shorter test
  model.gravity = Vec3(0, 0, -9.81);
  World world(model);
  auto side = [](Vec3 origin, Vec3 u, Vec3 v) { return testing::rectangle_wall(origin, u, v, 15); };
  const double h = obstacle_upper.x(), top = obstacle_upper.z();
  std::vector<Wall> walls = obstacle;
  walls.push_back(side({-h, -h, top}, {0, 2 * h, 0}, {0, 0, 0.3}));
  walls.push_back(side({h, h, top}, {0, -2 * h, 0}, {0, 0, 0.3}));
  walls.push_back(side({h, -h, top}, {-2 * h, 0, 0}, {0, 0, 0.3}));
  walls.push_back(side({-h, h, top}, {2 * h, 0, 0}, {0, 0, 0.3}));
  world.set_walls(walls);
  for (int i = 0; i < 64; ++i) {
    BodyPose pose;
    pose.position = Vec3(-0.045 + 0.03 * (i % 4), -0.045 + 0.03 * ((i / 4) % 4),
                         top + 0.015 + 0.022 * (i / 16) + shift);
    pose.orientation = Quat(Eigen::AngleAxisd(0.7 * i, Vec3(0.3, 1, 0.1).normalized()));
    world.add_body(dyad_shape, 0.012 + 0.0005 * (i % 7), pose);
  }
  world.set_time_step(1.2e-5);
  world.set_numerical_damping(0.3);
  for (int i = 0; i < 100000; ++i) world.step();  // 1.2 s
  world.sensors().reset();
  for (int i = 0; i < 2000; ++i) world.step();
  Heap out;
  const State& s = world.state();
  for (size_t w = 0; w < obstacle.size(); ++w)
    out.obstacle_load += world.sensors().wall_force[w] / world.sensors().steps;
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    out.weight += s.bodies.mass[i] * 9.81;
    out.centre_height += s.bodies.position[i].z() / s.bodies.size();
    out.fastest = std::max(out.fastest, s.bodies.velocity[i].norm());
  }
  return out;
}

TEST(WallTypes, HeapOnAnStlMeshBoxMatchesTheHeapOnABuiltInBox) {
  const Vec3 &lower = obstacle_lower, &upper = obstacle_upper;
  const auto dir = testing::temp_folder("wall-types");
  testing::write_ascii_stl(dir / "box-ascii.stl", box_facets(lower, upper));
  testing::write_binary_stl(dir / "box-binary.stl", box_facets(lower, upper));
  const auto ascii = scenario::read_stl(dir / "box-ascii.stl");
  const auto binary = scenario::read_stl(dir / "box-binary.stl");
  ASSERT_EQ(ascii.triangles.size(), 12u);
  ASSERT_EQ(binary.triangles, ascii.triangles);

  const Heap on_box = settle_heap({box_wall("obstacle", lower, upper, {1e9, 21})});
  const Heap on_mesh = settle_heap(scenario::mesh_walls(ascii, {1e9, 21}, 1, "obstacle"));
  const Heap on_binary = settle_heap(scenario::mesh_walls(binary, {1e9, 21}, 1, "obstacle"));
  for (const Heap* h : {&on_box, &on_mesh}) {
    EXPECT_LT(h->fastest, 0.05);
    // the obstacle carries the heap but for the sides' friction (a fraction of a per cent).
    EXPECT_LT(-h->obstacle_load.z(), h->weight);
    EXPECT_GT(-h->obstacle_load.z(), 0.95 * h->weight);
    // a grain that fell through a seam of the mesh would be far below the obstacle's top.
    EXPECT_GT(h->centre_height, obstacle_upper.z());
  }
  // the same file in two encodings: the same run, to the bit.
  EXPECT_EQ(on_binary.obstacle_load, on_mesh.obstacle_load);
  EXPECT_EQ(on_binary.centre_height, on_mesh.centre_height);
  // box and mesh differ only in rounding, which a settling heap amplifies into a different
  // packing: they agree within that noise. measured on seven built-in box runs that differ only
  // in rounding (the drop raised by 0 to 0.6 um): obstacle load 2.198-2.210 N (weight 2.210 N,
  // a range of 0.5 %), centre height 38.20-38.48 mm (0.28 mm). tolerances about 3-4 times those
  // ranges: 1.5 % of the weight, 1 mm (a twelfth of a grain).
  EXPECT_NEAR(on_mesh.obstacle_load.z(), on_box.obstacle_load.z(), 0.015 * on_box.weight);
  EXPECT_NEAR(on_mesh.centre_height, on_box.centre_height, 1e-3);
}

}  // namespace
}  // namespace talus
