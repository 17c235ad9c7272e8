#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/cylinder_handle_estimation.h>
// For cylinder_handle_detail, the fit's exact-arithmetic shortcuts.
#include <pcl_grasp/features/impl/cylinder_handle_estimation.hpp>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "cloud_fixtures.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Histogram = pcl::PointCloud<pcl::Histogram<1>>;
using Estimation = pcl_grasp::CylinderHandleEstimation<pcl::PointXYZ>;

namespace
{
using pcl_grasp_test::sample;
constexpr float kMugRadius = 0.04f;  // MugParameters default


Cloud::Ptr
sampleMug(float handle_angle_rad, std::size_t n = 5000)
{
  pcl_grasp::synthetic::MugParameters parameters;
  parameters.handle_angle_rad = handle_angle_rad;
  return sample(pcl_grasp::synthetic::makeMug(parameters), n);
}

float
computeValue(Estimation& estimation, const Cloud::ConstPtr& cloud)
{
  estimation.setInputCloud(cloud);
  Histogram output;
  estimation.compute(output);
  EXPECT_EQ(output.size(), 1u);
  return output[0].histogram[0];
}

double
horizontalDistance(const pcl::PointXYZ& p)
{
  return std::hypot(p.x, p.y);
}

double
angleBetween(double a, double b, double period)
{
  const double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
}

}  // namespace

TEST(CylinderHandleEstimation, MugHasValueNearOne)
{
  Estimation estimation;
  EXPECT_GT(computeValue(estimation, sample(pcl_grasp::synthetic::makeObject("mug"))), 0.8f);
}

TEST(CylinderHandleEstimation, FitsTheMugBody)
{
  Estimation estimation;
  computeValue(estimation, sampleMug(0.f));
  EXPECT_NEAR(estimation.getRadius(), kMugRadius, 0.02 * kMugRadius);
  EXPECT_NEAR(estimation.getAxisPoint().head<2>().norm(), 0.0, 0.03 * kMugRadius);
  EXPECT_NEAR(estimation.getAxisPoint().z(), 0.0, 1e-6);
  EXPECT_EQ(estimation.getAxisDirection(), Eigen::Vector3d::UnitZ());
}

TEST(CylinderHandleEstimation, HandleIndicesCoverTheHandle)
{
  const double shell = Estimation::Parameters{}.shell_width_fraction;
  for (const float angle : {0.f, 0.7f, 2.5f, -2.f}) {
    SCOPED_TRACE(angle);
    const Cloud::Ptr mug = sampleMug(angle);
    Estimation estimation;
    EXPECT_GT(computeValue(estimation, mug), 0.8f);
    const std::set<int> found(estimation.getHandleIndices().begin(),
                              estimation.getHandleIndices().end());
    for (const int index : found)
      EXPECT_GT(horizontalDistance((*mug)[index]), kMugRadius);
    // The true handle: beyond the shell of the true body plus a margin for the fit's error.
    std::size_t handle = 0, handle_found = 0;
    for (std::size_t i = 0; i < mug->size(); ++i) {
      if (horizontalDistance((*mug)[i]) > kMugRadius * (1.0 + shell + 0.05)) {
        ++handle;
        handle_found += found.count(static_cast<int>(i));
      }
    }
    ASSERT_GT(handle, 100u);
    EXPECT_GE(handle_found, 0.8 * handle);
    EXPECT_NEAR(estimation.getRatio(), static_cast<double>(found.size()) / mug->size(), 1e-12);
  }
}

TEST(CylinderHandleEstimation, SymmetryAnglePutsTheHandleOnY)
{
  for (const float angle : {0.3f, 1.5708f, 2.f, -1.f}) {
    SCOPED_TRACE(angle);
    Estimation estimation;
    computeValue(estimation, sampleMug(angle));
    const double degree = M_PI / 180.0;
    // Turning the input by the symmetry angle takes the handle direction onto the Y axis.
    EXPECT_LT(angleBetween(angle + estimation.getSymmetryAngle(), 0.5 * M_PI, M_PI), 1.5 * degree);
    EXPECT_GE(estimation.getSymmetryAngle(), 0.0);
    EXPECT_LT(estimation.getSymmetryAngle(), M_PI);
    const Eigen::Vector3d centroid = estimation.getHandleCentroid() - estimation.getAxisPoint();
    EXPECT_LT(angleBetween(std::atan2(centroid.y(), centroid.x()), angle, 2 * M_PI), 1.5 * degree);
    const Eigen::Vector3d direction = estimation.getSymmetryDirection();
    EXPECT_LT(angleBetween(std::atan2(direction.y(), direction.x()), angle, 2 * M_PI), 1.5 * degree);
    EXPECT_LT(estimation.getAsymmetry(), 0.02);
  }
}

