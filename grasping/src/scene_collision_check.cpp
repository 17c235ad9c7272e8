#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/scene_collision_check.h>

#include "grasp_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pcl_grasp
{
namespace
{
using grasp_detail::text;

[[noreturn]] void
parameterError(const std::string& message)
{
  throw ParameterError(std::string(SceneCollisionCheck::getClassName()) + ": " + message);
}

void
validate(const SceneCollisionCheck::Parameters& p, const GripperModel& gripper)
{
  const auto positive = [](const char* field, float value) {
    if (!(std::isfinite(value) && value > 0.f))
      parameterError(std::string(field) + " (" + text(value) + ") must be finite and > 0");
  };
  const auto non_negative = [](const char* field, float value) {
    if (!(std::isfinite(value) && value >= 0.f))
      parameterError(std::string(field) + " (" + text(value) + ") must be finite and >= 0");
  };
  positive("shape.finger_thickness", p.shape.finger_thickness);
  positive("shape.palm_thickness", p.shape.palm_thickness);
  non_negative("shape.fingertip_reach", p.shape.fingertip_reach);
  non_negative("shape.approach_margin", p.shape.approach_margin);
  non_negative("shape.opening_clearance", p.shape.opening_clearance);
  non_negative("tolerance", p.tolerance);
  positive("cell_size_m", p.cell_size_m);
  if (p.min_points < 1)
    parameterError("min_points must be >= 1");
  if (!(p.shape.fingertip_reach < gripper.finger_depth))
    parameterError("shape.fingertip_reach (" + text(p.shape.fingertip_reach) +
                   ") must be < the gripper's finger_depth (" + text(gripper.finger_depth) + ")");
  const float thinnest = std::min({p.shape.finger_thickness, p.shape.palm_thickness,
                                   gripper.finger_width, gripper.palm_depth});
  if (!(p.tolerance < 0.5f * thinnest))
    parameterError("tolerance (" + text(p.tolerance) + ") must be < half the thinnest gripper part (" +
                   text(thinnest) + ")");
}

const char* const kPartNames[3] = {"the finger on the -closing side",
                                   "the finger on the +closing side", "the palm"};
}  // namespace

std::string
SceneCollision::describe() const
{
  if (!collides)
    return "clear";
  if (plane)
    return part + " meets the table plane (" + text(depth) + " m below it)";
  return part + " meets " + std::to_string(points) +
         (owner >= 0 ? " points of object " + std::to_string(owner) : std::string(" scene points"));
}

SceneCollisionCheck::SceneCollisionCheck() : SceneCollisionCheck(Parameters{}) {}

SceneCollisionCheck::SceneCollisionCheck(const Parameters& parameters)
{
  setParameters(parameters);
}

void
SceneCollisionCheck::setParameters(const Parameters& parameters)
{
  validate(parameters, gripper_);
  const bool regrid = parameters.cell_size_m != parameters_.cell_size_m;
  parameters_ = parameters;
  if (regrid && cloud_)
    setObstacles(cloud_, owners_given_);
}

void
SceneCollisionCheck::setGripper(const GripperModel& gripper)
{
  gripper.validate();
  validate(parameters_, gripper);
  gripper_ = gripper;
}

void
SceneCollisionCheck::setSupportPlane(const std::optional<Eigen::Vector4f>& plane)
{
  if (plane) {
    if (!plane->allFinite() || !(plane->head<3>().norm() > 0.f))
      throw InputError(std::string(getClassName()) +
                       ": the support plane must be finite with a non-zero normal");
    const float norm = plane->head<3>().norm();
    plane_ = *plane / norm;
  }
  else
    plane_.reset();
}

void
SceneCollisionCheck::setObstacles(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                                  const std::vector<int>& owners)
{
  const std::string who = getClassName();
  cloud_ = cloud;
  owners_given_ = owners;
  points_.clear();
  owners_.clear();
  indices_.clear();
  cell_start_.assign(1, 0);
  grid_size_.setZero();
  if (!cloud)
    return;
  if (!owners.empty() && owners.size() != cloud->size()) {
    cloud_.reset();
    owners_given_.clear();
    throw InputError(who + ": setObstacles: " + std::to_string(owners.size()) +
                     " owners for " + std::to_string(cloud->size()) + " points");
  }
  if (cloud->size() > kMaxObstaclePoints) {
    cloud_.reset();
    owners_given_.clear();
    throw InputError(who + ": setObstacles: " + std::to_string(cloud->size()) +
                     " points, over the limit of " + std::to_string(kMaxObstaclePoints));
  }
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  std::size_t finite = 0;
  for (const auto& p : *cloud)
    if (p.getVector3fMap().allFinite()) {
      lo = lo.cwiseMin(p.getVector3fMap());
      hi = hi.cwiseMax(p.getVector3fMap());
      ++finite;
    }
  if (finite == 0)
    return;
  // Cells of cell_size_m, grown until the grid holds at most kMaxCells (in doubles: a cloud
  // spanning 1e30 m must not overflow the cell counts).
  const Eigen::Vector3d span = (hi - lo).cast<double>();
  double cell = parameters_.cell_size_m;
  const auto cells = [&span](double c) {
    return ((span / c).array().floor() + 1.0).prod();
  };
  while (cells(cell) > static_cast<double>(kMaxCells))
    cell *= 2.0;
  cell_ = static_cast<float>(cell);
  grid_origin_ = lo;
  for (int k = 0; k < 3; ++k)
    grid_size_[k] = static_cast<int>(std::floor(span[k] / cell)) + 1;
  const std::size_t total = static_cast<std::size_t>(grid_size_.x()) * grid_size_.y() * grid_size_.z();

  // Counting sort of the finite points by cell.
  std::vector<std::uint32_t> cell_of(cloud->size(), std::numeric_limits<std::uint32_t>::max());
  cell_start_.assign(total + 1, 0);
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const Eigen::Vector3f p = (*cloud)[i].getVector3fMap();
    if (!p.allFinite())
      continue;
    Eigen::Vector3i c = ((p - grid_origin_) / cell_).array().floor().cast<int>();
    c = c.cwiseMax(0).cwiseMin(grid_size_ - Eigen::Vector3i::Ones());
    cell_of[i] = static_cast<std::uint32_t>((static_cast<std::size_t>(c.z()) * grid_size_.y() + c.y()) *
                                                grid_size_.x() +
                                            c.x());
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < total; ++c)
    cell_start_[c + 1] += cell_start_[c];
  points_.resize(finite);
  indices_.resize(finite);
  if (!owners.empty())
    owners_.resize(finite);
  std::vector<std::uint32_t> next(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    if (cell_of[i] == std::numeric_limits<std::uint32_t>::max())
      continue;
    const std::uint32_t slot = next[cell_of[i]]++;
    points_[slot] = (*cloud)[i].getVector3fMap();
    indices_[slot] = static_cast<std::uint32_t>(i);
    if (!owners.empty())
      owners_[slot] = owners[i];
  }
}

