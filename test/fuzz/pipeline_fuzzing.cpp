#include "pipeline_fuzzing.h"

#include "fuzz_support.h"

#include <pcl_grasp/classifiers/prediction.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <Eigen/LU>

#include <cmath>
#include <memory>

namespace pcl_grasp
{
namespace fuzz
{
namespace
{
struct ShippedModel
{
  OneVsRestSvm::ConstPtr svm;
  std::string signature_configuration;
};

const ShippedModel&
shippedModel()
{
  static const ShippedModel model = [] {
    ModelBundle bundle = loadBundle(shippedModelFolder());
    return ShippedModel{std::make_shared<OneVsRestSvm>(std::move(bundle.svm)),
                        bundle.signature_configuration};
  }();
  return model;
}
}  // namespace

OneVsRestSvm::ConstPtr
shippedClassifier()
{
  return shippedModel().svm;
}

const std::string&
shippedSignatureConfiguration()
{
  return shippedModel().signature_configuration;
}

const PipelineConfig&
shippedConfig()
{
  static const PipelineConfig config = loadPipelineConfig(shippedModelFolder() + "/pipeline.yaml");
  return config;
}

pcl::PointCloud<pcl::PointXYZ>::ConstPtr
mugCloud()
{
  static const pcl::PointCloud<pcl::PointXYZ>::ConstPtr cloud = [] {
    MeshSampler sampler;
    sampler.setInputMesh(std::make_shared<TriangleMesh>(synthetic::makeObject("mug", 24)));
    sampler.setParameters({1500, 1});
    auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    sampler.sample(*out);
    return out;
  }();
  return cloud;
}

void
checkPipelineResult(const PipelineResult& result, std::size_t input_points, double max_opening,
                    const char* target)
{
  bool known = result.rejected && result.label == kUnknownLabel;
  for (const auto& name : result.classes)
    known = known || (!result.rejected && name == result.label);
  check(known, target, "label '" + result.label + "' is neither a class nor a rejection");
  check(result.margins.size() == result.classes.size(), target, "not one margin per class");
  for (double margin : result.margins)
    check(std::isfinite(margin), target, "a non-finite margin");
  for (const auto& timing : result.timings_ms)
    check(std::isfinite(timing.second) && timing.second >= 0.0, target,
          "stage time of " + timing.first + " is not a finite duration");
  check(result.input_points == input_points, target, "input_points differs from the input");
  check(result.filtered_points > 0 && result.filtered_points <= input_points, target,
        "filtered_points is 0 or more than the input");
  check(result.aligned_cloud && result.aligned_cloud->size() == result.filtered_points, target,
        "aligned_cloud does not hold the filtered points");
  check(result.input_to_aligned.matrix().allFinite(), target, "non-finite input_to_aligned");
  if (!result.has_grasp)
    return;
  const Grasp& grasp = result.grasp;
  const std::string who = " (strategy " + grasp.strategy + ", class " + result.label + ")";
  check(isFinite(grasp.position), target, "non-finite grasp position" + who);
  check(grasp.frame.allFinite(), target, "non-finite grasp frame" + who);
  const double orthonormality =
      (grasp.frame.transpose() * grasp.frame - Eigen::Matrix3f::Identity()).cwiseAbs().maxCoeff();
  check(orthonormality < 1e-3, target,
        "grasp frame is not orthonormal (error " + std::to_string(orthonormality) + ")" + who);
  check(grasp.frame.determinant() > 0.f, target, "grasp frame is left-handed" + who);
  check(std::isfinite(grasp.width) && grasp.width >= 0.f, target, "grasp width " + std::to_string(grasp.width) + " not finite >= 0" + who);
  if (grasp.feasible)
    check(grasp.width <= max_opening + 1e-6, target,
          "a feasible grasp wider than the gripper opens: " + std::to_string(grasp.width) + who);
  check(std::isfinite(grasp.score) && grasp.score >= 0.f && grasp.score <= 1.f, target,
        "grasp score " + std::to_string(grasp.score) + " outside [0, 1]" + who);
}

}  // namespace fuzz
}  // namespace pcl_grasp