TEST(CylinderHandleEstimation, HandleLessVesselsHaveValueNearZero)
{
  for (const std::string kind : {"glass", "bottle", "can", "bowl", "cup", "plate"}) {
    SCOPED_TRACE(kind);
    const Cloud::Ptr cloud = sample(pcl_grasp::synthetic::makeObject(kind));
    Estimation estimation;
    EXPECT_LT(computeValue(estimation, cloud), 0.1f);
    EXPECT_LE(estimation.getHandleIndices().size(), cloud->size() / 500);
  }
}

TEST(CylinderHandleEstimation, BoxGetsTheCircleThroughItsLongSidesWhateverTheSampling)
{
  // Both mirror lines of a 6 x 10 cm box are perfect; the wider across (the 10 cm) must win.
  const pcl_grasp::synthetic::BoxParameters box;
  for (const std::uint32_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    Estimation estimation;
    computeValue(estimation, sample(pcl_grasp::synthetic::makeBox(box), 2000, seed));
    EXPECT_NEAR(estimation.getRadius(), 0.5 * box.size_y, 0.01 * box.size_y);
    EXPECT_LT(angleBetween(estimation.getSymmetryAngle(), 0.5 * M_PI, M_PI), M_PI / 180.0);
  }
}

TEST(CylinderHandleEstimation, FitOn3dHullAgreesWithOutlineFit)
{
  Estimation::Parameters parameters;
  parameters.fit_on_3d_hull = true;
  for (const std::string kind : {"mug", "glass", "bowl"}) {
    SCOPED_TRACE(kind);
    const Cloud::Ptr cloud = sample(pcl_grasp::synthetic::makeObject(kind), 3000);
    Estimation outline, hull;
    hull.setParameters(parameters);
    EXPECT_NEAR(computeValue(hull, cloud), computeValue(outline, cloud), 0.03);
    EXPECT_NEAR(hull.getRadius(), outline.getRadius(), 0.01 * outline.getRadius());
  }
  // A flat disc has no 3D hull: the fit falls back to all points.
  Cloud::Ptr disc = std::make_shared<Cloud>();
  for (int i = 0; i < 360; ++i)
    disc->push_back(pcl::PointXYZ(std::cos(i * M_PI / 180), std::sin(i * M_PI / 180), 0.f));
  Estimation flat;
  flat.setParameters(parameters);
  EXPECT_LT(computeValue(flat, disc), 0.1f);
  EXPECT_NEAR(flat.getRadius(), 1.0, 1e-3);
}

TEST(CylinderHandleEstimation, ScaleInvariant)
{
  const Cloud::Ptr mug = sampleMug(0.4f);
  auto scaled = std::make_shared<Cloud>(*mug);
  for (auto& p : *scaled)
    p.getVector3fMap() *= 1000.f;
  Estimation metres, millimetres;
  EXPECT_NEAR(computeValue(metres, mug), computeValue(millimetres, scaled), 1e-3);
  EXPECT_NEAR(millimetres.getRadius(), 1000.0 * metres.getRadius(), 1e-3 * millimetres.getRadius());
  EXPECT_NEAR(metres.getSymmetryAngle(), millimetres.getSymmetryAngle(), 1e-3);
}

TEST(CylinderHandleEstimation, PointOrderInvariant)
{
  const Cloud::Ptr mug = sampleMug(1.f);
  auto shuffled = std::make_shared<Cloud>(*mug);
  std::mt19937 engine(3);
  std::shuffle(shuffled->begin(), shuffled->end(), engine);
  Estimation original, reordered;
  EXPECT_NEAR(computeValue(original, mug), computeValue(reordered, shuffled), 1e-3);
  EXPECT_NEAR(original.getRadius(), reordered.getRadius(), 1e-4 * original.getRadius());
  const double count = static_cast<double>(original.getHandleIndices().size());
  EXPECT_NEAR(reordered.getHandleIndices().size(), count, 0.01 * count);
}

