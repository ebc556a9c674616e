// check_min_angles: the engine's last word on G3 (api.cpp calls it on every
// mesh whose smallest angle is below c), on small hand-made meshes whose
// angles are known.
#include "mesh/quality.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace nicemesh::detail {
namespace {

// The square [0, 10]^2 (input corners of 90 degrees) fanned from a Steiner
// point P = (4, 1): the triangle A B P has 14.04 degrees at A = (0, 0) and
// 9.46 at B = (10, 0), the only corners below 20 (D A P has 23.96 at D).
Mesh fan_of_square() {
  Mesh m;
  m.vertices = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {4, 1}};
  m.num_input_vertices = 4;
  m.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  return m;
}

std::vector<InputCorner> square_corners() {
  return {{{0, 0}, 90}, {{10, 0}, 90}, {{10, 10}, 90}, {{0, 10}, 90}};
}

TEST(CheckMinAngles, NamesTheWorstCornerNotTheFirst) {
  try {
    check_min_angles(fan_of_square(), square_corners(), 20.0);
    FAIL() << "no MeshingError";
  } catch (const MeshingError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("could not keep every angle >= 20 degrees"), std::string::npos) << what;
    EXPECT_NE(what.find("an angle of 9.46"), std::string::npos) << what;  // atan(1/6)
    EXPECT_NE(what.find("at (10, 0)"), std::string::npos) << what;
    EXPECT_NE(what.find("the worst of 2 corners below the bound"), std::string::npos) << what;
    EXPECT_EQ(e.where().x, 10.0);
    EXPECT_EQ(e.where().y, 0.0);
  }
}

TEST(CheckMinAngles, PassesWhenEveryCornerMeetsTheBound) {
  // With c = 9 both corners pass (14.04 and 9.46 >= 9).
  EXPECT_NO_THROW(check_min_angles(fan_of_square(), square_corners(), 9.0));
  // With c = 10 only B falls short.
  try {
    check_min_angles(fan_of_square(), square_corners(), 10.0);
    FAIL() << "no MeshingError";
  } catch (const MeshingError& e) {
    EXPECT_NE(std::string(e.what()).find("the worst of 1 corner below"), std::string::npos) << e.what();
  }
}

// At an input vertex the bound is min(c, its angle) less 1e-7 degrees: a
// 10-degree tip kept whole passes, the same corner declared 20 degrees does
// not, and a Steiner corner of 10 degrees does not either.
TEST(CheckMinAngles, InputAngleBoundsItsCorner) {
  const double t = 10 * std::numbers::pi / 180;
  Mesh m;
  m.vertices = {{0, 0}, {10, 0}, {10 * std::cos(t), 10 * std::sin(t)}};
  m.num_input_vertices = 3;
  m.triangles = {{0, 1, 2}};
  const std::vector<InputCorner> tip{{{0, 0}, 10}, {m.vertices[1], 85}, {m.vertices[2], 85}};
  EXPECT_NO_THROW(check_min_angles(m, tip, 20.0));
  std::vector<InputCorner> declared_wider = tip;
  declared_wider[0].angle_deg = 20;
  EXPECT_THROW(check_min_angles(m, declared_wider, 20.0), MeshingError);
  EXPECT_THROW(check_min_angles(m, {{m.vertices[1], 85}, {m.vertices[2], 85}}, 20.0), MeshingError);
}

}  // namespace
}  // namespace nicemesh::detail
