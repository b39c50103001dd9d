#include <gtest/gtest.h>

#include "forcedist/polygon.hpp"

using forcedist::ConvexPolygon;
using forcedist::Vector2d;

namespace {

std::string errorOf(std::vector<Vector2d> vertices) {
  try {
    ConvexPolygon polygon(std::move(vertices));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Polygon, RectangleShorthandMatchesVertices) {
  const ConvexPolygon r = ConvexPolygon::rectangle({0.22, 0.12}, {0.03, 0.0});
  ASSERT_EQ(r.size(), 4);
  EXPECT_NEAR(r.area(), 0.22 * 0.12, 1e-15);
  EXPECT_TRUE(r.vertices()[0].isApprox(Vector2d(0.14, 0.06)));
  EXPECT_TRUE(r.vertices()[2].isApprox(Vector2d(-0.08, -0.06)));
}

TEST(Polygon, SignedDistanceIsPositiveInsideAndNegativeOutside) {
  const ConvexPolygon r = ConvexPolygon::rectangle({0.2, 0.1}, {0, 0});
  EXPECT_NEAR(r.signedDistance({0, 0}), 0.05, 1e-15);
  EXPECT_NEAR(r.signedDistance({0.09, 0}), 0.01, 1e-15);
  EXPECT_NEAR(r.signedDistance({0.12, 0}), -0.02, 1e-15);
  EXPECT_TRUE(r.contains({0.1, 0.05}, 1e-12));
  EXPECT_FALSE(r.contains({0.1001, 0}));
}

TEST(Polygon, RejectsFewerThanThreeVertices) {
  EXPECT_NE(errorOf({{0, 0}, {1, 0}}).find("at least 3"), std::string::npos);
}

TEST(Polygon, RejectsRepeatedVertex) {
  EXPECT_NE(errorOf({{0, 0}, {1, 0}, {1, 0}, {0, 1}}).find("repeats"), std::string::npos);
}

TEST(Polygon, RejectsClockwiseOrder) {
  EXPECT_NE(errorOf({{0, 0}, {0, 1}, {1, 1}, {1, 0}}).find("clockwise"), std::string::npos);
}

TEST(Polygon, RejectsNonConvex) {
  // A dart: the fourth vertex dents the square.
  const std::string e = errorOf({{0, 0}, {1, 0}, {1, 1}, {0.5, 0.3}, {0, 1}});
  EXPECT_NE(e.find("not convex"), std::string::npos) << e;
  EXPECT_NE(e.find("vertex 4"), std::string::npos) << e;
}

TEST(Polygon, RejectsCollinearVertex) {
  EXPECT_NE(errorOf({{0, 0}, {0.5, 0}, {1, 0}, {0, 1}}).find("not convex"), std::string::npos);
}

TEST(Polygon, RejectsSelfIntersectingStar) {
  // A pentagram turns left at every vertex but winds twice.
  std::vector<Vector2d> star;
  for (int k = 0; k < 5; ++k) {
    const double a = M_PI / 2 + k * 4 * M_PI / 5;
    star.emplace_back(std::cos(a), std::sin(a));
  }
  EXPECT_NE(errorOf(star).find("crosses itself"), std::string::npos) << errorOf(star);
}

TEST(Polygon, RejectsNonFiniteVertex) {
  EXPECT_NE(errorOf({{0, 0}, {NAN, 0}, {0, 1}}).find("not finite"), std::string::npos);
}