TEST(CylinderHandleEstimation, NearlyInvariantToHalfDensity)
{
  const Cloud::Ptr mug = sampleMug(0.f, 20000);
  Cloud half;
  for (float leaf = 0.001f; leaf < 0.01f; leaf += 0.00025f) {
    pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({leaf, 1})->apply(mug, half);
    if (half.size() <= mug->size() / 2)
      break;
  }
  ASSERT_GT(half.size(), mug->size() / 3);
  Estimation full, halved;
  EXPECT_NEAR(computeValue(full, mug), computeValue(halved, std::make_shared<Cloud>(half)), 0.05);
  EXPECT_NEAR(full.getRatio(), halved.getRatio(), 0.2 * full.getRatio());
  EXPECT_NEAR(full.getRadius(), halved.getRadius(), 0.02 * full.getRadius());
}

TEST(CylinderHandleEstimation, YawInvariantBehindUprightAlignment)
{
  const Cloud::Ptr mug = sampleMug(0.f);
  std::vector<float> values;
  for (const float yaw : {0.f, 1.f, 2.5f}) {
    auto turned = std::make_shared<Cloud>(*mug);
    const Eigen::Matrix3f rotation = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()).matrix();
    for (auto& p : *turned)
      p.getVector3fMap() = rotation * p.getVector3fMap();
    pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
    align.setParameters({Eigen::Vector3f::UnitZ(), true});
    align.setInputCloud(turned);
    auto aligned = std::make_shared<Cloud>();
    align.filter(*aligned);
    Estimation estimation;
    values.push_back(computeValue(estimation, aligned));
  }
  EXPECT_NEAR(values[1], values[0], 0.01);
  EXPECT_NEAR(values[2], values[0], 0.01);
}

TEST(CylinderHandleEstimation, IgnoresNanPoints)
{
  const Cloud::Ptr mug = sampleMug(0.f);
  auto with_nan = std::make_shared<Cloud>();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const auto& p : *mug) {
    with_nan->push_back(p);
    with_nan->push_back(pcl::PointXYZ(nan, p.y, p.z));
  }
  with_nan->is_dense = false;
  Estimation clean, dirty;
  const float expected = computeValue(clean, mug);
  EXPECT_FLOAT_EQ(computeValue(dirty, with_nan), expected);
  ASSERT_EQ(dirty.getHandleIndices().size(), clean.getHandleIndices().size());
  for (std::size_t i = 0; i < clean.getHandleIndices().size(); ++i)
    EXPECT_EQ(dirty.getHandleIndices()[i], 2 * clean.getHandleIndices()[i]);
}

TEST(CylinderHandleEstimation, RespectsIndices)
{
  const Cloud::Ptr mug = sampleMug(0.f);
  // A far, wide stray blob in front of the mug that the indices leave out.
  auto cloud = std::make_shared<Cloud>();
  for (int i = 0; i < 500; ++i)
    cloud->push_back(pcl::PointXYZ(1.f + 0.001f * (i % 20), 0.5f + 0.001f * (i / 20), 0.f));
  auto indices = std::make_shared<pcl::Indices>();
  for (const auto& p : *mug) {
    indices->push_back(static_cast<int>(cloud->size()));
    cloud->push_back(p);
  }
  Estimation alone, selected;
  const float expected = computeValue(alone, mug);
  selected.setIndices(indices);
  EXPECT_FLOAT_EQ(computeValue(selected, cloud), expected);
  ASSERT_EQ(selected.getHandleIndices().size(), alone.getHandleIndices().size());
  for (std::size_t i = 0; i < alone.getHandleIndices().size(); ++i)
    EXPECT_EQ(selected.getHandleIndices()[i], alone.getHandleIndices()[i] + 500);
}

