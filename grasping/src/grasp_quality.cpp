#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/grasp_quality.h>

#include "grasp_geometry.h"
#include "grasp_quality_geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace pcl_grasp
{
using quality_detail::Box;
using quality_detail::Polygon;
using quality_detail::Triangle;
using quality_detail::Vector3d;

struct GraspQuality::MeshData
{
  std::vector<Triangle> triangles;
  /** Per-triangle bounds, float to keep the culling pass small. */
  std::vector<Eigen::Vector3f> triangle_lo, triangle_hi;
  Vector3d lo, hi;
  /** Every edge shared by exactly two triangles: inside and outside are defined. */
  bool closed = false;
  Eigen::Vector3f centre_of_mass = Eigen::Vector3f::Zero();
  quality_detail::TriangleTree tree;
  /** Lengths below this are ties: 1e-6 of the mesh's size or of its distance from the origin,
   * whichever is larger (a few float steps of its vertices). */
  double epsilon = 0.0;
};

namespace
{
constexpr const char* kCheckNames[] = {"collision", "contact", "width", "antipodal", "stability",
                                       "scene"};
constexpr double kRadToDeg = 180.0 / M_PI;

using grasp_detail::text;

[[noreturn]] void
parameterError(const std::string& message)
{
  throw ParameterError(std::string(GraspQuality::getClassName()) + ": " + message);
}

void
requireFinite(const char* field, float value)
{
  if (!std::isfinite(value))
    parameterError(std::string(field) + " (" + text(value) + ") must be finite");
}

void
requirePositive(const char* field, float value)
{
  requireFinite(field, value);
  if (!(value > 0.f))
    parameterError(std::string(field) + " (" + text(value) + ") must be > 0");
}

void
requireNonNegative(const char* field, float value)
{
  requireFinite(field, value);
  if (!(value >= 0.f))
    parameterError(std::string(field) + " (" + text(value) + ") must be >= 0");
}

/** The fields that are checked against the gripper too, so either setter may throw. */
void
validate(const GraspQuality::Parameters& parameters, const GripperModel& gripper)
{
  requirePositive("friction_coefficient", parameters.friction_coefficient);
  requireNonNegative("approach_margin", parameters.approach_margin);
  requireNonNegative("opening_clearance", parameters.opening_clearance);
  requireNonNegative("fingertip_reach", parameters.fingertip_reach);
  if (!(parameters.fingertip_reach < gripper.finger_depth))
    parameterError("fingertip_reach (" + text(parameters.fingertip_reach) +
                   ") must be < the gripper's finger_depth (" + text(gripper.finger_depth) +
                   ")");
  requirePositive("finger_thickness", parameters.finger_thickness);
  requirePositive("palm_thickness", parameters.palm_thickness);
  requireNonNegative("collision_tolerance", parameters.collision_tolerance);
  const float thinnest = std::min({parameters.finger_thickness, parameters.palm_thickness,
                                   gripper.finger_width, gripper.palm_width, gripper.palm_depth});
  if (!(parameters.collision_tolerance < 0.5f * thinnest))
    parameterError("collision_tolerance (" + text(parameters.collision_tolerance) +
                   ") must be < half the thinnest gripper part (" + text(thinnest) + ")");
}

/** Volume centroid of a closed, consistently wound mesh of non-negligible volume, else the area
 * centroid (else the mean of the corners, for a mesh of degenerate triangles only). */
Eigen::Vector3f
centreOfMass(const std::vector<Triangle>& triangles, bool closed_and_oriented, double diagonal)
{
  // Relative to a corner near the mesh, so that a mesh far from the origin keeps its digits.
  const Vector3d reference = triangles.front()[0];
  double volume = 0.0, area = 0.0;
  Vector3d volume_moment = Vector3d::Zero(), area_moment = Vector3d::Zero(),
           corner_sum = Vector3d::Zero();
  for (const Triangle& triangle : triangles) {
    const Vector3d a = triangle[0] - reference, b = triangle[1] - reference,
                   c = triangle[2] - reference;
    const double signed_volume = a.dot(b.cross(c)) / 6.0;
    volume += signed_volume;
    volume_moment += signed_volume * (a + b + c) / 4.0;
    const double triangle_area = 0.5 * (b - a).cross(c - a).norm();
    area += triangle_area;
    area_moment += triangle_area * (a + b + c) / 3.0;
    corner_sum += a + b + c;
  }
  Vector3d centre;
  if (closed_and_oriented && std::abs(volume) > 1e-6 * area * diagonal)
    centre = volume_moment / volume;
  else if (area > 0.0)
    centre = area_moment / area;
  else
    centre = corner_sum / (3.0 * static_cast<double>(triangles.size()));
  return (centre + reference).cast<float>();
}

/** Whether every edge is shared by exactly two triangles (closed), and, if so, whether they run
 * it in opposite directions (consistently wound). Triangles with a repeated index are skipped. */
std::pair<bool, bool>
edgeTopology(const std::vector<Eigen::Vector3i>& triangles)
{
  // Key: the edge's smaller index in the high bits; the low bit says which way it was run.
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * triangles.size());
  for (const auto& t : triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
      continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = static_cast<std::uint32_t>(t[k]);
      const std::uint64_t b = static_cast<std::uint32_t>(t[(k + 1) % 3]);
      edges.push_back(a < b ? ((a << 32 | b) << 1) : ((b << 32 | a) << 1 | 1u));
    }
  }
  if (edges.empty())
    return {false, false};
  std::sort(edges.begin(), edges.end());
  bool oriented = true;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && (edges[j] >> 1) == (edges[i] >> 1))
      ++j;
    if (j - i != 2)
      return {false, false};
    oriented = oriented && (edges[i] & 1u) != (edges[i + 1] & 1u);
    i = j;
  }
  return {true, oriented};
}

