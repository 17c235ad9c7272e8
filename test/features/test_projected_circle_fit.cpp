#include "projected_fit_test_helpers.h"

INSTANTIATE_TYPED_TEST_SUITE_P(Circle, ProjectedFitInvariance, Circles);

// --- the end slices -------------------------------------------------------------------------

TEST(ProjectedEnds, SlicesHoldTheBottomAndTopTenthOfTheHeight)
{
  const auto cloud = sample(testCylinder());
  std::vector<Eigen::Vector3d> points;
  for (const auto& p : *cloud)
    points.emplace_back(p.x, p.y, p.z);
  const auto ends = pcl_grasp::extractProjectedEnds(points, {}, "test");
  double z_min = 1e9, z_max = -1e9;
  for (const auto& p : points) {
    z_min = std::min(z_min, p.z());
    z_max = std::max(z_max, p.z());
  }
  std::size_t lower = 0, upper = 0;
  for (const auto& p : points) {
    lower += p.z() - z_min <= 0.1 * (z_max - z_min);
    upper += z_max - p.z() <= 0.1 * (z_max - z_min);
  }
  EXPECT_EQ(ends[0].slice_points, lower);
  EXPECT_EQ(ends[1].slice_points, upper);
  EXPECT_FALSE(ends[0].collinear);
  EXPECT_LE(ends[0].outline.size(), 48u);
  EXPECT_GE(ends[0].outline.size(), 46u);
}

TEST(ProjectedEnds, SliceGrowsToHoldTenPoints)
{
  // A cone-like cloud: 100 points spread on the base, 12 near the tip, the 10th one at z = 0.7.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 100; ++i)
    points.emplace_back(std::cos(0.1 * i), std::sin(0.1 * i), 0.0);
  for (int i = 0; i < 12; ++i)
    points.emplace_back(0.1 * std::cos(i), 0.1 * std::sin(i), 1.0 - 0.3 * i / 9.0);
  const auto ends = pcl_grasp::extractProjectedEnds(points, {}, "test");
  EXPECT_EQ(ends[1].slice_points, 10u);
  EXPECT_NEAR(ends[1].z_low, 0.7, 1e-12);
  EXPECT_EQ(ends[0].slice_points, 100u);
}

TEST(ProjectedEnds, FeatureMapsZeroErrorToZeroAndStaysBelowOne)
{
  EXPECT_EQ(pcl_grasp::fitErrorToFeature(0.0, 15.0), 0.0);
  EXPECT_NEAR(pcl_grasp::fitErrorToFeature(0.1, 15.0), 2.0 / (1.0 + std::exp(-1.5)) - 1.0, 1e-12);
  EXPECT_LE(pcl_grasp::fitErrorToFeature(1e6, 15.0), 1.0);
  EXPECT_EQ(pcl_grasp::fitErrorToFeature(std::numeric_limits<double>::infinity(), 15.0), 1.0);
}

// --- circle fit -----------------------------------------------------------------------------

TEST(ProjectedCircleFit, FitsExactArcExactly)
{
  std::vector<Eigen::Vector2d> arc;
  for (int i = 0; i < 20; ++i) {
    const double a = 0.3 + 0.5 * kPi * i / 19.0;  // a quarter circle
    arc.emplace_back(1.5 + 0.2 * std::cos(a), -0.7 + 0.2 * std::sin(a));
  }
  const auto circle = Circles::fitCircle(arc);
  EXPECT_NEAR(circle.centre.x(), 1.5, 1e-9);
  EXPECT_NEAR(circle.centre.y(), -0.7, 1e-9);
  EXPECT_NEAR(circle.radius, 0.2, 1e-9);
  EXPECT_NEAR(circle.relative_rmse, 0.0, 1e-9);
}