TEST(CylinderHandleEstimation, FlatHorizontalDiscIsValidAndHandleLess)
{
  auto disc = std::make_shared<Cloud>();
  std::mt19937 engine(5);
  std::uniform_real_distribution<float> unit(-1.f, 1.f);
  while (disc->size() < 2000) {
    const float x = unit(engine), y = unit(engine);
    if (x * x + y * y <= 1.f)
      disc->push_back(pcl::PointXYZ(0.05f * x, 0.05f * y, 0.f));
  }
  Estimation estimation;
  EXPECT_LT(computeValue(estimation, disc), 0.1f);
  EXPECT_NEAR(estimation.getRadius(), 0.05, 0.002);
}

TEST(CylinderHandleEstimation, DegenerateInputIsInputError)
{
  const auto expect_input_error = [](const Cloud& points) {
    Estimation estimation;
    Histogram output;
    estimation.setInputCloud(std::make_shared<Cloud>(points));
    EXPECT_THROW(estimation.compute(output), pcl_grasp::InputError);
  };
  Cloud identical, collinear, vertical_plane, two;
  for (int i = 0; i < 50; ++i) {
    identical.push_back(pcl::PointXYZ(0.1f, 0.2f, 0.3f));
    collinear.push_back(pcl::PointXYZ(0.01f * i, 0.02f * i, 0.03f * i));
    vertical_plane.push_back(pcl::PointXYZ(0.01f * (i % 7), 0.01f * (i % 7), 0.01f * (i / 7)));
  }
  two.push_back(pcl::PointXYZ(0.f, 0.f, 0.f));
  two.push_back(pcl::PointXYZ(1.f, 0.f, 0.f));
  expect_input_error(identical);
  expect_input_error(collinear);
  expect_input_error(vertical_plane);
  expect_input_error(two);
  expect_input_error(Cloud());

  Estimation no_input;
  Histogram output;
  EXPECT_THROW(no_input.compute(output), pcl_grasp::InputError);
}

TEST(CylinderHandleEstimation, RejectsBadParameters)
{
  Estimation estimation;
  const auto expect_rejected = [&](auto change) {
    Estimation::Parameters parameters;
    change(parameters);
    EXPECT_THROW(estimation.setParameters(parameters), pcl_grasp::ParameterError);
  };
  expect_rejected([](Estimation::Parameters& p) { p.rotation_steps = 3; });
  expect_rejected([](Estimation::Parameters& p) { p.shell_width_fraction = -0.1; });
  expect_rejected([](Estimation::Parameters& p) { p.shell_width_fraction = std::nan(""); });
  expect_rejected([](Estimation::Parameters& p) { p.c = 0.0; });
  expect_rejected([](Estimation::Parameters& p) { p.c = std::numeric_limits<double>::infinity(); });
  expect_rejected([](Estimation::Parameters& p) { p.refit_iterations = -1; });
  EXPECT_NO_THROW(estimation.setParameters({}));
}

TEST(CylinderHandleEstimation, ValuesOnGeneratedObjects)
{
  for (const std::string& kind : pcl_grasp::synthetic::objectKinds()) {
    const Cloud::Ptr cloud = sample(pcl_grasp::synthetic::makeObject(kind));
    pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
    align.setParameters({Eigen::Vector3f::UnitZ(), true});
    align.setInputCloud(cloud);
    auto aligned = std::make_shared<Cloud>();
    align.filter(*aligned);
    Estimation estimation;
    const float value = computeValue(estimation, aligned);
    std::printf("| %-8s | %.4f | %.4f |\n", kind.c_str(), value, estimation.getRatio());
    EXPECT_TRUE(value >= 0.f && value <= 1.f);
    if (kind == "mug")
      EXPECT_GT(value, 0.8f);
  }
}

TEST(CylinderHandleEstimation, InlineHypotIsStdHypotBitForBit)
{
  std::mt19937_64 engine(11);
  std::uniform_real_distribution<double> coordinate(-0.2, 0.2);
  std::uniform_int_distribution<int> exponent(-600, 600);
  for (int i = 0; i < 200000; ++i) {
    double x = coordinate(engine), y = coordinate(engine);
    if (i % 4 == 1)
      y *= 1e-9;
    if (i % 4 == 2) {
      x = std::ldexp(x, exponent(engine));
      y = std::ldexp(y, exponent(engine));
    }
    if (i % 4 == 3)
      y = x * (1.0 + 1e-12 * coordinate(engine));
    ASSERT_EQ(pcl_grasp::cylinder_handle_detail::hypot(x, y), std::hypot(x, y)) << x << " " << y;
  }
  for (const double x : {0.0, -0.0, 1e-320, 0.04})
    for (const double y : {0.0, -0.0, 1e-320, -0.04})
      EXPECT_EQ(pcl_grasp::cylinder_handle_detail::hypot(x, y), std::hypot(x, y));
}

