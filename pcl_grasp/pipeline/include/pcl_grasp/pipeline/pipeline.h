#pragma once

#include <pcl_grasp/classifiers/model_bundle.h>
#include <pcl_grasp/classifiers/one_vs_rest_svm.h>
#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/filters/filter_stage.h>
#include <pcl_grasp/filters/upright_alignment.h>
#include <pcl_grasp/grasping/grasp_planner.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/pipeline/pipeline_result.h>

#include <pcl/point_cloud.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** The whole chain for one object cloud: filter stages -> UprightAlignment -> signature ->
 * one-vs-rest classifier -> grasp planner, with the grasp mapped back to the input frame.
 *
 * The input is one segmented object in a frame whose up direction is the configuration's
 * alignment.up (+Z by default). The camera position, when known, is given to the grasp estimators
 * (mapped into the aligned frame): a single view shows only the camera's side of the object, and
 * the strategies approach from that side. run(cloud) takes it from the cloud's sensor_origin_
 * (where a PCD file's VIEWPOINT is loaded to) unless that is (0, 0, 0), PCL's default for "not
 * set"; run(cloud, sensor_origin) is told it explicitly.
 *
 * \code
 * auto pipeline = pcl_grasp::Pipeline<pcl::PointXYZ>(pcl_grasp::loadPipelineConfig(path));
 * const pcl_grasp::PipelineResult result = pipeline.run(cloud);
 * std::cout << result.label << " " << result.grasp.position.transpose() << "\n";
 * \endcode
 *
 * Not thread-safe (the stages and estimators keep state): one Pipeline per thread. */
template <typename PointT>
class Pipeline
{
public:
  using Ptr = std::shared_ptr<Pipeline<PointT>>;
  using ConstPtr = std::shared_ptr<const Pipeline<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using Stage = FilterStage<PointT>;

  /** No filters, the default alignment and grasp plan, no signature and no classifier (run needs
   * both). */
  Pipeline();

  /** Builds the stages by name, the signature and the grasp planner, and loads the bundle from
   * config.model_folder (if not empty). Throws ConfigError "<source>: <key>: ..." for an unknown
   * or invalid stage, signature or strategy; ModelError for a bundle that cannot be read or was
   * trained on another signature. */
  explicit Pipeline(const PipelineConfig& config);

  /** Appended after the existing filters. Throws ParameterError for a null stage. */
  void
  addFilter(const typename Stage::Ptr& stage);
  const std::vector<typename Stage::Ptr>&
  getFilters() const
  {
    return filters_;
  }

  /** Throws ParameterError for a zero or non-finite up. */
  void
  setAlignment(const UprightAlignmentParameters& parameters);
  const UprightAlignmentParameters&
  getAlignment() const
  {
    return alignment_;
  }

  /** Throws ModelError if a classifier is set that was trained on another signature. */
  void
  setSignature(const SignatureEstimator::Ptr& signature);
  const SignatureEstimator::Ptr&
  getSignature() const
  {
    return signature_;
  }

  /** A loaded bundle; checkSignature against the signature (now, or when one is set later):
   * ModelError if it was trained on another. */
  void
  setClassifier(ModelBundle bundle);
  /** A bare classifier: only its feature count is checked against the signature (ModelError).
   * Throws ModelError for a null or untrained one. */
  void
  setClassifier(const OneVsRestSvm::ConstPtr& svm);
  const OneVsRestSvm::ConstPtr&
  getClassifier() const
  {
    return svm_;
  }

  /** Replaces the classifier's own rejection_margin (nullopt: use the classifier's). Throws
   * ParameterError for NaN or +inf. */
  void
  setRejectionMargin(const std::optional<double>& rejection_margin);

  /** Most points run() accepts in one cloud (default 10 000 000; InputError beyond it).
   * Throws ParameterError for 0. */
  void
  setMaxInputPoints(std::size_t max_input_points);
  std::size_t
  getMaxInputPoints() const
  {
    return max_input_points_;
  }

  /** Throws ParameterError for a null planner. */
  void
  setGraspPlanner(const std::shared_ptr<GraspPlanner>& planner);
  const std::shared_ptr<GraspPlanner>&
  getGraspPlanner() const
  {
    return planner_;
  }

  /** The scene the following runs' grasps must fit (GraspPlanner with a GraspScene): its
   * to_scene maps the frame of the cloud given to run() to the check's frame, and ignore_owner
   * names the object's own points. nullopt (the default): no scene. Throws ParameterError for a
   * scene without a check. */
  void
  setGraspScene(const std::optional<GraspScene>& scene);
  const std::optional<GraspScene>&
  getGraspScene() const
  {
    return grasp_scene_;
  }

  /** Farthest a point (or the sensor origin) may lie from the origin, metres. The input is one
   * object in metres; coordinates far beyond this (a cloud in the wrong units, or garbage) would
   * overflow the float squares and cubes of the alignment and the estimators. */
  static constexpr float kMaxCoordinateM = 1e5f;

  /** Classifies the object and plans its grasp (see PipelineResult), with the cloud's
   * sensor_origin_ as the camera position unless it is (0, 0, 0) or not finite (then unknown).
   * Throws InputError for a null or empty cloud, one over getMaxInputPoints() points, a finite
   * point or sensor origin with a coordinate beyond +-kMaxCoordinateM, a cloud a stage cannot
   * process or that no points survive; ModelError if no signature or classifier is set or they do
   * not match. A grasp that no strategy can give is not an error: has_grasp is false and warnings
   * say why. */
  PipelineResult
  run(const typename PointCloud::ConstPtr& cloud);

  /** The same with the camera position given, in the input cloud's frame (metres); nullopt: not
   * known (the cloud's sensor_origin_ is ignored). A sensor origin inside the object's bounding
   * box cannot be a camera that saw it: it is not used, and a warning says so. Throws InputError
   * for a non-finite one, and as run(cloud). */
  PipelineResult
  run(const typename PointCloud::ConstPtr& cloud,
      const std::optional<Eigen::Vector3f>& sensor_origin);

  static const char*
  getClassName()
  {
    return "Pipeline";
  }

private:
  void
  checkClassifierMatchesSignature() const;

  std::vector<typename Stage::Ptr> filters_;
  UprightAlignmentParameters alignment_ = PipelineConfig::defaultAlignment();
  // Kept between runs for their buffers (run() is not reentrant anyway).
  UprightAlignment<PointT> aligner_;
  std::vector<typename PointCloud::Ptr> stage_outputs_;
  SignatureEstimator::Ptr signature_;
  OneVsRestSvm::ConstPtr svm_;
  /** Set when the classifier came from a bundle: what checkSignature compares. */
  std::optional<ModelBundle> bundle_info_;
  std::optional<double> rejection_margin_;
  std::size_t max_input_points_ = PipelineConfig().max_input_points;
  std::shared_ptr<GraspPlanner> planner_;
  std::optional<GraspScene> grasp_scene_;
};

}  // namespace pcl_grasp