/** One swept gripper part for the collision check. */
struct SweptPart
{
  const char* name;
  Box box;         ///< grasp frame, sides shrunk by the collision tolerance
  double leading;  ///< x of the part's front face at the grasp pose
  /** The smallest x of the mesh inside the box: the part's penetration is leading - first_x. */
  double first_x = std::numeric_limits<double>::infinity();
  double depth = 0.0;
  bool touched = false;  ///< some triangle reaches into the box
  bool inside = false;   ///< no triangle reaches in and the box lies inside the closed mesh

  SweptPart(const char* name_, const Box& box_, double leading_)
    : name(name_), box(box_), leading(leading_)
  {}
};

/** A piece of a triangle inside a finger's closing box. */
struct ContactPiece
{
  Polygon polygon;
  Vector3d normal;      ///< the triangle's (unnormalised) right-hand normal
  double first_travel;  ///< how far the finger closes before it meets this piece
};

/** What one finger's closing box holds. */
struct ClosingPath
{
  const char* name;
  Box box;
  double start_y;  ///< the pad's y when open
  double motion;   ///< +1: closes along +y, -1: along -y
  std::vector<ContactPiece> pieces;
  double first_travel = std::numeric_limits<double>::infinity();

  ClosingPath(const char* name_, const Box& box_, double start_y_, double motion_)
    : name(name_), box(box_), start_y(start_y_), motion(motion_)
  {}

  double
  travel(double y) const
  {
    return motion * (y - start_y);
  }
};

/** Whether the box, which no triangle reaches into, lies inside the closed mesh. */
bool
insideClosedMesh(const std::vector<Triangle>& triangles, const quality_detail::TriangleTree& tree,
                 const Vector3d& mesh_lo, const Vector3d& mesh_hi, const Box& box,
                 const Eigen::Matrix3d& rotation, const Vector3d& origin)
{
  for (int corner = 0; corner < 8; ++corner) {
    const Vector3d local((corner & 1) ? box.hi.x() : box.lo.x(),
                         (corner & 2) ? box.hi.y() : box.lo.y(),
                         (corner & 4) ? box.hi.z() : box.lo.z());
    const Vector3d world = rotation * local + origin;
    if ((world.array() < mesh_lo.array()).any() || (world.array() > mesh_hi.array()).any())
      return false;
  }
  // Parity of one ray's crossings; a direction no mesh is likely aligned with, so that it
  // practically never grazes an edge or a vertex.
  const Vector3d point = rotation * box.centre() + origin;
  const Vector3d direction = Vector3d(0.5773, 0.6234, 0.5272).normalized();
  int crossings = 0;
  tree.queryRay(point, direction, [&](int i) {
    if (quality_detail::rayCrossesTriangle(point, direction, triangles[i]))
      ++crossings;
  });
  return crossings % 2 == 1;
}

/** The finger's contact: the point it meets first; of several within epsilon of first (a face
 * parallel to the pad, an edge along it, or faces meeting there), the one nearest the closing
 * line through the gripping point. */