TEST(CylinderHandleEstimation, RadialErrorSumIsThePlainLoop)
{
  std::mt19937_64 engine(12);
  std::normal_distribution<double> noise(0.0, 0.001);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  for (const std::size_t n : {1u, 2u, 7u, 300u, 301u}) {
    std::vector<Eigen::Vector2d> points;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = angle(engine);
      points.emplace_back(0.04 * std::cos(t) + noise(engine), 0.04 * std::sin(t) + noise(engine));
    }
    points.back() = Eigen::Vector2d(0.0, points.back().y());  // one exactly on the mirror line
    for (const double centre_y : {-0.01, 0.0, 0.0037, points.front().y()}) {
      double expected = 0.0;
      for (const auto& p : points) {
        const double e = std::hypot(p.x(), p.y() - centre_y) - 0.041;
        expected += e * e;
      }
      EXPECT_EQ(pcl_grasp::cylinder_handle_detail::radialErrorSum(points, centre_y, 0.041),
                expected);
    }
  }
}

TEST(CylinderHandleEstimation, BoundedRadialErrorSumDecidesAsTheWholeSum)
{
  std::mt19937_64 engine(31);
  std::normal_distribution<double> noise(0.0, 0.002);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 301; ++i) {
    const double t = angle(engine);
    points.emplace_back(0.04 * std::cos(t) + noise(engine), 0.04 * std::sin(t) + noise(engine));
  }
  using pcl_grasp::cylinder_handle_detail::radialErrorSum;
  int stopped = 0;
  for (const double centre_y : {-0.02, 0.0, 0.005}) {
    const double whole = radialErrorSum(points, centre_y, 0.04);
    for (const double fraction : {0.0, 0.01, 0.5, 0.999, 1.0, 1.001, 2.0}) {
      const double bound = fraction * whole;
      const double bounded = radialErrorSum(points, centre_y, 0.04, bound);
      if (whole <= bound)
        EXPECT_EQ(bounded, whole);
      else
        EXPECT_GT(bounded, bound);
      EXPECT_LE(bounded, whole);
      stopped += bounded < whole;
    }
  }
  EXPECT_GT(stopped, 0);  // the bound did cut sums short
}

TEST(CylinderHandleEstimation, GoldenSectionWithBoundsFindsWhatItFindsWithout)
{
  using pcl_grasp::cylinder_handle_detail::goldenSection;
  using pcl_grasp::cylinder_handle_detail::radialErrorSum;
  std::mt19937_64 engine(32);
  std::normal_distribution<double> noise(0.0, 0.003);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 200; ++i) {
    const double t = 0.03 * i;
    points.emplace_back(0.04 * std::cos(t) + noise(engine), 0.01 + 0.04 * std::sin(t));
  }
  int evaluations = 0, cut_short = 0;
  const auto bounded = [&](double y, double bound) {
    ++evaluations;
    const double value = radialErrorSum(points, y, 0.04, bound);
    cut_short += value != radialErrorSum(points, y, 0.04);
    return value;
  };
  const auto unbounded = [&](double y, double) { return radialErrorSum(points, y, 0.04); };
  for (const auto& [a, b] : {std::pair<double, double>{-0.05, 0.05}, {0.0, 0.02}, {0.02, 0.1}})
    EXPECT_EQ(goldenSection(bounded, a, b), goldenSection(unbounded, a, b));
  EXPECT_GT(evaluations, 0);
  EXPECT_GT(cut_short, 0);
}

