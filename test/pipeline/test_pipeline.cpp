#include "pipeline_test_helpers.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/filters/virtual_scanner.h>
#include <pcl_grasp/pipeline/filter_stage_registry.h>
#include <pcl_grasp/pipeline/pipeline.h>

#include <pcl/common/transforms.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

using pcl_grasp::ConfigError;
using pcl_grasp::ModelError;
using pcl_grasp::Pipeline;
using pcl_grasp::PipelineConfig;
using pcl_grasp::PipelineResult;
using pcl_grasp_test::TempDir;
using XYZPipeline = Pipeline<pcl::PointXYZ>;

namespace
{
/** A folder with the small bundle in model/ and the standard pipeline.yaml. */
struct ConfiguredFolder
{
  TempDir dir;
  ConfiguredFolder(const std::string& text = pcl_grasp_test::standardConfigText())
  {
    pcl_grasp_test::saveSmallBundle(dir.file("model"));
    pcl_grasp_test::writeFile(dir.file("pipeline.yaml"), text);
  }
  PipelineConfig
  config() const
  {
    return pcl_grasp::loadPipelineConfig(dir.file("pipeline.yaml"));
  }
};

/** A configuration with no filters and the small classifier, for the frame tests: filters such as
 * the voxel grid are not invariant under rotation of the input. */
XYZPipeline
bareInCodePipeline()
{
  XYZPipeline pipeline;
  pipeline.setSignature(pcl_grasp::makeSignatureEstimator("ours"));
  pipeline.setClassifier(pcl_grasp_test::smallClassifier());
  return pipeline;
}

void
expectSameResult(const PipelineResult& a, const PipelineResult& b)
{
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.classes, b.classes);
  EXPECT_EQ(a.margins, b.margins);
  EXPECT_EQ(a.rejected, b.rejected);
  EXPECT_EQ(a.has_grasp, b.has_grasp);
  EXPECT_EQ(a.grasp.strategy, b.grasp.strategy);
  EXPECT_TRUE(a.grasp.position.isApprox(b.grasp.position, 1e-6f));
  EXPECT_TRUE(a.grasp.frame.isApprox(b.grasp.frame, 1e-6f));
  EXPECT_FLOAT_EQ(a.grasp.width, b.grasp.width);
  EXPECT_EQ(a.filtered_points, b.filtered_points);
  ASSERT_EQ(a.timings_ms.size(), b.timings_ms.size());
  for (std::size_t i = 0; i < a.timings_ms.size(); ++i)
    EXPECT_EQ(a.timings_ms[i].first, b.timings_ms[i].first);
}
}  // namespace

TEST(Pipeline, YamlAndCodeGiveTheSameResult)
{
  ConfiguredFolder folder;
  XYZPipeline from_yaml(folder.config());

  XYZPipeline in_code;
  in_code.addFilter(pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.003f, 1}));
  in_code.addFilter(pcl_grasp::makeOutlierRemovalStage<pcl::PointXYZ>({10, 2.5}));
  in_code.setSignature(pcl_grasp::makeSignatureEstimator("ours"));
  in_code.setClassifier(pcl_grasp::loadBundle(folder.dir.file("model")));

  for (const auto& mesh : {pcl_grasp_test::mugMesh(), pcl_grasp_test::bottleMesh()}) {
    const auto cloud = pcl_grasp_test::sampleMesh(mesh, 3000, 7);
    expectSameResult(from_yaml.run(cloud), in_code.run(cloud));
  }
}

TEST(Pipeline, ClassifiesTrainedKinds)
{
  ConfiguredFolder folder;
  XYZPipeline pipeline(folder.config());
  EXPECT_EQ(pipeline.run(pcl_grasp_test::sampleMesh(pcl_grasp_test::mugMesh(), 2000, 3)).label,
            "mug");
  EXPECT_EQ(pipeline.run(pcl_grasp_test::sampleMesh(pcl_grasp_test::bottleMesh(), 2000, 3)).label,
            "bottle");
  EXPECT_EQ(pipeline.run(pcl_grasp_test::sampleMesh(pcl_grasp_test::bowlMesh(), 2000, 3)).label,
            "plate");
}

