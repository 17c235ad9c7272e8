#pragma once

#include <pcl_grasp/core/triangle_mesh.h>
#include <pcl_grasp/grasping/grasp.h>
#include <pcl_grasp/grasping/gripper_model.h>
#include <pcl_grasp/grasping/scene_collision_check.h>

#include <Eigen/Core>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** One named test of a grasp against the true mesh: its value, and whether it passed.
 * Reported-only checks (stability) always have passed = true. */
struct GraspCheck
{
  std::string name;  ///< "collision", "contact", "width", "antipodal", "stability" or "scene"
  bool passed = false;
  /** The measured quantity, in unit (e.g. penetration depth, contact offset, width, the worse
   * contact's angle to the closing direction, distance to the centre of mass). */
  double value = 0.0;
  std::string unit;  ///< "m", "deg" or "points"
  /** One short sentence saying why it failed (empty when it passed). */
  std::string detail;
};

/** What GraspQuality found for one grasp. */
struct GraspVerdict
{
  /** The five checks, in the order collision, contact, width, antipodal, stability, and a sixth,
   * scene, when GraspQuality has a scene (setScene). */
  std::vector<GraspCheck> checks;
  /** collision, contact, width and antipodal (and scene, when checked) all passed. */
  bool success = false;
  /** Where each finger's closing path first meets the mesh, and the mesh's outward normal there
   * (index 0: the finger on the -closing side, which moves along +closing). Meaningful only where
   * has_contact is true. */
  std::array<Eigen::Vector3f, 2> contacts{Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  std::array<Eigen::Vector3f, 2> normals{Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  std::array<bool, 2> has_contact{false, false};

  /** The check of that name; ParameterError for an unknown name. */
  const GraspCheck&
  check(const std::string& name) const;

  /** Names of the failed pass/fail checks, in check order (empty on success). */
  std::vector<std::string>
  failedChecks() const;
};

/** Checks a parallel-jaw grasp against the object's true mesh (the ground truth, not the cloud
 * the grasp was computed from), in the spirit of GPD's antipodal labelling. docs/grasp_quality.md
 * has a sketch and the reasoning.
 *
 * The gripper in the grasp frame (origin at grasp.position, x = approach, y = closing,
 * z = axis): the fingertips end fingertip_reach beyond the gripping point along the approach, so
 * each finger is the box x in [fingertip_reach - finger_depth, fingertip_reach],
 * |z| <= finger_width / 2, finger_thickness thick along y; the palm is the box behind the
 * fingers' roots, palm_depth along x, palm_width along y, palm_thickness along z. Before closing,
 * the fingers stand open at pre_grasp_opening = min(max_opening, grasp.width +
 * opening_clearance) between their pads.
 *
 * Checks:
 * - collision: the fingers (open) and the palm, swept along the approach from the pre-grasp pose
 *   (finger_depth + approach_margin back along the approach) to the grasp, meet no triangle of
 *   the mesh. value: the deepest penetration along the approach (0 when clear): over the three
 *   swept boxes, how far behind the part's front face (at the grasp pose) the mesh inside the
 *   box reaches. A triangle counts only where it lies more than collision_tolerance inside the
 *   box's four faces parallel to the approach (so pads may touch the surface they close on), and
 *   the check passes when value <= collision_tolerance. For a closed mesh a box no triangle
 *   enters is tested for lying wholly inside (ray parity); then value is its swept length.
 * - contact: each finger's pad (finger_depth along x by finger_width along z), closing from its
 *   open position to the centre plane y = 0, meets the mesh. The closing starts from the opening
 *   the grasp asks for, grasp.width + opening_clearance, even where that exceeds max_opening
 *   (the fingers collide then, and width reports the object's width). The contact is the first
 *   point met (exact: the triangles are clipped to the pad's closing box); of points met within
 *   a hair of first, the one nearest the closing line through the gripping point. value: the
 *   larger distance of a contact from that line (m; 0 with no contact).
 * - width: the distance between the two contacts along the closing direction is at most
 *   max_opening. value: that distance (m). Fails (value 0) when a contact is missing.
 * - antipodal: each contact's outward normal lies within the friction cone (half-angle
 *   atan(friction_coefficient)) about the direction opposite to its finger's motion. value: the
 *   larger of the two angles (deg; of the one contact found, or 0). Fails when a contact is
 *   missing. The normal is the mean of the normals of the triangles through the contact, each
 *   turned to face its finger (the mesh's winding is not trusted) and weighted by |n . closing|:
 *   a tessellated curved surface gives its smooth normal, a face edge-on adds nothing.
 * - scene (only with setScene): the gripper swept from the pre-grasp pose (SceneCollisionCheck,
 *   with this gripper) meets neither the support plane nor the obstacle points of another object
 *   or of the clutter. value: how far the part reaches below the plane (m), or how many obstacle
 *   points it holds (unit "points"); detail: SceneCollision::describe().
 * - stability (reported only): the distance of the closing line through the contacts (through
 *   the gripping point when a contact is missing) from the mesh's centre of mass (volume centroid
 *   for a closed, consistently wound mesh of non-zero volume, area centroid otherwise). value: m.
 *
 * \code
 * pcl_grasp::GraspQuality quality;
 * quality.setMesh(mesh);              // metres, the same frame as the grasp
 * quality.setGripper(pcl_grasp::GripperModel{});
 * const pcl_grasp::GraspVerdict verdict = quality.evaluate(grasp);
 * if (!verdict.success) std::cout << verdict.failedChecks().front() << "\n";
 * \endcode */
class GraspQuality
{
public:
  using Ptr = std::shared_ptr<GraspQuality>;
  using ConstPtr = std::shared_ptr<const GraspQuality>;

  struct Parameters
  {
    /** Coulomb friction coefficient at the pads, > 0; 0.5 as GPD. */
    float friction_coefficient = 0.5f;
    /** How far beyond the finger depth the pre-grasp pose stands back along the approach, m,
     * >= 0. */
    float approach_margin = 0.02f;
    /** Added to the grasp's width to open the fingers before closing, m, >= 0 (each finger
     * stands off by half of it). */
    float opening_clearance = 0.01f;
    /** How far the fingertips reach beyond the gripping point along the approach, m, in
     * [0, finger_depth) (the gripper's; setParameters and setGripper both check it). */
    float fingertip_reach = 0.01f;
    /** Finger extent along the closing direction, m, > 0. */
    float finger_thickness = 0.01f;
    /** Palm extent along the grasp axis, m, > 0. */
    float palm_thickness = 0.04f;
    /** Penetrations up to this depth are taken as touching, not colliding, m, >= 0 and below
     * half the thinnest gripper part (meshes and width estimates are not exact). */
    float collision_tolerance = 0.001f;
  };

  GraspQuality();
  /** Throws ParameterError naming the field out of range. */
  explicit GraspQuality(const Parameters& parameters);

  /** Throws ParameterError naming the field out of range. */
  void
  setParameters(const Parameters& parameters);
  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

  /** Throws ParameterError naming the field out of range (GripperModel::validate). */
  void
  setGripper(const GripperModel& gripper);
  const GripperModel&
  getGripper() const
  {
    return gripper_;
  }

  /** The ground truth, copied; builds what evaluate needs (a bounding-volume tree, the centre of
   * mass). Throws InputError for an empty mesh, non-finite vertices or out-of-range indices, and
   * then keeps the mesh set before. */
  void
  setMesh(const TriangleMesh& mesh);

  /** The scene around the object, for the scene check: the check (its own gripper and sweep
   * parameters are used) and the owner whose points are the object itself. A null check removes
   * the scene check. */
  void
  setScene(const SceneCollisionCheck::ConstPtr& scene, std::optional<int> ignore_owner = {});
  const SceneCollisionCheck::ConstPtr&
  getScene() const
  {
    return scene_;
  }

  /** The scene check alone (no mesh needed): InputError if no scene is set or the grasp is not
   * finite. */
  GraspCheck
  checkScene(const Grasp& grasp) const;

  /** The mesh's centre of mass (see stability). InputError if no mesh is set. */
  Eigen::Vector3f
  getCentreOfMass() const;

  /** InputError if no mesh is set, the grasp's position or frame is not finite, the frame not
   * orthonormal (within 1e-3) or the width negative or not finite. A grasp with feasible = false
   * is still checked. Thread-safe: evaluate only reads. */
  GraspVerdict
  evaluate(const Grasp& grasp) const;

  static const char*
  getClassName()
  {
    return "GraspQuality";
  }

private:
  struct MeshData;

  Parameters parameters_;
  GripperModel gripper_;
  std::shared_ptr<const MeshData> mesh_;
  SceneCollisionCheck::ConstPtr scene_;
  std::optional<int> scene_ignore_owner_;
};

}  // namespace pcl_grasp