bool
findContact(const ClosingPath& path, double epsilon, Vector3d& contact)
{
  double best = std::numeric_limits<double>::infinity();
  for (const ContactPiece& piece : path.pieces) {
    if (piece.first_travel > path.first_travel + epsilon)
      continue;
    // The piece's own first points: a corner, an edge or the whole piece. Taking them rather
    // than a slab of the piece keeps the contact on the feature, not drifted along a facet.
    Polygon front;
    for (int k = 0; k < piece.polygon.size; ++k)
      if (path.travel(piece.polygon.points[k].y()) <= piece.first_travel + epsilon)
        front.points[front.size++] = piece.polygon.points[k];
    Vector3d point = Vector3d::Zero();
    double distance = 0.0;
    if (quality_detail::closestPointToAxis1(front, piece.normal, point, distance) &&
        distance < best) {
      best = distance;
      contact = point;
    }
  }
  return std::isfinite(best);
}

/** Every triangle through the contact adds its normal turned to face the finger (meshes from the
 * wild are wound either way), weighted by how squarely it faces the finger: a tessellated curved
 * surface then gives its smooth normal, and a face edge-on to the closing adds nothing. */
Vector3d
contactNormal(const ClosingPath& path, const Vector3d& contact,
              const std::vector<Triangle>& near_triangles, double epsilon)
{
  const Vector3d facing(0.0, -path.motion, 0.0);
  Vector3d sum = Vector3d::Zero();
  for (const Triangle& triangle : near_triangles) {
    if ((quality_detail::closestPointOnTriangle(contact, triangle) - contact).norm() > epsilon)
      continue;
    Vector3d n = (triangle[1] - triangle[0]).cross(triangle[2] - triangle[0]);
    if (!(n.norm() > 0.0))
      continue;
    n.normalize();
    if (n.dot(facing) < 0.0)
      n = -n;
    sum += n.dot(facing) * n;
  }
  // Only faces edge-on (a knife edge): the pad's own normal is the contact's.
  return sum.norm() > 1e-12 ? Vector3d(sum.normalized()) : facing;
}

double
finiteOrZero(double value)
{
  return std::isfinite(value) ? value : 0.0;
}
}  // namespace

const GraspCheck&
GraspVerdict::check(const std::string& name) const
{
  for (const auto& c : checks)
    if (c.name == name)
      return c;
  std::string known;
  for (const char* n : kCheckNames)
    known += (known.empty() ? "" : ", ") + std::string(n);
  throw ParameterError("GraspVerdict: no check named \"" + name + "\" (known: " + known + ")");
}

std::vector<std::string>
GraspVerdict::failedChecks() const
{
  std::vector<std::string> failed;
  for (const auto& c : checks)
    if (!c.passed)
      failed.push_back(c.name);
  return failed;
}

GraspQuality::GraspQuality() : GraspQuality(Parameters{}) {}

GraspQuality::GraspQuality(const Parameters& parameters) { setParameters(parameters); }

void
GraspQuality::setParameters(const Parameters& parameters)
{
  validate(parameters, gripper_);
  parameters_ = parameters;
}

void
GraspQuality::setGripper(const GripperModel& gripper)
{
  gripper.validate();
  validate(parameters_, gripper);
  gripper_ = gripper;
}

void
GraspQuality::setMesh(const TriangleMesh& mesh)
{
  const std::string name = getClassName();
  if (mesh.triangles.empty())
    throw InputError(name + ": the mesh has no triangles");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite())
      throw InputError(name + ": mesh vertex " + std::to_string(i) + " is not finite");
  const long long vertex_count = static_cast<long long>(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles[i][k] < 0 || mesh.triangles[i][k] >= vertex_count)
        throw InputError(name + ": mesh triangle " + std::to_string(i) + " indexes vertex " +
                         std::to_string(mesh.triangles[i][k]) + ", but the mesh has " +
                         std::to_string(vertex_count) + " vertices");

  auto data = std::make_shared<MeshData>();
  data->triangles.reserve(mesh.triangles.size());
  data->triangle_lo.reserve(mesh.triangles.size());
  data->triangle_hi.reserve(mesh.triangles.size());
  data->lo.setConstant(std::numeric_limits<double>::infinity());
  data->hi.setConstant(-std::numeric_limits<double>::infinity());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f& a = mesh.vertices[t[0]];
    const Eigen::Vector3f& b = mesh.vertices[t[1]];
    const Eigen::Vector3f& c = mesh.vertices[t[2]];
    data->triangles.push_back({a.cast<double>(), b.cast<double>(), c.cast<double>()});
    data->triangle_lo.push_back(a.cwiseMin(b).cwiseMin(c));
    data->triangle_hi.push_back(a.cwiseMax(b).cwiseMax(c));
    data->lo = data->lo.cwiseMin(data->triangle_lo.back().cast<double>());
    data->hi = data->hi.cwiseMax(data->triangle_hi.back().cast<double>());
  }
  const double diagonal = (data->hi - data->lo).norm();
  const double magnitude = data->lo.cwiseAbs().cwiseMax(data->hi.cwiseAbs()).norm();
  data->epsilon = std::max(1e-6 * std::max(diagonal, magnitude), 1e-12);
  data->tree.build(data->triangle_lo, data->triangle_hi);
  const auto [closed, oriented] = edgeTopology(mesh.triangles);
  data->closed = closed;
  data->centre_of_mass = centreOfMass(data->triangles, closed && oriented, diagonal);
  mesh_ = std::move(data);
}