TEST(CylinderHandleEstimation, ConvexHullIsTheMonotoneChainOfAllPoints)
{
  using pcl_grasp::convex_hull_2d::convexHull2D;
  using pcl_grasp::cylinder_handle_detail::cross;
  const auto hullCandidates = [](std::vector<Eigen::Vector2d> points) {
    pcl_grasp::convex_hull_2d::keepHullCandidates(points);
    return points;
  };
  using pcl_grasp::convex_hull_2d::monotoneChain;
  using pcl_grasp::convex_hull_2d::sortForHull;
  std::mt19937_64 engine(33);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  const auto ring = [&](std::size_t n, double radius, double scatter, int copies,
                        const Eigen::Vector2d& offset) {
    std::vector<Eigen::Vector2d> points;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = 2.0 * M_PI * unit(engine);
      const double r = radius * (1.0 + scatter * noise(engine));
      for (int c = 0; c < copies; ++c)  // a top view: columns of points at one xy
        points.push_back(offset + r * Eigen::Vector2d(std::cos(t), std::sin(t)));
    }
    return points;
  };
  std::vector<std::vector<Eigen::Vector2d>> inputs = {
      ring(2000, 0.035, 1e-3, 3, Eigen::Vector2d::Zero()),
      ring(5000, 0.035, 0.0, 1, Eigen::Vector2d(0.3, -0.2)),
      ring(3000, 0.04, 0.3, 1, Eigen::Vector2d(1e3, 1e3)),  // a disc, far from the origin
      ring(1000, 1e4, 1e-6, 2, Eigen::Vector2d::Zero()),
  };
  // A box's outline (long straight, nearly collinear runs), a thin sliver (the centre is not
  // well inside the extremes' polygon) and a grid (exact collinear and repeated values).
  std::vector<Eigen::Vector2d> box, sliver, grid;
  for (int i = 0; i < 4000; ++i) {
    const double s = unit(engine) * 0.1 - 0.05;
    const Eigen::Vector2d side[4] = {{s, -0.03}, {s, 0.03}, {-0.05, 0.6 * s}, {0.05, 0.6 * s}};
    box.push_back(side[i % 4] + 1e-9 * Eigen::Vector2d(noise(engine), noise(engine)));
    sliver.emplace_back(s, 1e-7 * noise(engine));
  }
  for (int x = 0; x < 40; ++x)
    for (int y = 0; y < 40; ++y)
      grid.emplace_back(0.001 * x, 0.001 * y);
  inputs.push_back(box);
  inputs.push_back(sliver);
  inputs.push_back(grid);

  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const auto& points = inputs[k];
    std::vector<Eigen::Vector2d> sorted = points;
    sortForHull(sorted);
    const std::vector<Eigen::Vector2d> expected = monotoneChain(sorted);
    const std::vector<Eigen::Vector2d> hull = convexHull2D(points);
    ASSERT_EQ(hull.size(), expected.size()) << "input " << k;
    for (std::size_t i = 0; i < hull.size(); ++i)
      ASSERT_EQ(hull[i], expected[i]) << "input " << k << " vertex " << i;
    // The reference itself, brute force: every point on the inner side of every edge.
    const double size = 2.0 * (sorted.back() - sorted.front()).norm() + 1.0;
    for (std::size_t e = 0; e < hull.size(); ++e)
      for (const auto& p : points)
        ASSERT_GE(cross(hull[e], hull[(e + 1) % hull.size()], p), -1e-12 * size * size)
            << "input " << k;
  }
  // The filter is what makes it fast: it drops most of the points of a ring with some scatter
  // (a bottle's top view) and of a disc. On a sliver it cannot go by sectors and keeps all.
  EXPECT_LT(hullCandidates(inputs[0]).size(), inputs[0].size() / 4);
  EXPECT_LT(hullCandidates(inputs[2]).size(), inputs[2].size() / 10);
  EXPECT_EQ(hullCandidates(sliver).size(), sliver.size());
}

namespace
{
/** Sutherland-Hodgman as the textbook (and the symmetry search at first) has it: the reference
 * the fast intersectConvex must match bit for bit. */
std::vector<Eigen::Vector2d>
plainSutherlandHodgman(const std::vector<Eigen::Vector2d>& subject,
                       const std::vector<Eigen::Vector2d>& clip)
{
  using pcl_grasp::cylinder_handle_detail::cross;
  std::vector<Eigen::Vector2d> output = subject, input;
  for (std::size_t e = 0, m = clip.size(); e < m && !output.empty(); ++e) {
    input.swap(output);
    output.clear();
    for (std::size_t i = 0, n = input.size(); i < n; ++i) {
      const Eigen::Vector2d& p = input[i];
      const Eigen::Vector2d& q = input[(i + 1) % n];
      const double sp = cross(clip[e], clip[(e + 1) % m], p);
      const double sq = cross(clip[e], clip[(e + 1) % m], q);
      if (sp >= 0.0)
        output.push_back(p);
      if ((sp >= 0.0) != (sq >= 0.0))
        output.push_back(p + (q - p) * (sp / (sp - sq)));
    }
  }
  return output;
}

}  // namespace

