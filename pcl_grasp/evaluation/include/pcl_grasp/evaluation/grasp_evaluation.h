#pragma once

#include <pcl_grasp/classifiers/feature_table.h>
#include <pcl_grasp/classifiers/object_views.h>
#include <pcl_grasp/classifiers/svm_parameters.h>
#include <pcl_grasp/core/triangle_mesh.h>
#include <pcl_grasp/grasping/grasp.h>
#include <pcl_grasp/grasping/grasp_estimator.h>
#include <pcl_grasp/grasping/grasp_quality.h>
#include <pcl_grasp/grasping/gripper_model.h>
#include <pcl_grasp/io/dataset_manifest.h>
#include <pcl_grasp/pipeline/classify_record.h>
#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/pipeline_config.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** Where the class a grasp is planned for comes from.
 * - model: the configuration's bundle (the shipped one was trained on the dataset's meshes, so
 *   its classes are optimistic there);
 * - cv: group-stratified k-fold cross-validation: one classifier per fold, trained with the
 *   bundle's recipe on the other folds' objects, classifies the objects it did not see;
 * - truth: the manifest's label (isolates the grasp strategies from the classifier). */
enum class GraspClassSource
{
  model,
  cv,
  truth
};

/** "model", "cv" or "truth". */
const char*
toString(GraspClassSource source);
/** Inverse of toString; ParameterError listing the valid names otherwise. */
GraspClassSource
parseGraspClassSource(const std::string& name);

/** The grasps computed on every view of an object. */
enum class GraspKind
{
  classified,        ///< the pipeline's: planned for the class the class source gives
  truth,             ///< planned for the manifest's class (not for "other" objects)
  /** The baseline: the paper's bottle_side as written (BottleGrasp::paperParameters(): at the
   * centroid of the points, from the side) whatever the class. */
  baseline_centroid
};

/** "classified", "truth" or "baseline_centroid". */
const char*
toString(GraspKind kind);

/** How evaluateGrasps makes its views, classifies them and checks the grasps. */
struct GraspEvaluationParameters
{
  GraspClassSource classes = GraspClassSource::cv;
  /** The evaluated views: one full view and views.partial_views partial views per object, made
   * by makeViews exactly as the training views are (same seed: with partial_views <= 8 they are
   * the first of the shipped model's own 8 training views of the object). Default 8. */
  ViewProtocolParameters views = defaultViews();
  /** cv: k, the seed of stratifiedGroupKFold (the training app's: 4 and 1). */
  std::size_t folds = 4;
  unsigned fold_seed = 1;
  /** cv: partial views per training object (the shipped recipe: one full view + 8 partial). */
  std::size_t training_partial_views = 8;
  /** cv: what every training view goes through before its signature (the shipped recipe: the
   * pipeline's own filters, VoxelGrid 3 mm and StatisticalOutlierRemoval 20 / 2.0). */
  ViewPreprocessing training_preprocessing = defaultPreprocessing();
  /** cv: the SVM parameters; nullopt takes the configuration's bundle's (its parameters.txt). */
  std::optional<SvmParameters> training_svm;
  /** The checker's physics (GraspQuality's defaults); the gripper is the configuration's. */
  GraspQuality::Parameters quality;
  /** At most this many objects per label, in manifest order (0: all), for quick runs. */
  std::size_t limit_per_label = 0;
  /** Not empty: every view is written into this folder as a binary PCD (with its camera pose in
   * VIEWPOINT) and read back by classifyFile, the path of pcl_grasp_classify, instead of being
   * handed to the pipeline in memory. The folder must exist; the files are left in it. */
  std::string through_files_folder;
  /** Not empty (with through_files_folder and classes = model): pcl_grasp_classify's JSON lines
   * for the files written there; the classified grasp of each view is the app's line for its
   * file (matched by file name) instead of the in-process run's, so that what is checked is what
   * the app printed. */
  std::string classified_results;
  /** Plan as if the camera position were unknown (the views' sensor_origin_ and VIEWPOINT are
   * ignored), to measure what knowing it is worth. */
  bool ignore_sensor_origin = false;
  /** Half-height of the slab, as a fraction of the object's height, in which the body's width
   * is measured for the "too large" rule (bottle_side measures its width the same way). */
  float width_slab_fraction = 0.05f;