void
GraspQuality::setScene(const SceneCollisionCheck::ConstPtr& scene, std::optional<int> ignore_owner)
{
  scene_ = scene;
  scene_ignore_owner_ = ignore_owner;
}

GraspCheck
GraspQuality::checkScene(const Grasp& grasp) const
{
  if (!scene_)
    throw InputError(std::string(getClassName()) + ": no scene set (call setScene first)");
  const SceneCollision collision =
      scene_->check(grasp, Eigen::Isometry3f::Identity(), scene_ignore_owner_);
  GraspCheck check;
  check.name = "scene";
  check.passed = !collision.collides;
  check.unit = collision.plane || !collision.collides ? "m" : "points";
  check.value = collision.plane ? collision.depth : static_cast<double>(collision.points);
  if (collision.collides)
    check.detail = collision.describe();
  return check;
}

Eigen::Vector3f
GraspQuality::getCentreOfMass() const
{
  if (!mesh_)
    throw InputError(std::string(getClassName()) + ": no mesh set (call setMesh first)");
  return mesh_->centre_of_mass;
}

GraspVerdict
GraspQuality::evaluate(const Grasp& grasp) const
{
  const std::string name = getClassName();
  if (!mesh_)
    throw InputError(name + ": no mesh set (call setMesh first)");
  if (!grasp.position.allFinite())
    throw InputError(name + ": the grasp's position is not finite");
  if (!grasp.frame.allFinite())
    throw InputError(name + ": the grasp's frame is not finite");
  const float orthonormality =
      (grasp.frame.transpose() * grasp.frame - Eigen::Matrix3f::Identity()).cwiseAbs().maxCoeff();
  if (!(orthonormality <= 1e-3f))
    throw InputError(name + ": the grasp's frame is not orthonormal (R^T R differs from I by " +
                     text(orthonormality) + ")");
  if (!(std::isfinite(grasp.width) && grasp.width >= 0.f))
    throw InputError(name + ": the grasp's width (" + text(grasp.width) +
                     ") must be finite and >= 0");

  const MeshData& mesh = *mesh_;
  const Eigen::Matrix3d rotation = grasp.frame.cast<double>();
  const Vector3d origin = grasp.position.cast<double>();
  const double epsilon = mesh.epsilon;

  // The gripper in the grasp frame (x approach, y closing, z axis).
  const double reach = parameters_.fingertip_reach;
  const double root = reach - gripper_.finger_depth;  // x of the fingers' roots = palm's front
  const double sweep = gripper_.finger_depth + parameters_.approach_margin;
  const double thickness = parameters_.finger_thickness;
  const double half_finger_width = 0.5 * gripper_.finger_width;
  const double tolerance = parameters_.collision_tolerance;
  const double asked_opening = double(grasp.width) + parameters_.opening_clearance;
  const double open = std::min<double>(gripper_.max_opening, asked_opening);

  auto sideShrunk = [tolerance](const Vector3d& lo, const Vector3d& hi) {
    return Box{Vector3d(lo.x(), lo.y() + tolerance, lo.z() + tolerance),
               Vector3d(hi.x(), hi.y() - tolerance, hi.z() - tolerance)};
  };
  std::array<SweptPart, 3> parts = {
      SweptPart{"the finger on the -closing side",
                sideShrunk({root - sweep, -0.5 * open - thickness, -half_finger_width},
                           {reach, -0.5 * open, half_finger_width}),
                reach},
      SweptPart{"the finger on the +closing side",
                sideShrunk({root - sweep, 0.5 * open, -half_finger_width},
                           {reach, 0.5 * open + thickness, half_finger_width}),
                reach},
      SweptPart{"the palm",
                sideShrunk({root - gripper_.palm_depth - sweep, -0.5 * gripper_.palm_width,
                            -0.5 * parameters_.palm_thickness},
                           {root, 0.5 * gripper_.palm_width, 0.5 * parameters_.palm_thickness}),
                root}};
  std::array<ClosingPath, 2> paths = {
      ClosingPath{"the finger on the -closing side",
                  Box{Vector3d(root, -0.5 * asked_opening, -half_finger_width),
                      Vector3d(reach, 0.0, half_finger_width)},
                  -0.5 * asked_opening, 1.0},
      ClosingPath{"the finger on the +closing side",
                  Box{Vector3d(root, 0.0, -half_finger_width),
                      Vector3d(reach, 0.5 * asked_opening, half_finger_width)},
                  0.5 * asked_opening, -1.0}};

  // The tree finds the triangles near each box; each is then tested exactly in the grasp frame.
  const Eigen::Matrix3d to_local = rotation.transpose();
  auto localTriangle = [&](int i) {
    const Triangle& world = mesh.triangles[i];
    return Triangle{to_local * (world[0] - origin), to_local * (world[1] - origin),
                    to_local * (world[2] - origin)};
  };
  auto overlaps = [](const Triangle& triangle, const Box& box) {
    const Vector3d lo = triangle[0].cwiseMin(triangle[1]).cwiseMin(triangle[2]);
    const Vector3d hi = triangle[0].cwiseMax(triangle[1]).cwiseMax(triangle[2]);
    return quality_detail::boundsOverlap(lo, hi, box.lo, box.hi) &&
           quality_detail::triangleOverlapsBox(triangle, box);
  };

  // Only the deepest point counts: the search skips what cannot lie deeper.
  for (SweptPart& part : parts)
    mesh.tree.queryBest(
        part.box, rotation, origin, [](const Vector3d& lo, const Vector3d&) { return lo.x(); },
        [&part] { return part.first_x; },
        [&](int i) {
          const Triangle local = localTriangle(i);
          if (!overlaps(local, part.box))
            return;
          const Polygon inside = quality_detail::clipToBox(local, part.box);
          for (int k = 0; k < inside.size; ++k)
            part.first_x = std::min(part.first_x, inside.points[k].x());
          part.touched = part.touched || inside.size > 0;
        });
  for (SweptPart& part : parts)
    if (part.touched)
      part.depth = std::max(0.0, part.leading - part.first_x);

  // Only the first pieces count: the search skips what the finger meets later.
  for (ClosingPath& path : paths)
    mesh.tree.queryBest(
        path.box, rotation, origin,
        [&path](const Vector3d& lo, const Vector3d& hi) {
          return path.motion > 0.0 ? lo.y() - path.start_y : path.start_y - hi.y();
        },
        [&path, epsilon] { return path.first_travel + epsilon; },
        [&](int i) {
          const Triangle local = localTriangle(i);
          if (!overlaps(local, path.box))
            return;
          ContactPiece piece;
          piece.polygon = quality_detail::clipToBox(local, path.box);
          if (piece.polygon.size == 0)
            return;
          piece.normal = (local[1] - local[0]).cross(local[2] - local[0]);
          piece.first_travel = path.travel(piece.polygon.points[0].y());
          for (int k = 1; k < piece.polygon.size; ++k)
            piece.first_travel =
                std::min(piece.first_travel, path.travel(piece.polygon.points[k].y()));
          path.first_travel = std::min(path.first_travel, piece.first_travel);
          path.pieces.push_back(piece);
        });

  // A part no triangle reaches into is wholly inside or wholly outside; only a closed mesh has
  // an inside.
  if (mesh.closed)
    for (SweptPart& part : parts)
      if (!part.touched &&
          insideClosedMesh(mesh.triangles, mesh.tree, mesh.lo, mesh.hi, part.box, rotation, origin)) {
        part.inside = true;
        part.depth = part.leading - part.box.lo.x();
      }

  GraspVerdict verdict;
  verdict.checks.resize(5);
  for (int k = 0; k < 5; ++k)
    verdict.checks[k].name = kCheckNames[k];
  GraspCheck& collision = verdict.checks[0];
  GraspCheck& contact = verdict.checks[1];
  GraspCheck& width = verdict.checks[2];
  GraspCheck& antipodal = verdict.checks[3];
  GraspCheck& stability = verdict.checks[4];

  // Collision.
  const SweptPart* worst = &parts[0];
  for (const SweptPart& part : parts)
    if (part.depth > worst->depth)
      worst = &part;
  collision.unit = "m";
  collision.value = std::max(0.0, worst->depth);
  collision.passed = collision.value <= tolerance;
  if (!collision.passed)
    collision.detail =
        worst->inside ? std::string(worst->name) + " lies inside the mesh all along its sweep"
                      : std::string(worst->name) + " enters the mesh " + text(collision.value) +
                            " m along the approach (tolerance " + text(tolerance) + " m)";

  // Contacts.
  std::array<Vector3d, 2> local_contacts, local_normals;
  for (int k = 0; k < 2; ++k) {
    verdict.has_contact[k] = findContact(paths[k], epsilon, local_contacts[k]);
    if (verdict.has_contact[k]) {
      const Box around{local_contacts[k].array() - epsilon, local_contacts[k].array() + epsilon};
      std::vector<Triangle> near_triangles;
      mesh.tree.query(around, rotation, origin, [&](int i) {
        const Triangle local = localTriangle(i);
        if (overlaps(local, around))
          near_triangles.push_back(local);
      });
      local_normals[k] = contactNormal(paths[k], local_contacts[k], near_triangles, epsilon);
      verdict.contacts[k] = (rotation * local_contacts[k] + origin).cast<float>();
      verdict.normals[k] = (rotation * local_normals[k]).cast<float>();
    }
  }
  const bool both = verdict.has_contact[0] && verdict.has_contact[1];
  std::string missing;
  if (!verdict.has_contact[0] && !verdict.has_contact[1])
    missing = "neither finger meets the mesh between the open pads and the centre plane";
  else if (!both)
    missing = std::string(paths[verdict.has_contact[0] ? 1 : 0].name) +
              " meets nothing between its open pad and the centre plane";
  contact.unit = "m";
  for (int k = 0; k < 2; ++k)
    if (verdict.has_contact[k])
      contact.value =
          std::max(contact.value, std::hypot(local_contacts[k].x(), local_contacts[k].z()));
  contact.passed = both;
  contact.detail = missing;

  // Width.
  width.unit = "m";
  if (both) {
    width.value = std::max(0.0, local_contacts[1].y() - local_contacts[0].y());
    width.passed = width.value <= double(gripper_.max_opening) + epsilon;
    if (!width.passed)
      width.detail = "the object is " + text(width.value) +
                     " m wide between the contacts, more than max_opening " +
                     text(gripper_.max_opening) + " m";
  }
  else
    width.detail = "not measured: " + missing;

  // Antipodal.
  const double cone_deg = std::atan(double(parameters_.friction_coefficient)) * kRadToDeg;
  antipodal.unit = "deg";
  int worse = -1;
  for (int k = 0; k < 2; ++k) {
    if (!verdict.has_contact[k])
      continue;
    const double cosine =
        std::clamp(local_normals[k].dot(Vector3d(0.0, -paths[k].motion, 0.0)), -1.0, 1.0);
    const double angle = std::acos(cosine) * kRadToDeg;
    if (worse < 0 || angle > antipodal.value) {
      antipodal.value = angle;
      worse = k;
    }
  }
  antipodal.passed = both && antipodal.value <= cone_deg + 1e-9;
  if (!both)
    antipodal.detail = "not measured: " + missing;
  else if (!antipodal.passed)
    antipodal.detail = "the normal at the contact of " + std::string(paths[worse].name) + " is " +
                       text(antipodal.value) + " deg from the closing direction, outside the " +
                       text(cone_deg) + " deg friction cone";

  // Stability: the closing line through the contacts, else through the gripping point.
  Vector3d line_point = Vector3d::Zero(), line_direction = Vector3d::UnitY();
  if (both) {
    line_point = local_contacts[0];
    const Vector3d between = local_contacts[1] - local_contacts[0];
    if (between.norm() > epsilon)
      line_direction = between.normalized();
  }
  const Vector3d centre = to_local * (mesh.centre_of_mass.cast<double>() - origin) - line_point;
  stability.unit = "m";
  stability.value = (centre - centre.dot(line_direction) * line_direction).norm();
  stability.passed = true;

  for (GraspCheck& check : verdict.checks)
    check.value = finiteOrZero(check.value);
  verdict.success = collision.passed && contact.passed && width.passed && antipodal.passed;
  if (scene_) {
    verdict.checks.push_back(checkScene(grasp));
    verdict.success = verdict.success && verdict.checks.back().passed;
  }
  return verdict;
}

}  // namespace pcl_grasp
