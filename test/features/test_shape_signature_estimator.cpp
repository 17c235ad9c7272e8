#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/shape_signature.h>
#include <pcl_grasp/features/shape_signature_estimation.h>
#include <pcl_grasp/features/shape_signature_estimator.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include "cloud_fixtures.h"

#include <memory>
#include <set>
#include <string>
#include <vector>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using pcl_grasp::ShapeSignatureEstimator;
using Parameters = ShapeSignatureEstimator::Estimation::Parameters;

namespace
{
Cloud::Ptr
alignedMug()
{
  pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
  align.setParameters({Eigen::Vector3f::UnitZ(), true});
  align.setInputCloud(pcl_grasp_test::sample(pcl_grasp::synthetic::makeObject("mug"), 3000));
  auto output = std::make_shared<Cloud>();
  align.filter(*output);
  return output;
}

/** The values of ShapeSignatureEstimation run directly. */
std::vector<float>
estimationValues(const Cloud::ConstPtr& cloud, const Parameters& parameters)
{
  pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ> estimation;
  estimation.setParameters(parameters);
  estimation.setInputCloud(cloud);
  pcl::PointCloud<pcl_grasp::ShapeSignature14> output;
  estimation.compute(output);
  return std::vector<float>(output[0].histogram, output[0].histogram + 14);
}
}  // namespace

TEST(ShapeSignatureEstimator, IsNamedOursWithFourteenUniqueEntryNames)
{
  ShapeSignatureEstimator estimator;
  EXPECT_EQ(estimator.name(), "ours");
  EXPECT_EQ(estimator.size(), 14u);
  const auto names = estimator.entryNames();
  ASSERT_EQ(names.size(), 14u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), 14u);
  for (std::size_t i = 0; i < names.size(); ++i)
    EXPECT_EQ(names[i], pcl_grasp::shapeSignatureEntryNames()[i]);
}

TEST(ShapeSignatureEstimator, ConfigurationIsOneLineNamingEveryParameter)
{
  const std::string configuration = ShapeSignatureEstimator().configuration();
  EXPECT_EQ(configuration.rfind("ours ", 0), 0u) << configuration;
  EXPECT_EQ(configuration.find('\n'), std::string::npos);
  for (const std::string field :
       {"handle=cylinder", "axis_ratio.extent_trim_fraction=0.01",
        "taper.initial_slice_fraction=0.05", "taper.min_points_per_slice=10",
        "circle.ends.slice_fraction=0.1", "circle.c=15",
        "rectangle.ends.outline_sectors=48", "cylinder_handle.shell_width_fraction=0.15",
        "cylinder_handle.fit_on_3d_hull=false", "hough_handle.raster_resolution=128",
        "hough_handle.hough_theta_resolution_rad=0.017453292519943295", "hough_handle.c=50"})
    EXPECT_NE(configuration.find(" " + field), std::string::npos)
        << field << " in " << configuration;
}

TEST(ShapeSignatureEstimator, ConfigurationChangesWithEveryKindOfParameter)
{
  const std::string base = ShapeSignatureEstimator().configuration();
  std::vector<Parameters> changed(6);
  changed[0].handle = ShapeSignatureEstimator::Estimation::HandleMethod::hough;
  // Written with full precision: a change in the 15th digit shows.
  changed[1].taper.initial_slice_fraction = 0.05 + 1e-15;
  changed[2].rectangle.ends.outline_tolerance = 0.02;
  changed[3].cylinder_handle.refit_iterations = 4;
  changed[4].hough_handle.boundary_margin_fraction = 0.04;
  changed[5].axis_ratio.refine_axes = false;
  std::set<std::string> configurations = {base};
  for (const auto& parameters : changed) {
    const std::string configuration = ShapeSignatureEstimator(parameters).configuration();
    EXPECT_NE(configuration, base);
    configurations.insert(configuration);
  }
  EXPECT_EQ(configurations.size(), 7u);
  EXPECT_EQ(ShapeSignatureEstimator(Parameters{}).configuration(), base);
}

TEST(ShapeSignatureEstimator, ComputeEqualsTheEstimationClass)
{
  const auto mug = alignedMug();
  Parameters hough;
  hough.handle = ShapeSignatureEstimator::Estimation::HandleMethod::hough;
  for (const auto& parameters : {Parameters{}, hough}) {
    ShapeSignatureEstimator estimator(parameters);
    const std::vector<float> values = estimator.compute(*mug);
    EXPECT_EQ(values, estimationValues(mug, parameters));
    // Twice in a row on the same estimator: the same values.
    EXPECT_EQ(estimator.compute(*mug), values);
  }
}

TEST(ShapeSignatureEstimator, ExposesTheEstimationSideResults)
{
  const auto mug = alignedMug();
  ShapeSignatureEstimator estimator;
  estimator.compute(*mug);
  EXPECT_FALSE(estimator.getEstimation().getCylinderHandle().getHandleIndices().empty());
  EXPECT_GT(estimator.getEstimation().getCylinderHandle().getRadius(), 0.0);
}

TEST(ShapeSignatureEstimator, BadInputAndBadParametersThrow)
{
  ShapeSignatureEstimator estimator;
  EXPECT_THROW(estimator.compute(Cloud()), pcl_grasp::InputError);
  Parameters bad;
  bad.circle.c = -1.0;
  EXPECT_THROW(ShapeSignatureEstimator{bad}, pcl_grasp::ParameterError);
}