TEST(Pipeline, RunAgainOnAnotherCloudAndBackGivesBitwiseTheSameResult)
{
  // The pipeline keeps its stages' output clouds and its aligner's buffers between runs.
  ConfiguredFolder folder;
  XYZPipeline pipeline(folder.config());
  const auto mug = pcl_grasp_test::sampleMesh(pcl_grasp_test::mugMesh(), 3000, 3);
  const auto bottle = pcl_grasp_test::sampleMesh(pcl_grasp_test::bottleMesh(), 2000, 4);
  const PipelineResult first = pipeline.run(mug);
  const PipelineResult other = pipeline.run(bottle);
  const PipelineResult again = pipeline.run(mug);
  EXPECT_EQ(other.label, "bottle");
  EXPECT_EQ(again.margins, first.margins);
  EXPECT_EQ(again.grasp.position, first.grasp.position);
  EXPECT_EQ(again.grasp.frame, first.grasp.frame);
  EXPECT_EQ(again.grasp.width, first.grasp.width);
  ASSERT_EQ(again.aligned_cloud->size(), first.aligned_cloud->size());
  for (std::size_t i = 0; i < first.aligned_cloud->size(); ++i)
    ASSERT_EQ((*again.aligned_cloud)[i].getVector3fMap(), (*first.aligned_cloud)[i].getVector3fMap());
  // A fresh pipeline agrees with the reused one.
  XYZPipeline fresh(folder.config());
  EXPECT_EQ(fresh.run(mug).margins, first.margins);
}

TEST(Pipeline, TimingsListEveryStageInOrder)
{
  ConfiguredFolder folder;
  XYZPipeline pipeline(folder.config());
  const auto result = pipeline.run(pcl_grasp_test::sampleMesh(pcl_grasp_test::mugMesh()));
  const std::vector<std::string> expected = {"voxel_grid", "outlier_removal", "alignment",
                                             "signature",  "classifier",      "grasp",
                                             "total"};
  ASSERT_EQ(result.timings_ms.size(), expected.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(result.timings_ms[i].first, expected[i]);
    EXPECT_GE(result.timings_ms[i].second, 0.0);
    if (i + 1 < expected.size())
      sum += result.timings_ms[i].second;
  }
  EXPECT_GE(result.timing("total"), sum * 0.999);
  EXPECT_EQ(result.input_points, 2000u);
  EXPECT_LT(result.filtered_points, result.input_points);
}

TEST(Pipeline, CustomStageNamedInTheConfigIsUsed)
{
  static std::atomic<int> calls{0};
  // Drops every point above max_z, and counts its runs.
  class LowerPart : public pcl_grasp::FilterStage<pcl::PointXYZ>
  {
  public:
    LowerPart(std::string name, float max_z) : name_(std::move(name)), max_z_(max_z) {}
    std::string
    name() const override
    {
      return name_;
    }
    void
    apply(const PointCloud::ConstPtr& input, PointCloud& output) override
    {
      ++calls;
      PointCloud kept;
      for (const auto& p : *input)
        if (p.z <= max_z_)
          kept.push_back(p);
      output = kept;
    }

  private:
    std::string name_;
    float max_z_;
  };
  pcl_grasp::registerFilterStage<pcl::PointXYZ>(
      "test_lower_part", [](const std::string& name, const YAML::Node& node) {
        pcl_grasp::StageParameters p(node);
        const float max_z = p.get("max_z", 1.f);
        p.finish();
        return std::make_shared<LowerPart>(name, max_z);
      });

  ConfiguredFolder folder("filters:\n"
                          "  - type: test_lower_part\n"
                          "    name: below_6cm\n"
                          "    max_z: 0.06\n"
                          "signature: ours\n"
                          "model: model\n");
  XYZPipeline pipeline(folder.config());
  const auto cloud = pcl_grasp_test::sampleMesh(pcl_grasp_test::bottleMesh(), 2000, 5);
  std::size_t below = 0;
  for (const auto& p : *cloud)
    below += p.z <= 0.06f ? 1 : 0;
  const int before = calls;
  const auto result = pipeline.run(cloud);
  EXPECT_EQ(calls, before + 1);
  EXPECT_EQ(result.filtered_points, below);
  EXPECT_GE(result.timing("below_6cm"), 0.0);
}

TEST(Pipeline, UnknownStageInAHandBuiltConfigIsAConfigError)
{
  PipelineConfig config;
  config.source = "hand.yaml";
  config.filters.push_back({"no_such_stage", "mine", YAML::Node()});
  try {
    XYZPipeline pipeline(config);
    FAIL() << "no ConfigError";
  }
  catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("hand.yaml: filters[0] (mine)"), std::string::npos) << message;
    EXPECT_NE(message.find("'no_such_stage'"), std::string::npos) << message;
    EXPECT_NE(message.find("voxel_grid"), std::string::npos) << message;
  }
}

