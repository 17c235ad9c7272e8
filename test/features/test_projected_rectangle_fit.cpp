#include "projected_fit_test_helpers.h"

INSTANTIATE_TYPED_TEST_SUITE_P(Rectangle, ProjectedFitInvariance, Rectangles);

// --- rectangle fit --------------------------------------------------------------------------

TEST(ProjectedRectangleFit, MinimumAreaMatchesBruteForceOverAngles)
{
  std::mt19937 engine(5);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 40; ++i)
    points.emplace_back(2.0 * coordinate(engine), coordinate(engine) + 0.3 * coordinate(engine));
  double brute_area = std::numeric_limits<double>::infinity();
  for (int step = 0; step < 18000; ++step) {
    const double a = kPi * step / 18000.0;
    const Eigen::Vector2d u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
    double lu = 1e9, hu = -1e9, lv = 1e9, hv = -1e9;
    for (const auto& p : points) {
      lu = std::min(lu, p.dot(u));
      hu = std::max(hu, p.dot(u));
      lv = std::min(lv, p.dot(v));
      hv = std::max(hv, p.dot(v));
    }
    brute_area = std::min(brute_area, (hu - lu) * (hv - lv));
  }
  const auto rectangle = Rectangles::fitRectangle(points);
  EXPECT_NEAR(rectangle.size.x() * rectangle.size.y(), brute_area, 1e-4 * brute_area);
  EXPECT_GE(rectangle.size.x(), rectangle.size.y());
}

TEST(ProjectedRectangleFit, ResidualIsDistanceToNearestSide)
{
  // The corners of a 4 x 2 rectangle and one point inside, 0.5 from the nearest (long) side.
  const std::vector<Eigen::Vector2d> points = {{-2, -1}, {2, -1}, {2, 1}, {-2, 1}, {1, 0.5}};
  const auto rectangle = Rectangles::fitRectangle(points);
  EXPECT_NEAR(rectangle.size.x(), 4.0, 1e-6);
  EXPECT_NEAR(rectangle.size.y(), 2.0, 1e-6);
  EXPECT_NEAR(rectangle.relative_rmse, std::sqrt(0.25 / 5.0) / std::sqrt(5.0), 1e-6);
}

TEST(ProjectedRectangleFit, BoxEndsAreRectangles)
{
  Rectangles rectangles;
  const auto box = sample(pcl_grasp::synthetic::makeBox(0.06f, 0.1f, 0.16f));
  const auto v = values(box, rectangles);
  EXPECT_LT(v[0], 0.1f);
  EXPECT_LT(v[1], 0.1f);
  for (const auto& rectangle : rectangles.getRectangles()) {
    EXPECT_NEAR(rectangle.size.x(), 0.1, 0.002);
    EXPECT_NEAR(rectangle.size.y(), 0.06, 0.002);
    EXPECT_NEAR(rectangle.angle_rad, 0.5 * kPi, 0.02);  // long side along Y
    EXPECT_LT(rectangle.centre.norm(), 0.002);
  }
}

TEST(ProjectedRectangleFit, YawedBoxGivesYawedRectangle)
{
  const auto box = sample(pcl_grasp::synthetic::makeBox(0.06f, 0.1f, 0.16f));
  Rectangles rectangles;
  values(transformed(*box, Eigen::Affine3f(Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitZ()))),
         rectangles);
  for (const auto& rectangle : rectangles.getRectangles())
    EXPECT_NEAR(rectangle.angle_rad, 0.5 * kPi + 0.5, 0.02);
}

TEST(ProjectedRectangleFit, CylinderEndsAreNotRectangles)
{
  Rectangles rectangles;
  const auto v = values(sample(testCylinder()), rectangles);
  EXPECT_GT(v[0], 0.3f);
  EXPECT_GT(v[1], 0.3f);
  // A circle in its bounding square: RMS of 1 - cos(t) over |t| < 45 degrees (0.133 of the
  // radius) over the half-diagonal sqrt(2) r.
  for (const auto& rectangle : rectangles.getRectangles())
    EXPECT_NEAR(rectangle.relative_rmse, 0.094, 0.01);
}

TEST(ProjectedRectangleFit, CollinearEndIsDefinedAsZeroWidthRectangle)
{
  Rectangles rectangles;
  const auto v = values(collinearCloud(), rectangles);
  EXPECT_EQ(v[0], 0.f);
  EXPECT_EQ(v[1], 0.f);
  const auto& rectangle = rectangles.getRectangles()[0];
  EXPECT_EQ(rectangle.size.y(), 0.0);
  EXPECT_NEAR(rectangle.size.x(), 0.1 * std::sqrt(1.25), 1e-6);
  EXPECT_NEAR(rectangle.angle_rad, std::atan(0.5), 1e-6);
}

TEST(ProjectedRectangleFit, FitNeedsThreePoints)
{
  EXPECT_THROW(Rectangles::fitRectangle({{0.0, 0.0}, {1.0, 0.0}}), pcl_grasp::InputError);
}