TEST(CylinderHandleEstimation, IntersectConvexIsPlainSutherlandHodgman)
{
  using pcl_grasp::convex_hull_2d::convexHull2D;
  const auto plain = plainSutherlandHodgman;
  std::mt19937_64 engine(13);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Eigen::Vector2d> a, b;
    for (int i = 0; i < 5 + trial % 60; ++i) {
      a.emplace_back(coordinate(engine), coordinate(engine));
      b.emplace_back(coordinate(engine) + 0.3, coordinate(engine));
    }
    a = convexHull2D(a);
    b = convexHull2D(b);
    const auto expected = plain(a, b);
    const auto result = pcl_grasp::convex_intersection::intersectConvex(a, b);
    ASSERT_EQ(result.size(), expected.size());
    for (std::size_t i = 0; i < result.size(); ++i)
      ASSERT_EQ(result[i], expected[i]);
  }
}

TEST(CylinderHandleEstimation, IntersectConvexMatchesPlainSutherlandHodgmanOnLargeMirroredOutlines)
{
  const auto plain = plainSutherlandHodgman;
  // The symmetry search's case: a round outline of many vertices (enough for the cuts to be
  // walked to) against its own mirror image, which cuts a sliver at nearly every edge. One
  // scratch ring serves outlines of every size.
  std::mt19937_64 engine(5);
  std::uniform_real_distribution<double> jitter(-1e-4, 1e-4);
  std::vector<Eigen::Vector2d> output;
  pcl_grasp::convex_intersection::ClipRing ring;
  for (const int n : {63, 64, 65, 128, 129, 300}) {
    std::vector<Eigen::Vector2d> outline;
    for (int i = 0; i < n; ++i) {
      const double t = 2.0 * M_PI * (i + 0.3 * jitter(engine) * 1e4) / n;
      outline.emplace_back(0.04 * std::cos(t) + jitter(engine), 0.03 * std::sin(t));
    }
    outline = pcl_grasp::convex_hull_2d::convexHull2D(outline);
    for (const double angle : {0.0, 0.3, 1.1, M_PI / 2}) {
      const Eigen::Vector2d u(std::cos(angle), std::sin(angle));
      std::vector<Eigen::Vector2d> mirrored(outline.size());
      for (std::size_t i = 0, m = outline.size(); i < m; ++i)
        mirrored[m - 1 - i] = 2.0 * outline[i].dot(u) * u - outline[i];
      const auto expected = plain(outline, mirrored);
      pcl_grasp::convex_intersection::intersectConvex(outline, mirrored, output, ring);
      ASSERT_EQ(output.size(), expected.size()) << n << " vertices, angle " << angle;
      for (std::size_t i = 0; i < output.size(); ++i)
        ASSERT_EQ(output[i], expected[i]) << n << " vertices, angle " << angle << ", vertex " << i;
    }
  }
  // Two different round outlines, turned and shifted: cuts of many vertices at once, edges that
  // cut nothing, and (shifted far) no overlap at all.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Eigen::Vector2d> a, b;
    const int count = 200 + trial % 7 * 300;
    for (int i = 0; i < count; ++i) {
      const double t = 2.0 * M_PI * unit(engine), r = std::sqrt(unit(engine));
      a.emplace_back(0.05 * r * std::cos(t), 0.03 * r * std::sin(t));
      const double t2 = 2.0 * M_PI * unit(engine), r2 = std::sqrt(unit(engine));
      b.emplace_back(0.04 * r2 * std::cos(t2), 0.035 * r2 * std::sin(t2));
    }
    a = pcl_grasp::convex_hull_2d::convexHull2D(a);
    b = pcl_grasp::convex_hull_2d::convexHull2D(b);
    const double turn = 2.0 * M_PI * unit(engine);
    const Eigen::Vector2d shift((trial % 5) * 0.02 * unit(engine), 0.01 * unit(engine));
    for (auto& p : b)
      p = Eigen::Rotation2Dd(turn) * p + shift;
    const auto expected = plain(a, b);
    pcl_grasp::convex_intersection::intersectConvex(a, b, output, ring);
    ASSERT_EQ(output.size(), expected.size()) << "trial " << trial;
    for (std::size_t i = 0; i < output.size(); ++i)
      ASSERT_EQ(output[i], expected[i]) << "trial " << trial << ", vertex " << i;
  }
  // A star (not convex, under the size at which cuts are walked to) has several runs of vertices
  // outside one edge: each run is cut as the plain loop cuts it.
  std::vector<Eigen::Vector2d> star;
  for (int i = 0; i < 14; ++i) {
    const double t = 2.0 * M_PI * i / 14, r = i % 2 == 0 ? 1.0 : 0.4;
    star.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  for (const double reach : {0.3, 0.6, 0.9}) {
    const std::vector<Eigen::Vector2d> box = {{-reach, -reach}, {reach, -reach}, {reach, reach},
                                              {-reach, reach}};
    const auto expected = plain(star, box);
    pcl_grasp::convex_intersection::intersectConvex(star, box, output, ring);
    ASSERT_EQ(output.size(), expected.size()) << "box of half-width " << reach;
    for (std::size_t i = 0; i < output.size(); ++i)
      ASSERT_EQ(output[i], expected[i]) << "box of half-width " << reach << ", vertex " << i;
  }
  // Vertices exactly on a clip edge's line count as inside, as in the plain loop.
  const std::vector<Eigen::Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Eigen::Vector2d> shifted = {{0.5, 0}, {1.5, 0}, {1.5, 1}, {0.5, 1}};
  pcl_grasp::convex_intersection::intersectConvex(square, shifted, output, ring);
  EXPECT_EQ(output, plain(square, shifted));
  EXPECT_EQ(pcl_grasp::cylinder_handle_detail::signedArea(output), 0.5);
}