TEST(ProjectedCircleFit, NoisyFitIsALocalMinimumOfTheRadialError)
{
  std::mt19937 engine(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 50; ++i) {
    const double a = 2.0 * kPi * i / 50.0;
    points.emplace_back((1.0 + noise(engine)) * std::cos(a), 0.6 * std::sin(a));  // an ellipse
  }
  const auto rms = [&points](double cx, double cy, double r) {
    double sum = 0.0;
    for (const auto& p : points)
      sum += std::pow(std::hypot(p.x() - cx, p.y() - cy) - r, 2);
    return std::sqrt(sum / points.size());
  };
  const auto circle = Circles::fitCircle(points);
  const double best = rms(circle.centre.x(), circle.centre.y(), circle.radius);
  EXPECT_NEAR(circle.relative_rmse, best / circle.radius, 1e-12);
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dr = -1; dr <= 1; ++dr)
        EXPECT_GE(rms(circle.centre.x() + 1e-3 * dx, circle.centre.y() + 1e-3 * dy,
                      circle.radius + 1e-3 * dr),
                  best - 1e-12);
}

TEST(ProjectedCircleFit, CylinderEndsAreCircles)
{
  Circles circles;
  const auto v = values(sample(testCylinder()), circles);
  EXPECT_LT(v[0], 0.1f);
  EXPECT_LT(v[1], 0.1f);
  for (const auto& circle : circles.getCircles()) {
    EXPECT_NEAR(circle.radius, 0.04, 0.0008);
    EXPECT_LT(circle.centre.norm(), 0.0008);
    EXPECT_LT(circle.relative_rmse, 0.01);
  }
}

TEST(ProjectedCircleFit, SquareBoxEndsAreNotCircles)
{
  Circles circles;
  const auto v = values(sample(squareBox()), circles);
  EXPECT_GT(v[0], 0.3f);
  EXPECT_GT(v[1], 0.3f);
  // A square's outline sampled uniformly in angle: RMS of r = a / cos(t) over |t| < 45 degrees
  // about its mean is 0.105 of the mean.
  for (const auto& circle : circles.getCircles())
    EXPECT_NEAR(circle.relative_rmse, 0.105, 0.015);
}

TEST(ProjectedCircleFit, HalfCylinderWallSeenFromTheSideIsStillACircle)
{
  const auto full = sample(testCylinder(), 10000);
  auto half = std::make_shared<Cloud>();
  for (const auto& p : *full)
    if (p.y > 0.f && std::hypot(p.x, p.y) > 0.999f * 0.04f)
      half->push_back(p);
  Circles circles;
  const auto v = values(half, circles);
  EXPECT_LT(v[0], 0.1f);
  EXPECT_LT(v[1], 0.1f);
  for (const auto& circle : circles.getCircles()) {
    EXPECT_NEAR(circle.radius, 0.04, 0.0008);
    EXPECT_LT(circle.centre.norm(), 0.0008);
  }
}

TEST(ProjectedCircleFit, CollinearEndIsDefinedAsNoCircle)
{
  Circles circles;
  const auto v = values(collinearCloud(), circles);
  EXPECT_EQ(v[0], 1.f);
  EXPECT_EQ(v[1], 1.f);
  EXPECT_TRUE(circles.getEnds()[0].collinear);
  EXPECT_TRUE(std::isinf(circles.getCircles()[0].radius));
}

TEST(ProjectedCircleFit, FlatDiscUsesTheWholeDiscForBothEnds)
{
  auto disc = std::make_shared<Cloud>();
  for (int ring = 1; ring <= 10; ++ring)
    for (int i = 0; i < 60; ++i)
      disc->push_back(pcl::PointXYZ(0.01f * ring * std::cos(kPi * i / 30.0),
                                    0.01f * ring * std::sin(kPi * i / 30.0), 0.f));
  Circles circles;
  const auto v = values(disc, circles);
  EXPECT_EQ(circles.getEnds()[0].slice_points, disc->size());
  EXPECT_EQ(circles.getEnds()[1].slice_points, disc->size());
  EXPECT_LT(v[0], 0.01f);
  EXPECT_NEAR(circles.getCircles()[1].radius, 0.1, 1e-5);
}


TEST(ProjectedCircleFit, FitNeedsThreePoints)
{
  EXPECT_THROW(Circles::fitCircle({{0.0, 0.0}, {1.0, 0.0}}), pcl_grasp::InputError);
}
