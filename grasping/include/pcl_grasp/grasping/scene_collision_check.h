#pragma once

#include <pcl_grasp/grasping/grasp.h>
#include <pcl_grasp/grasping/gripper_model.h>
#include <pcl_grasp/grasping/gripper_shape.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** What SceneCollisionCheck found for one grasp: the first gripper part that meets the scene,
 * and what it meets. */
struct SceneCollision
{
  bool collides = false;
  /** "the finger on the -closing side", "the finger on the +closing side" or "the palm". */
  std::string part;
  /** The part reaches below the support plane (else it meets obstacle points). */
  bool plane = false;
  /** The owner of the points met (setObstacles), -1 when they have none. */
  int owner = -1;
  /** Obstacle points inside the part (0 for the plane). */
  std::size_t points = 0;
  /** How far the part reaches below the support plane, m (the plane only). */
  float depth = 0.f;

  /** One sentence: "the palm meets the table plane (0.013 m below it)", "the finger on the
   * +closing side meets 14 points of object 3", "... meets 5 scene points"; "clear" when it does
   * not collide. */
  std::string
  describe() const;
};

/** Checks a grasp against the scene around the object: whether the gripper's fingers or palm,
 * swept from the pre-grasp pose to the grasp (GripperShape::swept, the boxes GraspQuality's
 * collision check sweeps), meet obstacle points (a neighbour, clutter) or reach below a support
 * plane (the table, solid below its surface).
 *
 * A part collides with the points when at least min_points of them lie inside it by more than
 * tolerance on every side (the shrunk box): a lone flying pixel or a point the pad merely touches
 * does not block a grasp. It collides with the plane when one of its corners lies more than
 * tolerance below it. Points are kept in a uniform grid (cells of cell_size_m), so a check costs
 * the cells and points near the gripper, not the whole scene.
 *
 * \code
 * pcl_grasp::SceneCollisionCheck check;
 * check.setGripper(plan.gripper);
 * check.setObstacles(scene_points, owners);   // owners[i]: object id of point i, or -1
 * check.setSupportPlane(table_coefficients);  // normal up: n.p + d > 0 above the table
 * const pcl_grasp::SceneCollision hit = check.check(grasp, Eigen::Isometry3f::Identity(), 2);
 * if (hit.collides) std::cout << hit.describe() << "\n";
 * \endcode
 *
 * check() only reads: one check may be shared by threads once set up. */
class SceneCollisionCheck
{
public:
  using Ptr = std::shared_ptr<SceneCollisionCheck>;
  using ConstPtr = std::shared_ptr<const SceneCollisionCheck>;

  struct Parameters
  {
    /** The boxes' sizes and the sweep (approach_margin, opening_clearance); GraspQuality's
     * defaults. */
    GripperShape::Parameters shape;
    /** Depth inside a part's faces (or below the plane) that still counts as touching, m, >= 0
     * and below half the thinnest part. 0.003: a depth camera's noise at 1 m. */
    float tolerance = 0.003f;
    /** Fewest obstacle points inside a part for a collision, >= 1. 3: one or two flying pixels
     * at a depth edge do not block a grasp. */
    std::size_t min_points = 3;
    /** Edge of the grid's cells, m, > 0 (grown when the obstacles span so much that the grid
     * would exceed kMaxCells). */
    float cell_size_m = 0.02f;
  };

  /** Most cells of the grid. */
  static constexpr std::size_t kMaxCells = 1u << 22;
  /** Most obstacle points setObstacles accepts (InputError beyond). */
  static constexpr std::size_t kMaxObstaclePoints = 50'000'000;

  SceneCollisionCheck();
  /** Throws ParameterError naming the field out of range. */
  explicit SceneCollisionCheck(const Parameters& parameters);

  /** Throws ParameterError naming the field out of range (also against the gripper). */
  void
  setParameters(const Parameters& parameters);
  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

  /** Throws ParameterError naming the field out of range (GripperModel::validate, or a tolerance
   * not below half its thinnest part). */
  void
  setGripper(const GripperModel& gripper);
  const GripperModel&
  getGripper() const
  {
    return gripper_;
  }

  /** The obstacle points, in the scene frame (non-finite points are skipped), and optionally the
   * owner of each (an object id >= 0, or -1), so that check() can leave out the object being
   * grasped and name the one met. Throws InputError for owners not one per point or more than
   * kMaxObstaclePoints points. A null cloud clears the obstacles. */
  void
  setObstacles(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& points,
               const std::vector<int>& owners = {});
  std::size_t
  getObstacleCount() const
  {
    return indices_.size();
  }

  /** A support plane (a, b, c, d) in the scene frame, its normal (a, b, c) pointing up, away from
   * the solid: points with a x + b y + c z + d < 0 lie inside the table. Throws InputError for a
   * non-finite plane or a zero normal. nullopt clears it. */
  void
  setSupportPlane(const std::optional<Eigen::Vector4f>& plane);
  const std::optional<Eigen::Vector4f>&
  getSupportPlane() const
  {
    return plane_;
  }

  /** The grasp, mapped to the scene frame by grasp_to_scene, against the plane and the obstacle
   * points except those owned by ignore_owner (the object being grasped). The plane is checked
   * first, then the fingers, then the palm; the first part that collides is reported. Throws
   * InputError for a grasp whose position, frame or width is not finite. */
  SceneCollision
  check(const Grasp& grasp, const Eigen::Isometry3f& grasp_to_scene = Eigen::Isometry3f::Identity(),
        std::optional<int> ignore_owner = std::nullopt) const;

  static const char*
  getClassName()
  {
    return "SceneCollisionCheck";
  }

private:
  std::size_t
  pointsInside(const OrientedBox& box, std::optional<int> ignore_owner, int& owner) const;

  Parameters parameters_;
  GripperModel gripper_;
  std::optional<Eigen::Vector4f> plane_;
  pcl::PointCloud<pcl::PointXYZ>::ConstPtr cloud_;  // as given (kept to regrid)
  std::vector<int> owners_given_;
  // The grid: points sorted by cell, cell_start_[c] .. cell_start_[c + 1] in indices_.
  std::vector<Eigen::Vector3f> points_;  // in cell order
  std::vector<int> owners_;              // in cell order (empty: none given)
  std::vector<std::uint32_t> indices_;   // the cloud's index of each sorted point
  std::vector<std::uint32_t> cell_start_;
  Eigen::Vector3f grid_origin_ = Eigen::Vector3f::Zero();
  Eigen::Vector3i grid_size_ = Eigen::Vector3i::Zero();
  float cell_ = 0.02f;
};

/** The scene a grasp must fit, as the planner gets it: the check, where the planner's frame lies
 * in the check's, and the object whose own points are not obstacles. */
struct GraspScene
{
  SceneCollisionCheck::ConstPtr check;
  /** Maps the frame of the planner's request (the aligned frame) to the check's scene frame. */
  Eigen::Isometry3f to_scene = Eigen::Isometry3f::Identity();
  std::optional<int> ignore_owner;
};

}  // namespace pcl_grasp
