#pragma once

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/pipeline/filter_stage_registry.h>
#include <pcl_grasp/pipeline/pipeline.h>

#include <pcl/common/io.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

namespace pcl_grasp
{
namespace pipeline_detail
{
using Clock = std::chrono::steady_clock;

inline double
millisecondsSince(const Clock::time_point& start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/** Whether p lies within the axis-aligned bounding box of the cloud's points. */
inline bool
insideBoundingBox(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Vector3f& p)
{
  if (cloud.empty())
    return false;
  Eigen::Vector3f lo = cloud[0].getVector3fMap(), hi = lo;
  for (const auto& point : cloud) {
    lo = lo.cwiseMin(point.getVector3fMap());
    hi = hi.cwiseMax(point.getVector3fMap());
  }
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

/** "<source>: <key>: <message>", without repeating the source if the message has it. */
std::string
configMessage(const std::string& source, const std::string& key, const std::string& message);
}  // namespace pipeline_detail

template <typename PointT>
Pipeline<PointT>::Pipeline() : planner_(std::make_shared<GraspPlanner>())
{}

template <typename PointT>
Pipeline<PointT>::Pipeline(const PipelineConfig& config)
{
  using pipeline_detail::configMessage;
  for (const auto& stage : makeFilterStages<PointT>(config.filters, config.source))
    addFilter(stage);
  try {
    setAlignment(config.alignment);
  }
  catch (const ParameterError& e) {
    throw ConfigError(configMessage(config.source, "alignment", e.what()));
  }
  try {
    signature_ = makeSignatureEstimator(config.signature);
  }
  catch (const ParameterError& e) {
    throw ConfigError(configMessage(config.source, "signature", e.what()));
  }
  try {
    planner_ = std::make_shared<GraspPlanner>(config.grasp_plan);
  }
  catch (const ParameterError& e) {
    throw ConfigError(configMessage(config.source, "grasp", e.what()));
  }
  if (!config.model_folder.empty())
    setClassifier(loadBundle(config.model_folder));
  try {
    setRejectionMargin(config.rejection_margin);
  }
  catch (const ParameterError& e) {
    throw ConfigError(configMessage(config.source, "rejection_margin", e.what()));
  }
  try {
    setMaxInputPoints(config.max_input_points);
  }
  catch (const ParameterError& e) {
    throw ConfigError(configMessage(config.source, "max_input_points", e.what()));
  }
}

template <typename PointT>
void
Pipeline<PointT>::addFilter(const typename Stage::Ptr& stage)
{
  if (!stage)
    throw ParameterError(std::string(getClassName()) + ": addFilter: null stage");
  filters_.push_back(stage);
}

template <typename PointT>
void
Pipeline<PointT>::setAlignment(const UprightAlignmentParameters& parameters)
{
  UprightAlignment<PointT> check;
  check.setParameters(parameters);
  alignment_ = parameters;
}

template <typename PointT>
void
Pipeline<PointT>::setSignature(const SignatureEstimator::Ptr& signature)
{
  if (!signature)
    throw ParameterError(std::string(getClassName()) + ": setSignature: null signature");
  const auto previous = signature_;
  signature_ = signature;
  try {
    checkClassifierMatchesSignature();
  }
  catch (...) {
    signature_ = previous;
    throw;
  }
}

template <typename PointT>
void
Pipeline<PointT>::setClassifier(ModelBundle bundle)
{
  if (!bundle.svm.isTrained())
    throw ModelError(std::string(getClassName()) + ": model bundle " + bundle.folder +
                     " holds no trained classifier");
  if (signature_)
    checkSignature(bundle, *signature_);
  auto svm = std::make_shared<OneVsRestSvm>(std::move(bundle.svm));
  if (signature_ && svm->numFeatures() != signature_->size())
    throw ModelError("model bundle " + bundle.folder + " expects " +
                     std::to_string(svm->numFeatures()) + " features but signature '" +
                     signature_->name() + "' computes " + std::to_string(signature_->size()));
  svm_ = svm;
  bundle_info_.emplace();
  bundle_info_->folder = bundle.folder;
  bundle_info_->signature_configuration = bundle.signature_configuration;
  bundle_info_->signature_size = bundle.signature_size;
  bundle_info_->metadata = bundle.metadata;
}

template <typename PointT>
void
Pipeline<PointT>::setClassifier(const OneVsRestSvm::ConstPtr& svm)
{
  if (!svm || !svm->isTrained())
    throw ModelError(std::string(getClassName()) + ": setClassifier: null or untrained classifier");
  if (signature_ && svm->numFeatures() != signature_->size())
    throw ModelError(std::string(getClassName()) + ": the classifier expects " +
                     std::to_string(svm->numFeatures()) + " features but signature '" +
                     signature_->name() + "' computes " + std::to_string(signature_->size()));
  svm_ = svm;
  bundle_info_.reset();
}

template <typename PointT>
void
Pipeline<PointT>::setRejectionMargin(const std::optional<double>& rejection_margin)
{
  if (rejection_margin && (std::isnan(*rejection_margin) ||
                           *rejection_margin == std::numeric_limits<double>::infinity()))
    throw ParameterError(std::string(getClassName()) +
                         ": rejection_margin must be finite or -inf");
  rejection_margin_ = rejection_margin;
}

template <typename PointT>
void
Pipeline<PointT>::setMaxInputPoints(std::size_t max_input_points)
{
  if (max_input_points == 0)
    throw ParameterError(std::string(getClassName()) + ": max_input_points must be >= 1");
  max_input_points_ = max_input_points;
}

template <typename PointT>
void
Pipeline<PointT>::setGraspScene(const std::optional<GraspScene>& scene)
{
  if (scene && !scene->check)
    throw ParameterError(std::string(getClassName()) + ": setGraspScene: a scene without a check");
  grasp_scene_ = scene;
}

template <typename PointT>
void
Pipeline<PointT>::setGraspPlanner(const std::shared_ptr<GraspPlanner>& planner)
{
  if (!planner)
    throw ParameterError(std::string(getClassName()) + ": setGraspPlanner: null planner");
  planner_ = planner;
}

template <typename PointT>
void
Pipeline<PointT>::checkClassifierMatchesSignature() const
{
  if (!signature_ || !svm_)
    return;
  if (bundle_info_)
    checkSignature(*bundle_info_, *signature_);
  if (svm_->numFeatures() != signature_->size())
    throw ModelError(std::string(getClassName()) + ": the classifier expects " +
                     std::to_string(svm_->numFeatures()) + " features but signature '" +
                     signature_->name() + "' computes " + std::to_string(signature_->size()));
}

template <typename PointT>
PipelineResult
Pipeline<PointT>::run(const typename PointCloud::ConstPtr& cloud)
{
  std::optional<Eigen::Vector3f> sensor_origin;
  if (cloud) {
    const Eigen::Vector3f origin = cloud->sensor_origin_.template head<3>();
    if (origin.allFinite() && !origin.isZero(0.f))
      sensor_origin = origin;
  }
  return run(cloud, sensor_origin);
}

template <typename PointT>
PipelineResult
Pipeline<PointT>::run(const typename PointCloud::ConstPtr& cloud,
                      const std::optional<Eigen::Vector3f>& sensor_origin)
{
  using pipeline_detail::Clock;
  using pipeline_detail::millisecondsSince;
  const std::string who = getClassName();
  if (!cloud)
    throw InputError(who + ": no input cloud");
  if (cloud->empty())
    throw InputError(who + ": the input cloud is empty");
  if (cloud->size() > max_input_points_)
    throw InputError(who + "::run: the input cloud has " + std::to_string(cloud->size()) +
                     " points, over max_input_points = " + std::to_string(max_input_points_));
  // Found by fuzz_pipeline: points at 1e38 m made bottle_side's width infinite.
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const Eigen::Vector3f p = (*cloud)[i].getVector3fMap();
    if (p.allFinite() && p.cwiseAbs().maxCoeff() > kMaxCoordinateM)
      throw InputError(who + "::run: point " + std::to_string(i) + " lies beyond " +
                       std::to_string(static_cast<int>(kMaxCoordinateM)) +
                       " m of the origin (is the cloud in metres?)");
  }
  if (sensor_origin && !sensor_origin->allFinite())
    throw InputError(who + "::run: the sensor origin is not finite");
  if (sensor_origin && sensor_origin->cwiseAbs().maxCoeff() > kMaxCoordinateM)
    throw InputError(who + "::run: the sensor origin lies beyond " +
                     std::to_string(static_cast<int>(kMaxCoordinateM)) + " m of the origin");
  if (!signature_)
    throw ModelError(who + ": no signature set (setSignature or a configuration)");
  if (!svm_)
    throw ModelError(who + ": no classifier set (setClassifier or a configuration's model)");
  checkClassifierMatchesSignature();

  PipelineResult result;
  result.input_points = cloud->size();
  const auto run_start = Clock::now();

  // Stages may move points (a user's alignment stage); input_to_current follows them so that the
  // grasp can be mapped back to the frame the caller gave.
  Eigen::Affine3f input_to_current = Eigen::Affine3f::Identity();
  typename PointCloud::ConstPtr current = cloud;
  stage_outputs_.resize(filters_.size());
  for (std::size_t i = 0; i < filters_.size(); ++i) {
    const auto& stage = filters_[i];
    const auto start = Clock::now();
    // The last run's cloud, unless someone still holds it: a stream of clouds then refills the
    // same memory instead of faulting in fresh pages for every stage of every run.
    typename PointCloud::Ptr& output = stage_outputs_[i];
    if (!output || output.use_count() > 1)
      output = std::make_shared<PointCloud>();
    stage->apply(current, *output);
    input_to_current = stage->transform() * input_to_current;
    result.timings_ms.emplace_back(stage->name(), millisecondsSince(start));
    if (output->empty())
      throw InputError(who + ": no points left after filter stage '" + stage->name() + "' (" +
                       std::to_string(current->size()) + " points in)");
    current = output;
  }

  auto start = Clock::now();
  UprightAlignment<PointT>& alignment = aligner_;
  alignment.setParameters(alignment_);
  alignment.setInputCloud(current);
  auto aligned_xyz = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  if constexpr (std::is_same_v<PointT, pcl::PointXYZ>) {
    alignment.filter(*aligned_xyz);
  }
  else {
    PointCloud aligned;
    alignment.filter(aligned);
    pcl::copyPointCloud(aligned, *aligned_xyz);
  }
  // Not kept alive until the next run.
  alignment.setInputCloud(typename PointCloud::ConstPtr());
  const Eigen::Affine3f input_to_aligned = alignment.getTransform() * input_to_current;
  // The alignment leaves out non-finite points that no filter removed.
  result.filtered_points = aligned_xyz->size();
  result.up = (input_to_current.linear().inverse() * alignment_.up).normalized();
  std::optional<Eigen::Vector3f> aligned_origin;
  if (sensor_origin) {
    aligned_origin = input_to_aligned * *sensor_origin;
    if (pipeline_detail::insideBoundingBox(*aligned_xyz, *aligned_origin)) {
      result.warnings.push_back(
          "the sensor origin lies inside the object's bounding box, where no camera that saw it "
          "can be; planned as if the camera position were unknown");
      aligned_origin.reset();
    }
    else
      result.sensor_origin = sensor_origin;
  }
  aligned_xyz->sensor_origin_.setZero();
  if (aligned_origin)
    aligned_xyz->sensor_origin_.template head<3>() = *aligned_origin;
  aligned_xyz->sensor_orientation_ = Eigen::Quaternionf::Identity();
  result.input_to_aligned = input_to_aligned;
  result.aligned_cloud = aligned_xyz;
  result.timings_ms.emplace_back("alignment", millisecondsSince(start));

  start = Clock::now();
  const std::vector<float> row = signature_->compute(*aligned_xyz);
  result.timings_ms.emplace_back("signature", millisecondsSince(start));

  start = Clock::now();
  Prediction prediction = svm_->predict(row);
  if (rejection_margin_) {
    const Prediction decided = decideClass(prediction.margins, svm_->classes(), *rejection_margin_);
    prediction.label = decided.label;
    prediction.rejected = decided.rejected;
  }
  result.label = prediction.label;
  result.classes = svm_->classes();
  result.margins = prediction.margins;
  result.probabilities = prediction.probabilities;
  result.rejected = prediction.rejected;
  result.timings_ms.emplace_back("classifier", millisecondsSince(start));

  start = Clock::now();
  try {
    GraspScene scene;
    if (grasp_scene_) {
      // The caller's scene is in the input frame's terms; the planner works in the aligned one.
      scene = *grasp_scene_;
      const Eigen::Affine3f aligned_to_input = input_to_aligned.inverse(Eigen::Isometry);
      scene.to_scene = grasp_scene_->to_scene * Eigen::Isometry3f(aligned_to_input.matrix());
    }
    const Grasp aligned_grasp = planner_->plan(aligned_xyz, result.label, aligned_origin, scene);
    result.grasp = aligned_grasp.transformed(input_to_aligned.inverse(Eigen::Isometry));
    result.has_grasp = true;
    result.warnings.insert(result.warnings.end(), aligned_grasp.warnings.begin(),
                           aligned_grasp.warnings.end());
  }
  catch (const InputError& e) {
    result.grasp = Grasp();
    result.grasp.object_class = result.label;
    result.grasp.feasible = false;
    result.has_grasp = false;
    result.warnings.push_back(std::string("grasp: no strategy gave a grasp: ") + e.what());
  }
  result.timings_ms.emplace_back("grasp", millisecondsSince(start));
  result.timings_ms.emplace_back("total", millisecondsSince(run_start));
  return result;
}

}  // namespace pcl_grasp
