#pragma once

#include <pcl_grasp/grasping/grasp.h>
#include <pcl_grasp/grasping/gripper_model.h>
#include <pcl_grasp/grasping/scene_collision_check.h>
#include <pcl_grasp/pipeline/scene_result.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace pcl_grasp
{
/** What is known of a labelled object beyond its points (real_segments/manifest.tsv). */
struct SceneObjectTruth
{
  /** bottle, plate, mug, mug_hidden_handle or other; empty when no manifest row names it. */
  std::string label;
  bool ambiguous = false;
  bool occluded = false;
};

/** What ScenePipeline (in-process, or read back from pcl_grasp_classify --scene --indices)
 * reported for one object: all an evaluation needs. */
struct ObservedObject
{
  pcl::Indices indices;  ///< into the frame, ascending
  bool classified = false;
  std::string label;
  bool has_grasp = false;
  Grasp grasp;  ///< the frame's (camera) frame
};

struct ObservedFrame
{
  bool table_found = false;
  Eigen::Vector4f table = Eigen::Vector4f::Zero();
  std::vector<ObservedObject> objects;
  /** Milliseconds per stage (as SceneResult::timings_ms). */
  std::vector<std::pair<std::string, double>> timings_ms;
};

/** The observation of a SceneResult. */
ObservedFrame
observe(const SceneResult& result);

struct SceneEvaluationParameters
{
  /** Objects whose labelled points come closer than this to another's are touching (or
   * stacked), m; the others stand apart. 0.02: two finger thicknesses. */
  float touch_distance_m = 0.02f;
  /** An object is found when its best cluster's IoU is at least this. */
  double found_iou = 0.5;
  /** The ground truth's grasp check: the gripper and its sweep; obstacles are every other
   * labelled object's points and the unlabelled points between min and max height above the
   * labelled table's plane, which is the support plane. */
  GripperModel gripper;
  SceneCollisionCheck::Parameters collision;
  float obstacle_min_height_m = 0.01f;
  float obstacle_max_height_m = 0.7f;
};

/** One labelled object of a frame, as the evaluation judged it. */
struct ObjectEvaluation
{
  int id = 0;  ///< label / 10
  std::size_t points = 0;
  SceneObjectTruth truth;
  /** No other labelled object within touch_distance_m. */
  bool apart = true;
  std::vector<int> touching;
  /** The best cluster (most IoU), -1 if none shares a point; its IoU. */
  int cluster = -1;
  double iou = 0.0;
  /** found (IoU >= found_iou), merged (most of it in a cluster that is mostly other objects'),
   * split (no cluster holds half of it, several hold a tenth), missed. */
  std::string outcome;
  std::vector<int> merged_with;
  /** The best cluster's class, when found and classified. */
  std::string predicted;
  bool grasp_planned = false;
  bool grasp_feasible = false;
  /** The grasp against the labelled scene (the table's labelled plane, the other labelled
   * objects, the unlabelled clutter): clear, or what it meets. */
  bool grasp_clear = false;
  std::string grasp_problem;
};

struct FrameEvaluation
{
  std::string file;
  bool table_found = false;
  /** Angle between the found table normal and the normal of the plane fitted (least squares) to
   * the labelled table points, degrees. */
  double normal_error_deg = 0.0;
  std::size_t labelled_table_points = 0;
  std::vector<ObjectEvaluation> objects;
  /** Clusters that are no labelled object's best (spurious or a split's second part). */
  std::size_t unmatched_clusters = 0;
  std::size_t clusters = 0;
  std::vector<std::pair<std::string, double>> timings_ms;
};

/** Judges one frame's observation against its per-point labels (0 none, 1-9 the table, 10 k +
 * j object k). truth maps object ids to their manifest row. Throws InputError for labels not one
 * per point, a frame without labelled table points, or indices outside the frame. */
FrameEvaluation
evaluateSceneFrame(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                   const std::vector<std::uint32_t>& labels, const ObservedFrame& observed,
                   const std::map<int, SceneObjectTruth>& truth,
                   const SceneEvaluationParameters& parameters = {});

/** The totals of docs/scenes.md. */
struct SceneEvaluationSummary
{
  std::size_t frames = 0;
  std::size_t tables_found = 0;
  double max_normal_error_deg = 0.0;
  std::size_t objects = 0;
  std::size_t apart = 0, apart_found = 0;
  std::size_t touching = 0, touching_found = 0, touching_merged = 0, touching_split = 0,
              touching_missed = 0;
  std::size_t apart_merged = 0, apart_split = 0, apart_missed = 0;
  /** Found objects whose manifest row is clean (not ambiguous, not occluded) bottle, plate or
   * mug, and how many got their class; mugs whose handle is hidden, apart. */
  std::size_t clean_found = 0, clean_correct = 0;
  std::size_t hidden_handle_found = 0;
  std::map<std::string, std::size_t> hidden_handle_predicted;
  /** All found objects with a manifest label other than mug_hidden_handle: correct. */
  std::size_t labelled_found = 0, labelled_correct = 0;
  std::size_t grasps_planned = 0, grasps_feasible = 0, grasps_feasible_clear = 0;
  std::vector<double> total_ms;
};

SceneEvaluationSummary
summarize(const std::vector<FrameEvaluation>& frames);

/** docs/scenes.md's tables: per frame (table), per object, the totals. */
std::string
sceneEvaluationMarkdown(const std::vector<FrameEvaluation>& frames);

/** One JSON line per frame (no newline), the figures of the Markdown. */
std::string
frameEvaluationJson(const FrameEvaluation& frame);

}  // namespace pcl_grasp