TEST(CylinderHandleEstimation, AnotherEstimatorOnTheSamePointsGetsTheSameResult)
{
  const Cloud::Ptr mug = sampleMug(0.7f);
  Estimation first, second;
  const float value = computeValue(first, mug);
  EXPECT_EQ(computeValue(second, mug), value);
  EXPECT_EQ(second.getHandleIndices(), first.getHandleIndices());
  EXPECT_EQ(second.getAxisPoint(), first.getAxisPoint());
  EXPECT_EQ(second.getRadius(), first.getRadius());
  EXPECT_EQ(second.getSymmetryAngle(), first.getSymmetryAngle());
  EXPECT_EQ(second.getSymmetryDirection(), first.getSymmetryDirection());
  EXPECT_EQ(second.getHandleCentroid(), first.getHandleCentroid());
  EXPECT_EQ(second.getAsymmetry(), first.getAsymmetry());
}

TEST(CylinderHandleEstimation, OtherPointsOrParametersAreFittedAfresh)
{
  const Cloud::Ptr mug = sampleMug(0.7f);
  Estimation first;
  computeValue(first, mug);

  // An inner point (not a hull vertex, so the fit stays) moved onto a handle point: one more
  // handle point.
  auto moved = std::make_shared<Cloud>(*mug);
  const auto inner = std::find_if(moved->begin(), moved->end(), [](const pcl::PointXYZ& p) {
    return horizontalDistance(p) < 0.5 * kMugRadius;
  });
  ASSERT_NE(inner, moved->end());
  ASSERT_FALSE(first.getHandleIndices().empty());
  *inner = (*mug)[first.getHandleIndices().front()];
  Estimation second;
  computeValue(second, mug);
  computeValue(second, moved);
  EXPECT_EQ(second.getHandleIndices().size(), first.getHandleIndices().size() + 1);

  // A wider shell leaves fewer points outside it.
  Estimation wider;
  Estimation::Parameters parameters;
  parameters.shell_width_fraction = 0.5;
  wider.setParameters(parameters);
  computeValue(first, mug);
  computeValue(wider, mug);
  EXPECT_LT(wider.getHandleIndices().size(), first.getHandleIndices().size());
}
