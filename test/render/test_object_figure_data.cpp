#include "render_test_helpers.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/plate_rim_grasp.h>
#include <pcl_grasp/render/object_figure_data.h>

#include <gtest/gtest.h>

#include <cmath>

using pcl_grasp::ObjectFigureData;

namespace
{
pcl_grasp_test::XYZCloud::Ptr
plateCloud()
{
  pcl_grasp::synthetic::PlateParameters plate;
  plate.segments = 48;
  return pcl_grasp_test::sample(pcl_grasp::synthetic::makePlate(plate), 4000, 3);
}
}  // namespace

TEST(ObjectFigureData, FromResultMapsTheGraspToTheAlignedFrame)
{
  pcl_grasp::PipelineResult result;
  result.label = "bottle";
  result.classes = {"bottle", "plate", "mug"};
  result.margins = {0.5, -1.0, -1.0};
  result.aligned_cloud = pcl_grasp_test::sample(pcl_grasp::synthetic::makeCan(), 1000, 1);
  result.input_to_aligned = Eigen::Translation3f(0.f, 0.f, -0.2f) *
                            Eigen::AngleAxisf(static_cast<float>(M_PI) / 2.f, Eigen::Vector3f::UnitZ());
  result.has_grasp = true;
  result.grasp.position = {0.1f, 0.f, 0.25f};
  result.grasp.frame = pcl_grasp::Grasp::makeFrame(-Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY());
  result.grasp.width = 0.066f;
  result.timings_ms = {{"total", 3.0}};

  const ObjectFigureData data = ObjectFigureData::fromResult(result, "can.ply");
  EXPECT_EQ(data.name, "can.ply");
  EXPECT_EQ(data.label, "bottle");
  EXPECT_EQ(data.margins, result.margins);
  EXPECT_EQ(data.cloud, result.aligned_cloud);
  ASSERT_TRUE(data.has_grasp);
  // Rotated a quarter turn about Z, then lowered by 0.2.
  EXPECT_TRUE(data.grasp.position.isApprox(Eigen::Vector3f(0.f, 0.1f, 0.05f), 1e-5f));
  EXPECT_TRUE(data.grasp.approach().isApprox(-Eigen::Vector3f::UnitY(), 1e-5f));
  EXPECT_FLOAT_EQ(data.grasp.width, 0.066f);
  ASSERT_EQ(data.timings_ms.size(), 1u);
  // A can's cylinder: its radius, standing on z = 0.
  ASSERT_TRUE(data.has_cylinder);
  EXPECT_NEAR(data.cylinder.radius, 0.033f, 0.002f);
  EXPECT_NEAR(data.cylinder.height, 0.115f, 0.002f);
  EXPECT_TRUE(data.bucket_maxima.empty());
}

TEST(ObjectFigureData, FromResultWithoutACloudIsAnInputError)
{
  EXPECT_THROW(ObjectFigureData::fromResult(pcl_grasp::PipelineResult{}, "x"),
               pcl_grasp::InputError);
}

TEST(ObjectFigureData, FindsTheMugsHandleOutsideItsCylinder)
{
  const ObjectFigureData data = pcl_grasp_test::mugFigureData();
  ASSERT_TRUE(data.has_cylinder);
  EXPECT_NEAR(data.cylinder.radius, 0.04f, 0.003f);
  ASSERT_FALSE(data.handle_indices.empty());
  // The handle is along +X, beyond the body.
  for (const auto i : data.handle_indices)
    EXPECT_GT((*data.cloud)[i].x, 0.04f);
}

TEST(ObjectFigureData, BucketMaximaOnlyForPlates)
{
  ObjectFigureData data;
  data.cloud = plateCloud();
  data.label = "bottle";
  data.computeRoles();
  EXPECT_TRUE(data.bucket_maxima.empty());
  data.label = "plate";
  data.computeRoles();
  EXPECT_FALSE(data.bucket_maxima.empty());
  EXPECT_LE(data.bucket_maxima.size(), 6u);
}

TEST(PlateRimGrasp, BucketMaximaAreEachSlabsPointOfLargestX)
{
  const auto cloud = plateCloud();
  pcl_grasp::PlateRimGrasp rim;
  EXPECT_TRUE(rim.getBucketMaxima().empty());
  rim.estimate({cloud, "plate", {}, std::nullopt});
  // Brute force: six slabs between the lowest and highest z, the largest x in each.
  float z_min = 1e9f, z_max = -1e9f;
  for (const auto& p : *cloud) {
    z_min = std::min(z_min, p.z);
    z_max = std::max(z_max, p.z);
  }
  std::vector<int> best(6, -1);
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const auto& p = (*cloud)[i];
    const int b = std::min(5, static_cast<int>((p.z - z_min) / (z_max - z_min) * 6));
    if (best[b] < 0 || p.x > (*cloud)[best[b]].x)
      best[b] = static_cast<int>(i);
  }
  std::vector<Eigen::Vector3f> expected;
  for (const int i : best)
    if (i >= 0)
      expected.push_back((*cloud)[i].getVector3fMap());
  ASSERT_EQ(rim.getBucketMaxima().size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k)
    EXPECT_TRUE(rim.getBucketMaxima()[k].isApprox(expected[k])) << k;
}

TEST(ObjectFigureData, TooFewPointsLeaveTheRolesEmptyWithAWarning)
{
  ObjectFigureData data;
  auto cloud = std::make_shared<pcl_grasp_test::XYZCloud>();
  cloud->push_back(pcl::PointXYZ(0.f, 0.f, 0.f));
  cloud->push_back(pcl::PointXYZ(0.f, 0.f, 0.1f));
  data.cloud = cloud;
  data.label = "plate";
  data.computeRoles();
  EXPECT_FALSE(data.has_cylinder);
  EXPECT_TRUE(data.handle_indices.empty());
  EXPECT_TRUE(data.bucket_maxima.empty());
  EXPECT_EQ(data.warnings.size(), 2u);
}