TEST(Pipeline, UnknownStageInAFileIsAConfigError)
{
  ConfiguredFolder folder("filters:\n  - type: median\nmodel: model\n");
  EXPECT_THROW(folder.config(), ConfigError);
}

TEST(Pipeline, BundleOfAnotherSignatureIsAModelError)
{
  ConfiguredFolder folder;
  pcl_grasp_test::saveSmallBundle(folder.dir.file("model"), "some other signature v1");
  try {
    XYZPipeline pipeline(folder.config());
    FAIL() << "no ModelError";
  }
  catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("some other signature v1"), std::string::npos)
        << e.what();
  }
}

TEST(Pipeline, SwitchingToAnotherSignatureAfterTheBundleIsAModelError)
{
  ConfiguredFolder folder;
  XYZPipeline pipeline(folder.config());
  EXPECT_THROW(pipeline.setSignature(pcl_grasp::makeSignatureEstimator("esf")), ModelError);
  EXPECT_EQ(pipeline.getSignature()->name(), "ours");
}

TEST(Pipeline, ClassifierOfAnotherSizeIsAModelError)
{
  XYZPipeline pipeline;
  pipeline.setSignature(pcl_grasp::makeSignatureEstimator("esf"));
  EXPECT_THROW(pipeline.setClassifier(pcl_grasp_test::smallClassifier()), ModelError);
}

TEST(Pipeline, RunWithoutClassifierIsAModelError)
{
  XYZPipeline pipeline;
  pipeline.setSignature(pcl_grasp::makeSignatureEstimator("ours"));
  EXPECT_THROW(pipeline.run(pcl_grasp_test::sampleMesh(pcl_grasp_test::mugMesh())), ModelError);
}

TEST(Pipeline, NullOrEmptyCloudIsAnInputError)
{
  auto pipeline = bareInCodePipeline();
  EXPECT_THROW(pipeline.run(nullptr), pcl_grasp::InputError);
  EXPECT_THROW(pipeline.run(std::make_shared<pcl_grasp_test::XYZCloud>()), pcl_grasp::InputError);
}

// Found by fuzz_pipeline: without filters, NaN points reached the alignment (which leaves them
// out) and filtered_points counted them, so it disagreed with aligned_cloud.
TEST(Pipeline, NonFinitePointsThatNoFilterRemovedAreNotCounted)
{
  auto pipeline = bareInCodePipeline();
  auto cloud = std::make_shared<pcl_grasp_test::XYZCloud>(
      *pcl_grasp_test::sampleMesh(pcl_grasp_test::mugMesh(), 1000, 3));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  (*cloud)[10].x = nan;
  (*cloud)[20].z = std::numeric_limits<float>::infinity();
  cloud->is_dense = false;
  const auto result = pipeline.run(cloud);
  EXPECT_EQ(result.input_points, 1000u);
  EXPECT_EQ(result.filtered_points, 998u);
  ASSERT_TRUE(result.aligned_cloud);
  EXPECT_EQ(result.aligned_cloud->size(), 998u);
}

TEST(Pipeline, CloudOverMaxInputPointsIsAnInputErrorBeforeAnyStageRuns)
{
  static std::atomic<int> calls{0};
  class CountingStage : public pcl_grasp::FilterStage<pcl::PointXYZ>
  {
  public:
    std::string
    name() const override
    {
      return "counting";
    }
    void
    apply(const PointCloud::ConstPtr& input, PointCloud& output) override
    {
      ++calls;
      output = *input;
    }
  };
  auto pipeline = bareInCodePipeline();
  pipeline.addFilter(std::make_shared<CountingStage>());
  pipeline.setMaxInputPoints(999);
  EXPECT_EQ(pipeline.getMaxInputPoints(), 999u);
  const auto cloud = pcl_grasp_test::sampleMesh(pcl_grasp_test::mugMesh(), 1000, 3);
  try {
    pipeline.run(cloud);
    ADD_FAILURE() << "no InputError";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "Pipeline::run: the input cloud has 1000 points, over max_input_points = 999");
  }
  EXPECT_EQ(calls, 0);
  pipeline.setMaxInputPoints(1000);  // the limit itself is allowed
  EXPECT_EQ(pipeline.run(cloud).input_points, 1000u);
  EXPECT_EQ(calls, 1);
}

