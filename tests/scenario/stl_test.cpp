// the stl reader: ascii and binary, scale and offset, and its errors (file, line or facet).
#include "scenario/stl.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "support/stl_files.h"

namespace talus::scenario {
namespace {

using testing::box_facets;

const std::string one_facet =
    "solid one\n"
    "facet normal 0 0 1\n"
    "  outer loop\n"
    "    vertex 0 0 0\n"
    "    vertex 1e3 0 0\n"
    "    vertex 0 2000 0.5\n"
    "  endloop\n"
    "endfacet\n"
    "endsolid one\n";

std::string error_of(const std::string& text) {
  try {
    parse_stl(text, "part.stl");
  } catch (const StlError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Stl, AsciiFacetIsScaledThenOffset) {
  const TriangleMesh mesh = parse_stl(one_facet, "one.stl", {1e-3, Vec3(1, 2, 3)});
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(mesh.triangles[0][0], Vec3(1, 2, 3));
  EXPECT_EQ(mesh.triangles[0][1], Vec3(2, 2, 3));
  EXPECT_EQ(mesh.triangles[0][2], Vec3(1, 4, 3.0005));
}

TEST(Stl, AsciiAndBinaryFilesOfABoxReadAlike) {
  const auto dir = testing::temp_folder("stl");
  const auto facets = box_facets(Vec3(0, 0, 0), Vec3(0.5, 0.25, 0.125));
  testing::write_ascii_stl(dir / "box.stl", facets);
  testing::write_binary_stl(dir / "box-bin.stl", facets, true);  // header says "solid"
  testing::write_binary_stl(dir / "box-bin2.stl", facets, false);
  const TriangleMesh a = read_stl(dir / "box.stl"), b = read_stl(dir / "box-bin.stl"),
                     c = read_stl(dir / "box-bin2.stl");
  ASSERT_EQ(a.triangles.size(), 12u);
  for (size_t f = 0; f < 12; ++f)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.triangles[f][k], facets[f][k]);
  EXPECT_EQ(b.triangles, a.triangles);
  EXPECT_EQ(c.triangles, a.triangles);
  const auto walls = mesh_walls(b, {2e9, 17}, 4, "box");
  ASSERT_EQ(walls.size(), 12u);
  EXPECT_EQ(walls[3].type, WallType::triangle);
  EXPECT_EQ(walls[3].mesh, 4u);
  EXPECT_EQ(walls[3].name, "box 4");
  EXPECT_EQ(walls[3].material.young_modulus, 2e9);
  EXPECT_EQ(walls[3].vertex[2], facets[3][2]);
}

TEST(Stl, DegenerateFacetsMakeNoWalls) {
  TriangleMesh mesh;
  mesh.triangles = {{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)},
                    {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)}};  // collinear
  const auto walls = mesh_walls(mesh, {}, 0, "m");
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_EQ(walls[0].name, "m 1");
}

TEST(Stl, AsciiErrorsNameTheLine) {
  std::string missing = one_facet;
  missing.erase(missing.find("    vertex 0 2000"), std::string("    vertex 0 2000 0.5\n").size());
  EXPECT_EQ(error_of(missing), "part.stl: line 6: expected 'vertex', found 'endloop'");
  std::string bad = one_facet;
  bad.replace(bad.find("1e3"), 3, "1e3x");
  EXPECT_EQ(error_of(bad), "part.stl: line 5: expected a finite number, found '1e3x'");
  std::string nan = one_facet;
  nan.replace(nan.find("2000"), 4, "nan");
  EXPECT_EQ(error_of(nan), "part.stl: line 6: expected a finite number, found 'nan'");
  EXPECT_EQ(error_of(one_facet.substr(0, one_facet.find("  endloop"))),
            "part.stl: line 7: expected 'endloop', found the end of the file");
  EXPECT_EQ(error_of("solid empty\nendsolid empty\n"), "part.stl: line 2: no facets");
  EXPECT_EQ(error_of("solid x\nfacett normal 0 0 1\n"),
            "part.stl: line 2: expected 'facet' or 'endsolid', found 'facett'");
}

TEST(Stl, BinaryErrorsNameTheFacetOrTheSize) {
  const auto dir = testing::temp_folder("stl-errors");
  auto facets = box_facets(Vec3(0, 0, 0), Vec3(1, 1, 1));
  testing::write_binary_stl(dir / "nan.stl", facets, false);
  {
    // corner 2 of facet 5 made infinite.
    std::fstream f(dir / "nan.stl", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(84 + 50 * 4 + 12 + 12 + 4);
    const float inf = std::numeric_limits<float>::infinity();
    f.write(reinterpret_cast<const char*>(&inf), 4);
  }
  try {
    read_stl(dir / "nan.stl");
    ADD_FAILURE() << "read a non-finite corner";
  } catch (const StlError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "nan.stl").string() + ": facet 5: corner 2 is not finite");
  }
  // a binary file cut short: neither the size its header promises nor ascii.
  testing::write_binary_stl(dir / "short.stl", facets, false);
  std::filesystem::resize_file(dir / "short.stl", 84 + 50 * 11 + 20);
  try {
    read_stl(dir / "short.stl");
    ADD_FAILURE() << "read a truncated file";
  } catch (const StlError& e) {
    EXPECT_NE(std::string(e.what()).find("neither ascii"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("654 bytes where a header of 12 facets needs 684"),
              std::string::npos)
        << e.what();
  }
  // the same with a header that begins with "solid": read as ascii, and the message says both.
  testing::write_binary_stl(dir / "short-solid.stl", facets, true);
  std::filesystem::resize_file(dir / "short-solid.stl", 84 + 50 * 11 + 20);
  try {
    read_stl(dir / "short-solid.stl");
    ADD_FAILURE() << "read a truncated file";
  } catch (const StlError& e) {
    EXPECT_NE(std::string(e.what()).find("as binary it is 654 bytes where a header of 12 facets"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NE(error_of("tiny").find("shorter than the 84-byte header"), std::string::npos);
  EXPECT_THROW(read_stl(dir / "no-such-file.stl"), StlError);
  EXPECT_THROW(parse_stl(one_facet, "x", {0.0, Vec3::Zero()}), StlError);
}

TEST(Stl, AFolderGivenAsTheFileIsRefusedNamingWhatItIs) {
  const auto dir = testing::temp_folder("stl-folder");
  try {
    read_stl(dir);
    FAIL() << "no error";
  } catch (const StlError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder, not an stl file"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace talus::scenario
