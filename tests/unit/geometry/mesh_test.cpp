// read_mesh / mesh_volume: an OFF cube, scaled; an open cube without repair is an error counting its border.
#include <gtest/gtest.h>

#include "city_test_util.hpp"

using namespace inundate::geometry;

namespace {
const char* kCubeVertices =
    "8 %d 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
// Quads, some inward on purpose: read_mesh must orient them.
const char* kFaces[] = {"4 0 3 2 1\n", "4 4 5 6 7\n", "4 0 1 5 4\n", "4 2 3 7 6\n", "4 1 2 6 5\n", "4 0 4 7 3\n"};

std::string cube(int faces) {
  char head[128];
  std::snprintf(head, sizeof head, kCubeVertices, faces);
  std::string s = std::string("OFF\n") + head;
  for (int k = 0; k < faces; ++k) s += kFaces[k];
  return s;
}
Warn quiet = [](const std::string&) {};
}  // namespace

TEST(ReadMesh, OffCubeHasUnitVolumeAndScalesCubically) {
  const auto dir = city_test::scratch("mesh");
  const auto f = city_test::write(dir / "cube.off", cube(6));
  const auto m = read_mesh(f, 1.0, false, quiet);
  EXPECT_TRUE(city_test::closed(m));
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_NEAR(mesh_volume(m), 1.0, 1e-12);
  EXPECT_NEAR(mesh_volume(read_mesh(f, 2.5, true, quiet)), 2.5 * 2.5 * 2.5, 1e-9);
}

TEST(ReadMesh, InwardCubeIsTurnedOutward) {
  const auto dir = city_test::scratch("mesh_in");
  std::string s = "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n";
  for (const char* q : {"4 0 1 2 3\n", "4 4 7 6 5\n", "4 0 4 5 1\n", "4 2 6 7 3\n", "4 1 5 6 2\n", "4 0 3 7 4\n"}) s += q;
  EXPECT_NEAR(mesh_volume(read_mesh(city_test::write(dir / "in.off", s), 1.0, false, quiet)), 1.0, 1e-12);
}

TEST(ReadMesh, OpenMeshWithoutRepairNamesTheBorderEdges) {
  const auto dir = city_test::scratch("mesh_open");
  const auto f = city_test::write(dir / "open.off", cube(5));
  try {
    read_mesh(f, 1.0, false, quiet);
    FAIL() << "an open mesh was accepted";
  } catch (const CityDataError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("open.off"), std::string::npos) << w;
    EXPECT_NE(w.find("4 border edges"), std::string::npos) << w;
  }
}

TEST(ReadMesh, UnknownExtensionListsTheFormats) {
  try {
    read_mesh("/nonexistent/shape.dae", 1.0, true, quiet);
    FAIL();
  } catch (const CityDataError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find(".obj"), std::string::npos) << w;
    EXPECT_NE(w.find(".stl"), std::string::npos) << w;
  }
  EXPECT_THROW(read_mesh("/nonexistent/shape.obj", 1.0, true, quiet), CityDataError);
}

TEST(MeshVolume, TetrahedronSignedVolume) {
  TriangleMesh t;
  t.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  t.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  EXPECT_NEAR(mesh_volume(t), 1.0 / 6.0, 1e-15);
}