  static ViewProtocolParameters
  defaultViews()
  {
    ViewProtocolParameters views;
    views.partial_views = 8;
    return views;
  }
  static ViewPreprocessing
  defaultPreprocessing()
  {
    ViewPreprocessing preprocessing;
    preprocessing.voxel_leaf_m = 0.003f;
    preprocessing.outlier_mean_k = 20;
    preprocessing.outlier_stddev = 2.0;
    return preprocessing;
  }

  /** Throws ParameterError naming the field out of range. */
  void
  validate() const;
};

/** One checked grasp. */
struct GraspRecord
{
  std::string object;           ///< the manifest's relative path (or the object's name)
  std::string true_class;       ///< the manifest's label
  std::string predicted_class;  ///< what the class source said for this view
  std::string planned_class;    ///< the class the grasp was planned for
  ViewProtocol view = ViewProtocol::full;
  std::size_t view_index = 0;   ///< 0 for the full view; 0.. for the partial views
  GraspKind kind = GraspKind::classified;
  /** The object's true class needs a strategy that spans the body and the body is wider than the
   * gripper opens (GraspEvaluationObject::too_large). */
  bool too_large = false;
  bool has_grasp = false;  ///< some strategy gave a grasp
  bool feasible = false;   ///< the planner did not flag the grasp infeasible
  std::string strategy;
  /** In the frame of the upright mesh (as loaded: manifest R and scale applied). */
  Grasp grasp;
  GraspVerdict verdict;
  /** has_grasp, feasible and verdict.success. */
  bool success = false;
  /** Empty on success; else the first failed check ("collision", "contact", "width",
   * "antipodal"), "planner_infeasible" (the checks passed but the planner flagged it),
   * "no_grasp" (every strategy failed) or "pipeline_error" (the view could not be processed). */
  std::string reason;
  /** The planner's warnings, or the error. */
  std::vector<std::string> warnings;
};

/** One evaluated object. */
struct GraspEvaluationObject
{
  std::string name;   ///< the manifest's relative path
  std::string label;  ///< the manifest's label
  /** Who classified it: "bundle", "fold <f>" (cv) or "truth". */
  std::string classifier;
  /** The narrowest horizontal width of the mesh (its smallest caliper width over horizontal
   * directions) within width_slab_fraction * height of the centre of mass' height: what a
   * horizontal side grasp at the centre of mass must span, whatever its direction. m. */
  double side_width_m = 0.0;
  /** Too large for the gripper: the strategy of its true class spans the body (bottle: a side
   * grasp across the body; plates are grasped at the rim and mugs at the handle, which always
   * fit) and side_width_m > the gripper's max_opening. "other" objects: side_width_m >
   * max_opening (reported only). */
  bool too_large = false;
  std::size_t full_views = 0, partial_views = 0;
  std::string error;  ///< why it could not be evaluated (then it has no records)
};

/** Everything evaluateGrasps found. */
struct GraspEvaluation
{
  GraspClassSource classes = GraspClassSource::cv;
  std::string manifest;
  std::string config;  ///< the configuration's source
  GripperModel gripper;
  GraspEvaluationParameters parameters;
  std::vector<GraspEvaluationObject> objects;
  std::vector<GraspRecord> records;
  /** Objects or views that could not be used, one line each. */
  std::vector<std::string> failures;
  /** With classified_results: views whose app line was checked, and of them those where the app
   * gave the in-process run's class and grasp (positions and axes within 1e-4). */
  std::size_t app_views = 0, app_views_agreeing = 0;
  double training_seconds = 0.0;  ///< cv: views, signatures and training of the folds
  double seconds = 0.0;           ///< the whole run
};