TEST(Pipeline, MaxInputPointsDefaultsToTenMillionAndComesFromTheConfiguration)
{
  EXPECT_EQ(XYZPipeline().getMaxInputPoints(), 10000000u);
  ConfiguredFolder folder("signature: ours\nmodel: model\nmax_input_points: 500\n");
  XYZPipeline pipeline(folder.config());
  EXPECT_EQ(pipeline.getMaxInputPoints(), 500u);
  EXPECT_THROW(pipeline.run(pcl_grasp_test::sampleMesh(pcl_grasp_test::mugMesh(), 501, 3)),
               pcl_grasp::InputError);
}

TEST(Pipeline, ZeroMaxInputPointsIsAParameterError)
{
  XYZPipeline pipeline;
  EXPECT_THROW(pipeline.setMaxInputPoints(0), pcl_grasp::ParameterError);
  EXPECT_EQ(pipeline.getMaxInputPoints(), 10000000u);
  PipelineConfig config;
  config.max_input_points = 0;
  EXPECT_THROW(XYZPipeline{config}, ConfigError);
}

// Found by fuzz_pipeline: points at 1e38 m (and a sensor origin as far) reached bottle_side,
// which returned an infinite width as a grasp.
TEST(Pipeline, PointsOrSensorOriginFarBeyondAnObjectAreAnInputError)
{
  auto pipeline = bareInCodePipeline();
  auto cloud = std::make_shared<pcl_grasp_test::XYZCloud>(
      *pcl_grasp_test::sampleMesh(pcl_grasp_test::mugMesh(), 1000, 3));
  (*cloud)[7].y = -1.7e38f;
  try {
    pipeline.run(cloud);
    ADD_FAILURE() << "no InputError";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_STREQ(e.what(), "Pipeline::run: point 7 lies beyond 100000 m of the origin (is the "
                           "cloud in metres?)");
  }
  (*cloud)[7].y = 0.01f;
  cloud->sensor_origin_ = Eigen::Vector4f(0.f, 2e5f, 0.f, 0.f);
  EXPECT_THROW(pipeline.run(cloud), pcl_grasp::InputError);
  cloud->sensor_origin_ = Eigen::Vector4f(0.f, 0.9e5f, 0.f, 0.f);
  EXPECT_NO_THROW(pipeline.run(cloud));
}

TEST(Pipeline, RejectionMarginOverrideRejects)
{
  auto pipeline = bareInCodePipeline();
  const auto cloud = pcl_grasp_test::sampleMesh(pcl_grasp_test::mugMesh());
  const auto accepted = pipeline.run(cloud);
  EXPECT_FALSE(accepted.rejected);
  pipeline.setRejectionMargin(100.0);
  const auto rejected = pipeline.run(cloud);
  EXPECT_TRUE(rejected.rejected);
  EXPECT_EQ(rejected.label, "unknown");
  EXPECT_EQ(rejected.margins, accepted.margins);
}

TEST(Pipeline, GraspComesBackInTheInputFrame)
{
  const auto cloud = pcl_grasp_test::sampleMesh(pcl_grasp_test::mugMesh(), 2000, 11);
  const Eigen::Affine3f moved =
      Eigen::Translation3f(0.4f, -0.25f, 0.7f) *
      Eigen::AngleAxisf(0.9f, Eigen::Vector3f(1.f, 2.f, 0.5f).normalized());
  auto moved_cloud = std::make_shared<pcl_grasp_test::XYZCloud>();
  pcl::transformPointCloud(*cloud, *moved_cloud, moved);

  auto upright = bareInCodePipeline();
  auto tilted = bareInCodePipeline();
  pcl_grasp::UprightAlignmentParameters alignment = upright.getAlignment();
  alignment.up = moved.linear() * Eigen::Vector3f::UnitZ();
  tilted.setAlignment(alignment);

  const auto original = upright.run(cloud);
  const auto transformed = tilted.run(moved_cloud);
  ASSERT_TRUE(original.has_grasp);
  ASSERT_TRUE(transformed.has_grasp);
  EXPECT_EQ(transformed.label, original.label);
  EXPECT_EQ(transformed.grasp.strategy, original.grasp.strategy);
  EXPECT_LT((transformed.grasp.position - moved * original.grasp.position).norm(), 1e-3f);
  EXPECT_GT(transformed.grasp.approach().dot(moved.linear() * original.grasp.approach()), 0.999f);
  EXPECT_GT(std::abs(transformed.grasp.closing().dot(moved.linear() * original.grasp.closing())),
            0.999f);
  EXPECT_NEAR(transformed.grasp.width, original.grasp.width, 1e-3f);
}

