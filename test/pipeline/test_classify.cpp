#include "pipeline_test_helpers.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/object_loader.h>
#include <pcl_grasp/io/ply_writer.h>
#include <pcl_grasp/pipeline/classify.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

using pcl_grasp::Classify;
using pcl_grasp::InputError;
using pcl_grasp_test::TempDir;

namespace
{
std::shared_ptr<pcl_grasp::Pipeline<pcl::PointXYZ>>
smallPipeline()
{
  auto pipeline = std::make_shared<pcl_grasp::Pipeline<pcl::PointXYZ>>();
  pipeline->setSignature(pcl_grasp::makeSignatureEstimator("ours"));
  pipeline->setClassifier(pcl_grasp_test::smallClassifier());
  return pipeline;
}
}  // namespace

TEST(Classify, GivesTheSameAnswersAsThePipeline)
{
  auto pipeline = smallPipeline();
  Classify classify(pipeline);
  for (const auto& mesh : {pcl_grasp_test::mugMesh(), pcl_grasp_test::bottleMesh()}) {
    const auto cloud = pcl_grasp_test::sampleMesh(mesh, 2000, 9);
    const auto expected = pipeline->run(cloud);
    ASSERT_TRUE(expected.has_grasp);
    classify.setPointCloud(cloud);
    EXPECT_EQ(classify.getObjectClass(), expected.label);
    EXPECT_TRUE(classify.getGrippingPoint().isApprox(expected.grasp.position, 1e-6f));
    EXPECT_TRUE(classify.getGrippingVector().isApprox(expected.grasp.approach(), 1e-6f));
    EXPECT_EQ(classify.getResult().margins, expected.margins);
  }
}

TEST(Classify, FromAConfigFileAndAnObjectFile)
{
  TempDir dir;
  pcl_grasp_test::saveSmallBundle(dir.file("model"));
  pcl_grasp_test::writeFile(dir.file("pipeline.yaml"), pcl_grasp_test::standardConfigText());
  // A mug lying with its axis on +Y in the file, in millimetres.
  auto mesh = pcl_grasp_test::mugMesh();
  Eigen::Affine3f to_file =
      Eigen::Affine3f(Eigen::Scaling(1000.f)) *
      Eigen::AngleAxisf(-static_cast<float>(M_PI) / 2, Eigen::Vector3f::UnitX());
  mesh.transform(to_file);
  pcl_grasp::io::writePlyMesh(dir.file("mug.ply"), mesh);
  pcl_grasp::io::LoadOptions options;
  options.scale_to_m = 0.001;
  options.rotation = pcl_grasp::io::upAxisRotation("+Y");

  Classify classify(dir.file("pipeline.yaml"));
  classify.setPointCloud(dir.file("mug.ply"), options);
  pcl_grasp::Pipeline<pcl::PointXYZ> pipeline(
      pcl_grasp::loadPipelineConfig(dir.file("pipeline.yaml")));
  const auto expected =
      pipeline.run(pcl_grasp::io::loadObject<pcl::PointXYZ>(dir.file("mug.ply"), options));
  EXPECT_EQ(classify.getObjectClass(), expected.label);
  EXPECT_EQ(classify.getObjectClass(), "mug");
  EXPECT_TRUE(classify.getGrippingPoint().isApprox(expected.grasp.position, 1e-6f));
  EXPECT_TRUE(classify.getGrippingVector().isApprox(expected.grasp.approach(), 1e-6f));
}

TEST(Classify, SetSensorOriginOverridesTheCloudsUntilToldToUseItAgain)
{
  auto pipeline = smallPipeline();
  Classify classify(pipeline);
  auto cloud = std::make_shared<pcl_grasp_test::XYZCloud>(
      *pcl_grasp_test::sampleMesh(pcl_grasp_test::bottleMesh(), 2000, 3));
  const Eigen::Vector3f in_file(0.7f, 0.2f, 0.3f), given(-0.6f, -0.3f, 0.4f);
  cloud->sensor_origin_.head<3>() = in_file;
  classify.setPointCloud(cloud);
  ASSERT_TRUE(classify.getResult().sensor_origin.has_value());
  EXPECT_TRUE(classify.getResult().sensor_origin->isApprox(in_file));

  classify.setSensorOrigin(given);
  EXPECT_TRUE(classify.getResult().sensor_origin->isApprox(given));
  const auto expected = pipeline->run(cloud, given);
  EXPECT_TRUE(classify.getGrippingVector().isApprox(expected.grasp.approach(), 1e-6f));
  // Kept for the next cloud too.
  classify.setPointCloud(cloud);
  EXPECT_TRUE(classify.getResult().sensor_origin->isApprox(given));

  classify.setSensorOrigin(std::nullopt);
  EXPECT_FALSE(classify.getResult().sensor_origin.has_value());
  classify.useCloudSensorOrigin();
  EXPECT_TRUE(classify.getResult().sensor_origin->isApprox(in_file));
  EXPECT_THROW(classify.setSensorOrigin(Eigen::Vector3f(0.f, INFINITY, 0.f)),
               pcl_grasp::ParameterError);
}

TEST(Classify, GetBeforeSetIsAnInputError)
{
  Classify classify(smallPipeline());
  EXPECT_THROW(classify.getObjectClass(), InputError);
  EXPECT_THROW(classify.getGrippingPoint(), InputError);
  EXPECT_THROW(classify.getGrippingVector(), InputError);
  EXPECT_THROW(classify.getResult(), InputError);
}

TEST(Classify, NewCloudGivesANewResult)
{
  Classify classify(smallPipeline());
  classify.setPointCloud(pcl_grasp_test::sampleMesh(pcl_grasp_test::mugMesh(), 2000, 1));
  EXPECT_EQ(classify.getObjectClass(), "mug");
  classify.setPointCloud(pcl_grasp_test::sampleMesh(pcl_grasp_test::bowlMesh(), 2000, 1));
  EXPECT_EQ(classify.getObjectClass(), "plate");
}

TEST(Classify, MissingFileIsAnInputErrorNamingIt)
{
  Classify classify(smallPipeline());
  try {
    classify.setPointCloud(std::string("/nonexistent/object.ply"));
    FAIL() << "no InputError";
  }
  catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/object.ply"), std::string::npos);
  }
}

TEST(Classify, NullPipelineOrCloudIsRejected)
{
  EXPECT_THROW(Classify(std::shared_ptr<pcl_grasp::Pipeline<pcl::PointXYZ>>()),
               pcl_grasp::ParameterError);
  Classify classify(smallPipeline());
  EXPECT_THROW(classify.setPointCloud(pcl_grasp_test::XYZCloud::ConstPtr()), InputError);
}

TEST(Classify, DefaultUsesTheShippedConfiguration)
{
  const std::string config = pcl_grasp::defaultConfigPath();
  if (!std::filesystem::exists(std::filesystem::path(config).parent_path() / "signature.txt"))
    GTEST_SKIP() << "no bundle shipped next to " << config;
  Classify classify;
  classify.setPointCloud(pcl_grasp_test::sampleMesh(pcl_grasp_test::bottleMesh(), 3000, 2));
  const std::string label = classify.getObjectClass();
  const auto& classes = classify.getResult().classes;
  EXPECT_TRUE(label == "unknown" ||
              std::find(classes.begin(), classes.end(), label) != classes.end())
      << label;
  EXPECT_EQ(classify.getPipeline()->getSignature()->name(), "ours+profile");
}