std::size_t
SceneCollisionCheck::pointsInside(const OrientedBox& box, std::optional<int> ignore_owner,
                                  int& owner) const
{
  if (points_.empty())
    return 0;
  const Eigen::Vector3f inner =
      (box.half_extents.array() - parameters_.tolerance).max(0.f).matrix();
  if ((inner.array() <= 0.f).any())
    return 0;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  OrientedBox shrunk = box;
  shrunk.half_extents = inner;
  for (const auto& corner : shrunk.corners()) {
    lo = lo.cwiseMin(corner);
    hi = hi.cwiseMax(corner);
  }
  const Eigen::Vector3i last = grid_size_ - Eigen::Vector3i::Ones();
  const Eigen::Vector3f first_f = ((lo - grid_origin_) / cell_).array().floor();
  const Eigen::Vector3f last_f = ((hi - grid_origin_) / cell_).array().floor();
  if ((last_f.array() < 0.f).any() || (first_f.array() > last.cast<float>().array()).any())
    return 0;
  const Eigen::Vector3i c0 = first_f.cwiseMax(0.f).cast<int>();
  const Eigen::Vector3i c1 = last_f.cwiseMin(last.cast<float>()).cast<int>();
  const Eigen::Matrix3f to_local = box.rotation.transpose();
  std::size_t count = 0;
  int first_owner = -1;
  for (int z = c0.z(); z <= c1.z(); ++z)
    for (int y = c0.y(); y <= c1.y(); ++y) {
      const std::size_t row = (static_cast<std::size_t>(z) * grid_size_.y() + y) * grid_size_.x();
      const std::uint32_t begin = cell_start_[row + c0.x()], end = cell_start_[row + c1.x() + 1];
      for (std::uint32_t k = begin; k < end; ++k) {
        const int point_owner = owners_.empty() ? -1 : owners_[k];
        if (ignore_owner && point_owner == *ignore_owner)
          continue;
        const Eigen::Vector3f local = to_local * (points_[k] - box.centre);
        if ((local.cwiseAbs().array() < inner.array()).all()) {
          if (count == 0)
            first_owner = point_owner;
          ++count;
        }
      }
    }
  owner = first_owner;
  return count;
}

SceneCollision
SceneCollisionCheck::check(const Grasp& grasp, const Eigen::Isometry3f& grasp_to_scene,
                           std::optional<int> ignore_owner) const
{
  const std::string who = getClassName();
  if (!grasp.position.allFinite() || !grasp.frame.allFinite() || !std::isfinite(grasp.width))
    throw InputError(who + ": the grasp's position, frame or width is not finite");
  Grasp in_scene = grasp;
  in_scene.position = grasp_to_scene * grasp.position;
  in_scene.frame = grasp_to_scene.linear() * grasp.frame;
  const GripperShape shape = GripperShape::swept(in_scene, gripper_, parameters_.shape);
  const std::array<const OrientedBox*, 3> parts = {&shape.fingers[0], &shape.fingers[1],
                                                   &shape.palm};
  SceneCollision result;
  if (plane_) {
    const Eigen::Vector3f normal = plane_->head<3>();
    for (int k = 0; k < 3; ++k) {
      float lowest = std::numeric_limits<float>::max();
      for (const auto& corner : parts[k]->corners())
        lowest = std::min(lowest, normal.dot(corner) + (*plane_)[3]);
      if (lowest < -parameters_.tolerance) {
        result.collides = true;
        result.plane = true;
        result.part = kPartNames[k];
        result.depth = -lowest;
        return result;
      }
    }
  }
  for (int k = 0; k < 3; ++k) {
    int owner = -1;
    const std::size_t inside = pointsInside(*parts[k], ignore_owner, owner);
    if (inside >= parameters_.min_points) {
      result.collides = true;
      result.part = kPartNames[k];
      result.points = inside;
      result.owner = owner;
      return result;
    }
  }
  return result;
}

}  // namespace pcl_grasp