TEST(Pipeline, GraspPositionIsOnTheInputObject)
{
  // The translation is undone: the grasp of an object far from the origin lies on it.
  const auto cloud = pcl_grasp_test::sampleMesh(pcl_grasp_test::bottleMesh(), 2000, 2);
  auto moved_cloud = std::make_shared<pcl_grasp_test::XYZCloud>();
  pcl::transformPointCloud(*cloud, *moved_cloud,
                           Eigen::Affine3f(Eigen::Translation3f(1.f, 2.f, 0.5f)));
  auto pipeline = bareInCodePipeline();
  const auto result = pipeline.run(moved_cloud);
  ASSERT_TRUE(result.has_grasp);
  const Eigen::Vector3f p = result.grasp.position;
  EXPECT_NEAR(std::hypot(p.x() - 1.f, p.y() - 2.f), 0.f, 0.04f);
  EXPECT_GT(p.z(), 0.5f);
  EXPECT_LT(p.z(), 0.5f + 0.24f);
}

TEST(Pipeline, SensorOriginIsMappedIntoTheAlignedFrame)
{
  // bottle_side approaches from the sensor's side when the cloud has a sensor origin: the same
  // bottle seen from +X and from -X (input frame) is approached from opposite sides.
  auto pipeline = bareInCodePipeline();
  pcl_grasp::GraspPlan plan = pcl_grasp::GraspPlan::defaults();
  for (auto& entry : plan.strategies)
    entry.second = {"bottle_side"};
  pipeline.setGraspPlanner(std::make_shared<pcl_grasp::GraspPlanner>(plan));
  auto cloud = pcl_grasp_test::sampleMesh(pcl_grasp_test::bottleMesh(), 2000, 4);
  for (const float side : {1.f, -1.f}) {
    auto seen = std::make_shared<pcl_grasp_test::XYZCloud>(*cloud);
    const Eigen::Vector3f sensor(side * 0.8f, 0.3f, 0.3f);
    seen->sensor_origin_.head<3>() = sensor;
    const auto result = pipeline.run(seen);
    ASSERT_TRUE(result.has_grasp);
    const Eigen::Vector3f towards_object = result.grasp.position - sensor;
    EXPECT_GT(result.grasp.approach().dot(towards_object.normalized()), 0.5f) << "side " << side;
  }
}

namespace
{
/** A pipeline that grasps every class with bottle_side, for the tests of where it comes from. */
XYZPipeline
bottleSidePipeline()
{
  auto pipeline = bareInCodePipeline();
  pcl_grasp::GraspPlan plan = pcl_grasp::GraspPlan::defaults();
  for (auto& entry : plan.strategies)
    entry.second = {"bottle_side"};
  pipeline.setGraspPlanner(std::make_shared<pcl_grasp::GraspPlanner>(plan));
  return pipeline;
}

float
degreesBetween(const Eigen::Vector3f& a, const Eigen::Vector3f& b)
{
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.f, 1.f)) * 180.f /
         static_cast<float>(M_PI);
}
}  // namespace