/** A success count. */
struct GraspRate
{
  std::size_t n = 0;
  std::size_t successes = 0;
  /** successes / n, 0 for n = 0. */
  double
  rate() const
  {
    return n ? static_cast<double>(successes) / static_cast<double>(n) : 0.0;
  }
};

/** Success of a set of grasp records. */
struct GraspSummary
{
  GraspRate all;
  std::map<std::string, GraspRate> by_class;      ///< by true class
  std::map<std::string, std::size_t> by_reason;   ///< failures by GraspRecord::reason
  std::map<std::string, GraspRate> by_strategy;   ///< by the strategy that gave the grasp
  std::map<std::string, GraspRate> by_predicted;  ///< by the class the grasp was planned for

  void
  add(const GraspRecord& record);
};

/** The report's sets, for one view kind. "fit" = not too_large. Objects labelled "other" are only
 * in other (classified grasps) and other_baseline. */
struct GraspViewTables
{
  GraspSummary correct_fit;       ///< classified, predicted == true class, fit
  GraspSummary misclassified;     ///< classified, predicted != true class, fit
  GraspSummary too_large;         ///< classified, too large (any prediction)
  GraspSummary truth_fit;         ///< planned for the true class, fit
  GraspSummary truth_too_large;   ///< planned for the true class, too large
  GraspSummary baseline_fit;      ///< baseline, fit (the same objects as truth_fit)
  GraspSummary baseline_too_large;
  GraspSummary other;             ///< classified grasps of "other" objects
  GraspSummary other_baseline;    ///< baseline grasps of "other" objects
};

struct GraspEvaluationTables
{
  GraspViewTables full, partial;
};

GraspEvaluationTables
summarizeGraspEvaluation(const GraspEvaluation& evaluation);

/** Checks every grasp of one object (upright mesh in metres, as loadUprightMesh gives) with the
 * given pipeline's classes, planner and the baseline, and appends the records to records.
 * views/poses: what makeViews gave for this object (the mesh's views and their poses), view_kind
 * the protocol they came from. The pipeline's grasp is mapped into the mesh's frame by the inverse
 * of each pose's mesh_to_view. truth_class_source: plan the classified grasp for the true class
 * instead of the pipeline's label. Views the pipeline cannot process get records with reason
 * "pipeline_error". */
class GraspEvaluator
{
public:
  /** Throws ParameterError for a bad gripper or quality parameters. */
  GraspEvaluator(const GripperModel& gripper, const GraspQuality::Parameters& quality);

  /** Sets the ground truth and measures the body (see GraspEvaluationObject). Throws InputError
   * for an empty mesh. */
  void
  setObject(const TriangleMesh& upright_mesh, const std::string& name, const std::string& label,
            float width_slab_fraction = 0.05f);
  const GraspEvaluationObject&
  getObject() const
  {
    return object_;
  }

  /** Where views go before the pipeline sees them (GraspEvaluationParameters::through_files_folder
   * and ignore_sensor_origin): empty folder: in memory. */
  void
  setViewPath(const std::string& through_files_folder, bool ignore_sensor_origin);
  /** The app's lines for the view files (see GraspEvaluationParameters::classified_results), by
   * file name; empty: the classified grasps are the in-process run's. */
  void
  setClassifiedResults(std::map<std::string, ClassifyLine> lines_by_file_name);
  /** Views checked with an app line, and of them those agreeing with the in-process run. */
  std::pair<std::size_t, std::size_t>
  appAgreement() const
  {
    return {app_views_, app_views_agreeing_};
  }

  /** Appends the records of one view (three grasps: classified, truth unless the label is
   * "other", baseline). classify_with_truth: plan the classified grasp for the label. */
  void
  evaluateView(const pcl::PointCloud<pcl::PointXYZ>& view, const ViewPose& pose,
               ViewProtocol view_kind, std::size_t view_index, Pipeline<pcl::PointXYZ>& pipeline,
               bool classify_with_truth, std::vector<GraspRecord>& records);

