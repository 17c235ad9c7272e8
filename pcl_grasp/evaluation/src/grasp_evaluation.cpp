#include <pcl_grasp/classifiers/dataset_split.h>
#include <pcl_grasp/classifiers/one_vs_rest_svm.h>
#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/evaluation/grasp_evaluation.h>
#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/grasping/bottle_grasp.h>
#include <pcl_grasp/pipeline/file_classification.h>

#include <pcl/io/pcd_io.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <tuple>
#include <utility>

namespace pcl_grasp
{
namespace
{
const std::vector<std::string> kClasses = {"bottle", "plate", "mug"};
constexpr const char* kOther = "other";
constexpr double kPi = 3.14159265358979323846;

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** The views of one object, kept between the cv training and the evaluation. */
struct ObjectData
{
  TriangleMesh mesh;
  std::vector<Cloud> full, partial;
  ViewReport full_report, partial_report;
};

ObjectData
makeObjectData(const ManifestEntry& entry, const ViewProtocolParameters& views,
               std::size_t partial_views)
{
  ObjectData data;
  data.mesh = loadUprightMesh(entry);
  ViewProtocolParameters parameters = views;
  parameters.partial_views = partial_views;
  data.full =
      makeViews(data.mesh, ViewProtocol::full, parameters, objectSeed(entry), &data.full_report);
  data.partial = makeViews(data.mesh, ViewProtocol::partial, parameters, objectSeed(entry),
                           &data.partial_report);
  return data;
}

/** The first n views of a list (makeViews draws its views in order, so the first n of a longer
 * run are the views of a run of n). */
std::vector<Cloud>
firstViews(const std::vector<Cloud>& views, std::size_t n)
{
  return std::vector<Cloud>(views.begin(), views.begin() + std::min(n, views.size()));
}
}  // namespace

const char*
toString(GraspClassSource source)
{
  switch (source) {
  case GraspClassSource::model:
    return "model";
  case GraspClassSource::cv:
    return "cv";
  case GraspClassSource::truth:
    return "truth";
  }
  return "?";
}

GraspClassSource
parseGraspClassSource(const std::string& name)
{
  for (const auto source : {GraspClassSource::model, GraspClassSource::cv, GraspClassSource::truth})
    if (name == toString(source))
      return source;
  throw ParameterError("classes '" + name + "' is unknown (valid: model, cv, truth)");
}

const char*
toString(GraspKind kind)
{
  switch (kind) {
  case GraspKind::classified:
    return "classified";
  case GraspKind::truth:
    return "truth";
  case GraspKind::baseline_centroid:
    return "baseline_centroid";
  }
  return "?";
}

void
GraspEvaluationParameters::validate() const
{
  validateViewProtocolParameters(views);
  if (folds < 2 || folds > 100)
    throw ParameterError("GraspEvaluationParameters: folds (" + std::to_string(folds) +
                         ") must lie in [2, 100]");
  if (training_partial_views > 1000)
    throw ParameterError("GraspEvaluationParameters: training_partial_views (" +
                         std::to_string(training_partial_views) + ") must lie in [0, 1000]");
  if (training_svm)
    training_svm->validate();
  if (!(width_slab_fraction >= 0.f && width_slab_fraction <= 0.5f))
    throw ParameterError("GraspEvaluationParameters: width_slab_fraction must lie in [0, 0.5]");
  if (!classified_results.empty() &&
      (through_files_folder.empty() || classes != GraspClassSource::model))
    throw ParameterError("GraspEvaluationParameters: classified_results needs through_files_folder "
                         "(the files the app classified) and classes = model (the app's classes "
                         "are the configuration's bundle's)");
}

double
narrowestHorizontalWidth(const TriangleMesh& mesh, float z_centre, float half_height)
{
  std::vector<Eigen::Vector2f> section;
  const float planes[] = {z_centre - half_height, z_centre, z_centre + half_height};
  for (const auto& triangle : mesh.triangles) {
    const Eigen::Vector3f corners[] = {mesh.vertices[triangle[0]], mesh.vertices[triangle[1]],
                                       mesh.vertices[triangle[2]]};
    for (const float z : planes)
      for (int e = 0; e < 3; ++e) {
        const Eigen::Vector3f& a = corners[e];
        const Eigen::Vector3f& b = corners[(e + 1) % 3];
        if (a.z() == z)
          section.push_back(a.head<2>());
        else if ((a.z() - z) * (b.z() - z) < 0.f) {
          const float t = (z - a.z()) / (b.z() - a.z());
          section.push_back((a + t * (b - a)).head<2>());
        }
      }
  }
  if (section.empty())
    return 0.0;
  double narrowest = std::numeric_limits<double>::infinity();
  for (int degree = 0; degree < 180; ++degree) {
    const double angle = degree * kPi / 180.0;
    const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : section) {
      const double t = p.cast<double>().dot(direction);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    narrowest = std::min(narrowest, hi - lo);
  }
  return narrowest;
}

GraspEvaluator::GraspEvaluator(const GripperModel& gripper,
                               const GraspQuality::Parameters& quality)
  : gripper_(gripper), quality_(quality),
    baseline_(std::make_shared<BottleGrasp>(BottleGrasp::paperParameters()))
{
  quality_.setGripper(gripper);
}

void
GraspEvaluator::setObject(const TriangleMesh& upright_mesh, const std::string& name,
                          const std::string& label, float width_slab_fraction)
{
  if (upright_mesh.empty())
    throw InputError(std::string(getClassName()) + ": " + name + ": the mesh has no triangles");
  quality_.setMesh(upright_mesh);
  object_ = GraspEvaluationObject();
  object_.name = name;
  object_.label = label;
  Eigen::Vector3f min_pt, max_pt;
  upright_mesh.getBounds(min_pt, max_pt);
  const float height = max_pt.z() - min_pt.z();
  const Eigen::Vector3f centre = quality_.getCentreOfMass();
  object_.side_width_m =
      narrowestHorizontalWidth(upright_mesh, centre.z(), width_slab_fraction * height);
  // Plates are grasped at the rim and mugs at the handle: only a side grasp across the body can be
  // too wide for the gripper.
  object_.too_large =
      (label == "bottle" || label == kOther) && object_.side_width_m > gripper_.max_opening;
}

GraspRecord
GraspEvaluator::check(const GraspRecord& base, const Grasp& grasp_in_mesh, bool has_grasp) const
{
  GraspRecord record = base;
  record.has_grasp = has_grasp;
  if (!has_grasp) {
    record.reason = "no_grasp";
    return record;
  }
  record.grasp = grasp_in_mesh;
  record.strategy = grasp_in_mesh.strategy;
  record.feasible = grasp_in_mesh.feasible;
  record.warnings.insert(record.warnings.end(), grasp_in_mesh.warnings.begin(),
                         grasp_in_mesh.warnings.end());
  try {
    record.verdict = quality_.evaluate(grasp_in_mesh);
  }
  catch (const InputError& error) {
    record.reason = "checker_error";
    record.warnings.push_back(error.what());
    return record;
  }
  const auto failed = record.verdict.failedChecks();
  record.success = record.verdict.success && record.feasible;
  if (!failed.empty())
    record.reason = failed.front();
  else if (!record.feasible)
    record.reason = "planner_infeasible";
  return record;
}

void
GraspEvaluator::setViewPath(const std::string& through_files_folder, bool ignore_sensor_origin)
{
  through_files_folder_ = through_files_folder;
  ignore_sensor_origin_ = ignore_sensor_origin;
}

void
GraspEvaluator::setClassifiedResults(std::map<std::string, ClassifyLine> lines_by_file_name)
{
  app_lines_ = std::move(lines_by_file_name);
}

PipelineResult
GraspEvaluator::runView(const Cloud& view, const std::string& file_name,
                        Pipeline<pcl::PointXYZ>& pipeline) const
{
  SensorOriginPolicy policy;
  policy.ignore_file = ignore_sensor_origin_;
  if (through_files_folder_.empty()) {
    const auto cloud = std::make_shared<Cloud>(view);
    return pipeline.run(cloud,
                        chooseSensorOrigin(policy, view.sensor_origin_.head<3>(), 1.0).origin);
  }
  const std::string path = (std::filesystem::path(through_files_folder_) / file_name).string();
  try {
    if (pcl::io::savePCDFileBinary(path, view) != 0)
      throw InputError(path + ": cannot write the view");
  }
  catch (const pcl::PCLException& error) {
    throw InputError(path + ": cannot write the view: " + error.what());
  }
  return classifyFile(pipeline, path, io::LoadOptions{}, policy).result;
}

GraspRecord
GraspEvaluator::checkAppLine(const GraspRecord& base, const std::string& file_name,
                             const PipelineResult& in_process, const Eigen::Affine3f& view_to_mesh)
{
  GraspRecord record = base;
  record.kind = GraspKind::classified;
  const auto found = app_lines_.find(file_name);
  if (found == app_lines_.end()) {
    record.reason = "pipeline_error";
    record.warnings.push_back("the classified results have no line for " + file_name);
    return record;
  }
  ++app_views_;
  const ClassifyLine& line = found->second;
  if (!line.error.empty()) {
    record.reason = "pipeline_error";
    record.warnings.push_back(line.error);
    return record;
  }
  const ClassifyRecord& app = line.record;
  record.predicted_class = app.label;
  record.planned_class = app.label;
  const bool same_grasp =
      app.has_grasp == in_process.has_grasp &&
      (!app.has_grasp || (app.grasp.position.isApprox(in_process.grasp.position, 1e-4f) &&
                          app.grasp.frame.isApprox(in_process.grasp.frame, 1e-4f)));
  if (app.label == in_process.label && same_grasp)
    ++app_views_agreeing_;
  if (!app.has_grasp)
    record.warnings = app.warnings;
  return check(record, app.grasp.transformed(view_to_mesh), app.has_grasp);
}

void
GraspEvaluator::evaluateView(const Cloud& view, const ViewPose& pose, ViewProtocol view_kind,
                             std::size_t view_index, Pipeline<pcl::PointXYZ>& pipeline,
                             bool classify_with_truth, std::vector<GraspRecord>& records)
{
  if (object_.name.empty())
    throw InputError(std::string(getClassName()) + ": evaluateView before setObject");
  const std::string& label = object_.label;
  const bool other = label == kOther;
  GraspRecord base;
  base.object = object_.name;
  base.true_class = label;
  base.view = view_kind;
  base.view_index = view_index;
  base.too_large = object_.too_large;

  const Eigen::Affine3f view_to_mesh = pose.mesh_to_view.inverse(Eigen::Isometry);
  std::string file_name = object_.name;
  for (auto& c : file_name)
    if (c == '/' || c == '\\' || c == ' ')
      c = '_';
  file_name += "_" + std::string(toString(view_kind)) + std::to_string(view_index) + ".pcd";
  PipelineResult result;
  try {
    result = runView(view, file_name, pipeline);
  }
  catch (const InputError& error) {
    // Counted against the class the object has: the view never reached a classifier.
    for (const auto kind :
         {GraspKind::classified, GraspKind::truth, GraspKind::baseline_centroid}) {
      if (kind == GraspKind::truth && other)
        continue;
      GraspRecord record = base;
      record.kind = kind;
      record.planned_class = label;
      record.reason = "pipeline_error";
      record.warnings.push_back(error.what());
      records.push_back(record);
    }
    return;
  }
  base.predicted_class = classify_with_truth ? label : result.label;
  const Eigen::Affine3f aligned_to_mesh =
      view_to_mesh * result.input_to_aligned.inverse(Eigen::Isometry);
  std::optional<Eigen::Vector3f> sensor_origin;
  if (result.aligned_cloud) {
    const Eigen::Vector3f origin = result.aligned_cloud->sensor_origin_.head<3>();
    if (!origin.isZero(0.f))
      sensor_origin = origin;
  }
  GraspPlanner& planner = *pipeline.getGraspPlanner();
  auto plan_for = [&](const std::string& object_class, GraspKind kind) {
    GraspRecord record = base;
    record.kind = kind;
    record.planned_class = object_class;
    try {
      const Grasp grasp = planner.plan(result.aligned_cloud, object_class, sensor_origin);
      return check(record, grasp.transformed(aligned_to_mesh), true);
    }
    catch (const InputError& error) {
      record.warnings.push_back(error.what());
      return check(record, Grasp(), false);
    }
  };

  GraspRecord classified;
  if (!app_lines_.empty()) {
    classified = checkAppLine(base, file_name, result, view_to_mesh);
    base.predicted_class = classified.predicted_class;
  }
  else if (classify_with_truth)
    classified = plan_for(label, GraspKind::classified);
  else {
    GraspRecord record = base;
    record.kind = GraspKind::classified;
    record.planned_class = result.label;
    if (!result.has_grasp)
      record.warnings = result.warnings;
    classified = check(record, result.grasp.transformed(view_to_mesh), result.has_grasp);
  }
  records.push_back(classified);

  if (!other) {
    if (classify_with_truth) {
      GraspRecord truth = classified;
      truth.kind = GraspKind::truth;
      records.push_back(truth);
    }
    else
      records.push_back(plan_for(label, GraspKind::truth));
  }

  GraspRecord baseline = base;
  baseline.kind = GraspKind::baseline_centroid;
  baseline.planned_class = label;
  try {
    const GraspRequest request{result.aligned_cloud, label, gripper_, sensor_origin};
    Grasp grasp = baseline_->estimate(request);
    grasp.object_class = label;
    records.push_back(check(baseline, grasp.transformed(aligned_to_mesh), true));
  }
  catch (const InputError& error) {
    baseline.warnings.push_back(error.what());
    records.push_back(check(baseline, Grasp(), false));
  }
}

GraspEvaluation
evaluateGrasps(const std::string& manifest_path, const PipelineConfig& config,
               const GraspEvaluationParameters& parameters,
               const std::function<void(const std::string&, std::size_t, std::size_t)>& progress)
{
  const auto started = std::chrono::steady_clock::now();
  parameters.validate();
  auto report = [&](const std::string& stage, std::size_t done, std::size_t total) {
    if (progress)
      progress(stage, done, total);
  };

  const std::vector<ManifestEntry> entries = readManifest(manifest_path);
  std::vector<ManifestEntry> evaluated;
  std::map<std::string, std::size_t> per_label;
  for (const auto& entry : entries) {
    const bool known = entry.label == kOther ||
                       std::find(kClasses.begin(), kClasses.end(), entry.label) != kClasses.end();
    if (!entry.isScorable() || !entry.metric || !known)
      continue;
    if (parameters.limit_per_label > 0 && per_label[entry.label] >= parameters.limit_per_label)
      continue;
    ++per_label[entry.label];
    evaluated.push_back(entry);
  }
  if (evaluated.empty())
    throw InputError(manifest_path +
                     ": no scorable metric object (quality ok, not ambiguous, metric 1) labelled "
                     "bottle, plate, mug or other");

  GraspEvaluation evaluation;
  evaluation.classes = parameters.classes;
  evaluation.manifest = manifest_path;
  evaluation.config = config.source;
  evaluation.gripper = config.grasp_plan.gripper;
  evaluation.parameters = parameters;

  Pipeline<pcl::PointXYZ> bundle_pipeline(config);
  if (!bundle_pipeline.getClassifier())
    throw ModelError(config.source + ": model: the configuration names no model bundle (the "
                     "grasp evaluation classifies with it)");

  // cv: one classifier per fold, trained with the bundle's recipe on the other folds.
  std::map<std::string, std::size_t> fold_of;  // relative path -> fold
  std::vector<std::unique_ptr<Pipeline<pcl::PointXYZ>>> fold_pipelines;
  std::map<std::string, ObjectData> cache;
  std::set<std::string> wanted;
  for (const auto& entry : evaluated)
    wanted.insert(entry.relative_path);
  const std::size_t evaluated_partial_views = parameters.views.partial_views;
  if (parameters.classes == GraspClassSource::cv) {
    const auto training = scorableForClasses(entries, kClasses);
    const auto folds = stratifiedGroupKFold(manifestLabels(training), manifestGroups(training),
                                            parameters.folds, parameters.fold_seed);
    const auto signature = makeSignatureEstimator(config.signature);
    FeatureTable full_table, partial_table;
    const std::size_t partial_needed =
        std::max(parameters.training_partial_views, evaluated_partial_views);
    for (std::size_t i = 0; i < training.size(); ++i) {
      const ManifestEntry& entry = training[i];
      report("training views", i, training.size());
      ObjectData data;
      try {
        const std::size_t partial_views = wanted.count(entry.relative_path)
                                              ? partial_needed
                                              : parameters.training_partial_views;
        data = makeObjectData(entry, parameters.views, partial_views);
      }
      catch (const InputError& error) {
        if (!wanted.count(entry.relative_path))  // else the evaluation reports it
          evaluation.failures.push_back(entry.relative_path + ": " + error.what());
        continue;
      }
      const std::vector<std::string> label{entry.label}, name{entry.relative_path};
      FeatureTable full = computeFeatureTable({data.full}, label, name, *signature,
                                              parameters.training_preprocessing);
      FeatureTable partial =
          computeFeatureTable({firstViews(data.partial, parameters.training_partial_views)}, label,
                              name, *signature, parameters.training_preprocessing);
      for (FeatureTable* table : {&full, &partial}) {
        for (auto& object : table->object)
          object = i;
        for (const auto& failure : table->failures)
          evaluation.failures.push_back(failure);
      }
      if (full_table.entry_names.empty())
        full_table.entry_names = full.entry_names;
      if (partial_table.entry_names.empty())
        partial_table.entry_names = partial.entry_names;
      full_table.append(full);
      partial_table.append(partial);
      if (wanted.count(entry.relative_path))
        cache.emplace(entry.relative_path, std::move(data));
    }
    report("training views", training.size(), training.size());
    FeatureTable table = full_table;
    table.append(partial_table);
    const SvmParameters svm_parameters =
        parameters.training_svm ? *parameters.training_svm
                                : bundle_pipeline.getClassifier()->parameters();
    for (std::size_t f = 0; f < folds.size(); ++f) {
      report("training folds", f, folds.size());
      std::vector<std::size_t> train;
      for (std::size_t g = 0; g < folds.size(); ++g)
        if (g != f)
          train.insert(train.end(), folds[g].begin(), folds[g].end());
      const FeatureTable rows = table.subset(train);
      auto svm = std::make_shared<OneVsRestSvm>();
      try {
        svm->train(rows.rows, rows.labels, kClasses, svm_parameters);
      }
      catch (const Error& error) {
        throw ParameterError("cv fold " + std::to_string(f) + ": " + error.what());
      }
      auto pipeline = std::make_unique<Pipeline<pcl::PointXYZ>>(config);
      pipeline->setClassifier(OneVsRestSvm::ConstPtr(svm));
      fold_pipelines.push_back(std::move(pipeline));
      for (const auto index : folds[f])
        fold_of[training[index].relative_path] = f;
    }
    report("training folds", folds.size(), folds.size());
    evaluation.training_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  }

  GraspEvaluator evaluator(config.grasp_plan.gripper, parameters.quality);
  evaluator.setViewPath(parameters.through_files_folder, parameters.ignore_sensor_origin);
  if (!parameters.classified_results.empty()) {
    std::map<std::string, ClassifyLine> by_name;
    for (auto& line : readClassifyLines(parameters.classified_results))
      by_name[std::filesystem::path(line.file).filename().string()] = std::move(line);
    evaluator.setClassifiedResults(std::move(by_name));
  }
  const bool with_truth = parameters.classes == GraspClassSource::truth;
  for (std::size_t i = 0; i < evaluated.size(); ++i) {
    const ManifestEntry& entry = evaluated[i];
    report("grasps", i, evaluated.size());
    ObjectData data;
    const auto cached = cache.find(entry.relative_path);
    try {
      if (cached != cache.end()) {
        data = std::move(cached->second);
        cache.erase(cached);
        data.partial = firstViews(data.partial, evaluated_partial_views);
        data.partial_report.poses.resize(
            std::min(data.partial_report.poses.size(), evaluated_partial_views));
      }
      else
        data = makeObjectData(entry, parameters.views, evaluated_partial_views);
      evaluator.setObject(data.mesh, entry.relative_path, entry.label,
                          parameters.width_slab_fraction);
    }
    catch (const InputError& error) {
      GraspEvaluationObject object;
      object.name = entry.relative_path;
      object.label = entry.label;
      object.error = error.what();
      evaluation.objects.push_back(object);
      evaluation.failures.push_back(entry.relative_path + ": " + error.what());
      continue;
    }
    Pipeline<pcl::PointXYZ>* pipeline = &bundle_pipeline;
    GraspEvaluationObject object = evaluator.getObject();
    object.classifier = with_truth ? "truth" : "bundle";
    if (parameters.classes == GraspClassSource::cv && entry.label != kOther) {
      const auto fold = fold_of.find(entry.relative_path);
      if (fold == fold_of.end())
        throw InputError(entry.relative_path + ": not among the cv training objects");
      pipeline = fold_pipelines[fold->second].get();
      object.classifier = "fold " + std::to_string(fold->second);
    }
    object.full_views = data.full.size();
    object.partial_views = data.partial.size();
    evaluation.objects.push_back(object);
    for (std::size_t v = 0; v < data.full.size(); ++v)
      evaluator.evaluateView(data.full[v], data.full_report.poses[v], ViewProtocol::full, v,
                             *pipeline, with_truth, evaluation.records);
    for (std::size_t v = 0; v < data.partial.size(); ++v)
      evaluator.evaluateView(data.partial[v], data.partial_report.poses[v],
                             ViewProtocol::partial, v, *pipeline, with_truth, evaluation.records);
    if (data.partial.size() < evaluated_partial_views)
      evaluation.failures.push_back(entry.relative_path + ": " +
                                    std::to_string(evaluated_partial_views - data.partial.size()) +
                                    " partial views skipped (too few points)");
  }
  report("grasps", evaluated.size(), evaluated.size());
  std::tie(evaluation.app_views, evaluation.app_views_agreeing) = evaluator.appAgreement();
  evaluation.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return evaluation;
}

}  // namespace pcl_grasp