TEST(Pipeline, SingleViewsFromEightAzimuthsInATiltedCameraFrameAreApproachedFromTheCamera)
{
  // The check: a bottle seen by a camera at 8 azimuths (35 degrees above the table,
  // 0.7 m away), each view given in a tilted frame (as a segment cut from a camera's frame
  // arrives) with its up direction and the camera position in that frame. bottle_side's approach,
  // projected on the table, must point from the camera towards the object within 60 degrees.
  const pcl_grasp::TriangleMesh bottle = pcl_grasp_test::bottleMesh();
  const Eigen::Affine3f table_to_input =
      Eigen::Translation3f(0.1f, -0.3f, 0.9f) *
      Eigen::AngleAxisf(2.1f, Eigen::Vector3f(0.3f, 1.f, -0.4f).normalized());
  auto pipeline = bottleSidePipeline();
  pcl_grasp::UprightAlignmentParameters alignment = pipeline.getAlignment();
  alignment.up = table_to_input.linear() * Eigen::Vector3f::UnitZ();
  pipeline.setAlignment(alignment);
  for (int k = 0; k < 8; ++k) {
    const float azimuth = static_cast<float>(k) * static_cast<float>(M_PI) / 4.f;
    SCOPED_TRACE("azimuth " + std::to_string(45 * k));
    pcl_grasp::VirtualScanner scanner;
    scanner.setInputMesh(std::make_shared<pcl_grasp::TriangleMesh>(bottle));
    pcl_grasp::VirtualScanner::Parameters parameters;
    pcl_grasp::VirtualScanner::lookAtSpherical(parameters, {0.f, 0.f, 0.1f}, azimuth, 0.61f, 0.7f);
    scanner.setParameters(parameters);
    pcl_grasp_test::XYZCloud view;
    scanner.scan(view);
    auto input = std::make_shared<pcl_grasp_test::XYZCloud>();
    pcl::transformPointCloud(view, *input, table_to_input);
    const Eigen::Vector3f camera = table_to_input * parameters.eye;
    input->sensor_origin_.head<3>() = camera;

    const PipelineResult result = pipeline.run(input);
    ASSERT_TRUE(result.has_grasp);
    ASSERT_TRUE(result.sensor_origin.has_value());
    EXPECT_TRUE(result.sensor_origin->isApprox(camera, 1e-6f));
    EXPECT_TRUE(result.up.isApprox(alignment.up.normalized(), 1e-6f));
    // Back in the table frame: the approach's horizontal part against camera -> object.
    const Eigen::Vector3f approach = table_to_input.linear().transpose() * result.grasp.approach();
    const Eigen::Vector3f position = table_to_input.inverse() * result.grasp.position;
    const Eigen::Vector3f from_camera = position - parameters.eye;
    EXPECT_LT(degreesBetween({approach.x(), approach.y(), 0.f},
                             {from_camera.x(), from_camera.y(), 0.f}),
              60.f);
  }
}

TEST(Pipeline, AnExplicitSensorOriginOverridesTheCloudsAndNulloptIgnoresIt)
{
  auto pipeline = bottleSidePipeline();
  auto cloud = std::make_shared<pcl_grasp_test::XYZCloud>(
      *pcl_grasp_test::sampleMesh(pcl_grasp_test::bottleMesh(), 2000, 4));
  cloud->sensor_origin_.head<3>() = Eigen::Vector3f(0.8f, 0.f, 0.3f);
  const Eigen::Vector3f given(-0.8f, 0.1f, 0.3f);
  const PipelineResult from_cloud = pipeline.run(cloud);
  const PipelineResult from_argument = pipeline.run(cloud, given);
  const PipelineResult unknown = pipeline.run(cloud, std::nullopt);
  ASSERT_TRUE(from_cloud.has_grasp && from_argument.has_grasp && unknown.has_grasp);
  EXPECT_TRUE(from_cloud.sensor_origin->isApprox(Eigen::Vector3f(0.8f, 0.f, 0.3f)));
  EXPECT_TRUE(from_argument.sensor_origin->isApprox(given));
  EXPECT_FALSE(unknown.sensor_origin.has_value());
  EXPECT_LT(from_cloud.grasp.approach().x(), -0.9f);  // from +X towards the object
  EXPECT_GT(from_argument.grasp.approach().x(), 0.9f);
  // A zero sensor_origin_ (PCL's default) means unknown.
  cloud->sensor_origin_.setZero();
  EXPECT_FALSE(pipeline.run(cloud).sensor_origin.has_value());
  EXPECT_THROW(pipeline.run(cloud, Eigen::Vector3f(0.f, std::nanf(""), 1.f)),
               pcl_grasp::InputError);
}

TEST(Pipeline, ASensorOriginInsideTheObjectIsNotUsedAndSaysWhy)
{
  auto pipeline = bottleSidePipeline();
  const auto cloud = pcl_grasp_test::sampleMesh(pcl_grasp_test::bottleMesh(), 2000, 4);
  const PipelineResult result = pipeline.run(cloud, Eigen::Vector3f(0.f, 0.f, 0.1f));
  ASSERT_TRUE(result.has_grasp);
  EXPECT_FALSE(result.sensor_origin.has_value());
  ASSERT_FALSE(result.warnings.empty());
  EXPECT_NE(result.warnings.front().find("the sensor origin lies inside the object's bounding box"),
            std::string::npos);
  const PipelineResult without = pipeline.run(cloud, std::nullopt);
  EXPECT_TRUE(result.grasp.position.isApprox(without.grasp.position, 0.f));
}