  static const char*
  getClassName()
  {
    return "GraspEvaluator";
  }

private:
  GraspRecord
  check(const GraspRecord& base, const Grasp& grasp_in_mesh, bool has_grasp) const;
  /** The pipeline's result on a view, in memory or through a file (setViewPath). */
  PipelineResult
  runView(const pcl::PointCloud<pcl::PointXYZ>& view, const std::string& file_name,
          Pipeline<pcl::PointXYZ>& pipeline) const;
  /** The classified record of a view from the app's line for its file (setClassifiedResults),
   * counted in appAgreement against the in-process result. */
  GraspRecord
  checkAppLine(const GraspRecord& base, const std::string& file_name,
               const PipelineResult& in_process, const Eigen::Affine3f& view_to_mesh);

  GripperModel gripper_;
  GraspQuality quality_;
  /** BottleGrasp with the paper's placement. */
  GraspEstimator::Ptr baseline_;
  GraspEvaluationObject object_;
  std::string through_files_folder_;
  bool ignore_sensor_origin_ = false;
  std::map<std::string, ClassifyLine> app_lines_;
  std::size_t app_views_ = 0, app_views_agreeing_ = 0;
};

/** The narrowest horizontal width (smallest caliper width over horizontal directions, 1 degree
 * steps) of the mesh's cross-sections by the horizontal planes z = z_centre - half_height,
 * z_centre and z_centre + half_height; 0 if no triangle reaches those planes. m. */
double
narrowestHorizontalWidth(const TriangleMesh& mesh, float z_centre, float half_height);

/** The whole protocol on a manifest: every scorable (quality ok, not ambiguous) metric object
 * labelled bottle, plate, mug or other (at most limit_per_label per label), loaded upright in
 * metres (loadUprightMesh), one full and views.partial_views partial views each (makeViews, with
 * objectSeed), each run through a Pipeline built from config and its grasps checked against the
 * mesh (GraspEvaluator).
 *
 * cv: the folds are stratifiedGroupKFold over every scorable bottle, plate and mug (metric or
 * not: what the bundle is trained on) with folds and fold_seed; fold f's classifier is trained
 * (OneVsRestSvm, the signature of config) on the other folds' full + training_partial_views
 * partial views, prepared with training_preprocessing. "other" objects are classified by the
 * configuration's bundle in every mode (no bundle saw them).
 *
 * Throws InputError for an unreadable manifest or one without any such object; ConfigError /
 * ModelError as Pipeline; ParameterError for bad parameters or folds that leave a class without
 * training objects. An object whose mesh cannot be loaded is listed in failures and skipped.
 * progress, if given, is called with (stage, done, total). */
GraspEvaluation
evaluateGrasps(const std::string& manifest_path, const PipelineConfig& config,
               const GraspEvaluationParameters& parameters = {},
               const std::function<void(const std::string&, std::size_t, std::size_t)>&
                   progress = {});

/** The report as JSON: {"manifest", "config", "classes", "partial_views", "gripper", "seconds",
 * "training_seconds", "too_large_rule", "full", "partial", "misclassified", "too_large",
 * "truth", "baseline_centroid", "other", "objects", "failures"}. "full" and "partial" are the
 * correctly classified, fit grasps; each summary is {"n", "successes", "success_rate",
 * "by_class", "by_reason", "by_strategy", "by_predicted"}; "misclassified", "too_large", "truth",
 * "baseline_centroid", "other" hold {"full": summary, "partial": summary} ("truth" and
 * "baseline_centroid" also "too_large": {"full", "partial"}). with_records adds "records": every
 * grasp with its checks. */
std::string
graspEvaluationJson(const GraspEvaluation& evaluation, bool with_records = true);

/** The report as Markdown: the success tables (sets x view kinds, per class), the failure
 * reasons, the too-large objects and the failing objects of the correctly classified sets. */
std::string
graspEvaluationMarkdown(const GraspEvaluation& evaluation);

}  // namespace pcl_grasp
