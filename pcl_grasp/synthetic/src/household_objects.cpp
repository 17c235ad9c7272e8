#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/synthetic/household_objects.h>
#include <pcl_grasp/synthetic/lathe.h>
#include <pcl_grasp/synthetic/primitives.h>
#include <pcl_grasp/synthetic/torus.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace pcl_grasp
{
namespace synthetic
{
namespace
{
/** Checks one make function's fields; every message starts "<function>: <field> ". */
class FieldCheck
{
public:
  explicit FieldCheck(const char* function) : function_(function) {}

  [[noreturn]] void
  fail(const char* field, const std::string& problem) const
  {
    throw ParameterError(std::string(function_) + ": " + field + " " + problem);
  }

  void
  positive(const char* field, float value) const
  {
    if (!std::isfinite(value) || !(value > 0.f))
      fail(field, "must be a positive finite number, got " + text(value));
  }

  void
  finite(const char* field, float value) const
  {
    if (!std::isfinite(value))
      fail(field, "must be finite, got " + text(value));
  }

  /** value < bound, where bound is another field or an expression of fields named bound_name. */
  void
  less(const char* field, float value, const std::string& bound_name, float bound,
       const std::string& why = "") const
  {
    if (!(value < bound))
      fail(field, "must be less than " + bound_name + " (" + text(bound) + "), got " + text(value) +
                      (why.empty() ? "" : "; " + why));
  }

  void
  count(const char* field, int value, int minimum) const
  {
    if (value < minimum || value > kMaxSegments)
      fail(field, "must be in [" + std::to_string(minimum) + ", " + std::to_string(kMaxSegments) +
                      "], got " + std::to_string(value));
  }

  static std::string
  text(double value)
  {
    std::ostringstream out;
    out << value;
    return out.str();
  }

private:
  const char* function_;
};

using Profile = std::vector<Eigen::Vector2f>;

/** A straight or tapered hollow vessel: outer frustum, rim, inner frustum offset radially by the
 * wall, flat floor. */
TriangleMesh
makeTaperedVessel(const char* function, float top_radius, float bottom_radius, float height,
                  float wall_thickness, float bottom_thickness, int segments)
{
  const FieldCheck check(function);
  check.positive("top_radius", top_radius);
  check.positive("bottom_radius", bottom_radius);
  check.positive("height", height);
  check.positive("wall_thickness", wall_thickness);
  check.less("wall_thickness", wall_thickness, "min(top_radius, bottom_radius)",
             std::min(top_radius, bottom_radius));
  check.positive("bottom_thickness", bottom_thickness);
  check.less("bottom_thickness", bottom_thickness, "height", height);
  check.count("segments", segments, 3);
  const float floor_outer_radius =
      bottom_radius + (top_radius - bottom_radius) * (bottom_thickness / height);
  const Profile profile = {{0.f, 0.f},
                           {bottom_radius, 0.f},
                           {top_radius, height},
                           {top_radius - wall_thickness, height},
                           {floor_outer_radius - wall_thickness, bottom_thickness},
                           {0.f, bottom_thickness}};
  return makeLathe(profile, segments);
}
}  // namespace

TriangleMesh
makeMug(const MugParameters& p)
{
  const FieldCheck check("makeMug");
  check.positive("radius", p.radius);
  check.positive("height", p.height);
  check.positive("wall_thickness", p.wall_thickness);
  check.less("wall_thickness", p.wall_thickness, "radius", p.radius);
  check.positive("bottom_thickness", p.bottom_thickness);
  check.less("bottom_thickness", p.bottom_thickness, "height", p.height);
  check.positive("handle_minor_radius", p.handle_minor_radius);
  check.positive("handle_major_radius", p.handle_major_radius);
  check.less("handle_minor_radius", p.handle_minor_radius, "handle_major_radius",
             p.handle_major_radius, "the handle would close onto the body");
  if (!(p.handle_major_radius > 0.5f * p.wall_thickness))
    check.fail("handle_major_radius", "must exceed half the wall_thickness to reach into the wall");
  check.finite("handle_height", p.handle_height);
  const float handle_reach_z = p.handle_major_radius + p.handle_minor_radius;
  if (p.handle_height - handle_reach_z < 0.f || p.handle_height + handle_reach_z > p.height)
    check.fail("handle_height",
               "(" + FieldCheck::text(p.handle_height) +
                   ") +- handle_major_radius + handle_minor_radius must lie within "
                   "[0, height]: the handle must fit the body's height");
  check.finite("handle_angle_rad", p.handle_angle_rad);
  check.count("segments", p.segments, 3);
  check.count("handle_arc_segments", p.handle_arc_segments, 1);
  check.count("handle_tube_segments", p.handle_tube_segments, 3);

  const float inner_radius = p.radius - p.wall_thickness;
  TriangleMesh mug = makeLathe({{0.f, 0.f},
                                {p.radius, 0.f},
                                {p.radius, p.height},
                                {inner_radius, p.height},
                                {inner_radius, p.bottom_thickness},
                                {0.f, p.bottom_thickness}},
                               p.segments);

  // The arc is centred on the outer wall; past its half circle it goes on until its centre-line is
  // at mid-wall, which buries the end caps in the wall for realistic sizes.
  const double overshoot = std::asin(0.5 * p.wall_thickness / p.handle_major_radius);
  const float half_span = static_cast<float>(0.5 * M_PI + overshoot);
  TriangleMesh handle = makeTorusSegment(p.handle_major_radius, p.handle_minor_radius, -half_span,
                                         half_span, p.handle_arc_segments, p.handle_tube_segments);
  // The torus lies in XY bulging to +X; turn it upright into XZ and move it onto the wall.
  const Eigen::Affine3f pose =
      Eigen::AngleAxisf(p.handle_angle_rad, Eigen::Vector3f::UnitZ()) *
      Eigen::Translation3f(p.radius, 0.f, p.handle_height) *
      Eigen::AngleAxisf(static_cast<float>(0.5 * M_PI), Eigen::Vector3f::UnitX());
  handle.transform(pose);
  mug.append(handle);
  return mug;
}

TriangleMesh
makeCup(const CupParameters& p)
{
  return makeTaperedVessel("makeCup", p.top_radius, p.bottom_radius, p.height, p.wall_thickness,
                           p.bottom_thickness, p.segments);
}

TriangleMesh
makeGlass(const GlassParameters& p)
{
  return makeTaperedVessel("makeGlass", p.top_radius, p.bottom_radius, p.height, p.wall_thickness,
                           p.bottom_thickness, p.segments);
}

TriangleMesh
makeBottle(const BottleParameters& p)
{
  const FieldCheck check("makeBottle");
  check.positive("body_radius", p.body_radius);
  check.positive("body_height", p.body_height);
  check.positive("shoulder_height", p.shoulder_height);
  check.positive("neck_radius", p.neck_radius);
  check.less("neck_radius", p.neck_radius, "body_radius", p.body_radius);
  check.positive("neck_height", p.neck_height);
  check.positive("wall_thickness", p.wall_thickness);
  check.less("wall_thickness", p.wall_thickness, "neck_radius", p.neck_radius);
  check.positive("bottom_thickness", p.bottom_thickness);
  check.less("bottom_thickness", p.bottom_thickness, "body_height", p.body_height);
  check.count("segments", p.segments, 3);
  check.count("shoulder_segments", p.shoulder_segments, 1);

  // The shoulder follows half a cosine wave, so it meets body and neck with a vertical tangent.
  Profile shoulder;  // from the body (k = 0) to the neck (k = shoulder_segments)
  for (int k = 0; k <= p.shoulder_segments; ++k) {
    const double t = static_cast<double>(k) / p.shoulder_segments;
    const float r = k == p.shoulder_segments
                        ? p.neck_radius
                        : static_cast<float>(p.neck_radius + (p.body_radius - p.neck_radius) * 0.5 *
                                                                 (1.0 + std::cos(M_PI * t)));
    shoulder.emplace_back(r, static_cast<float>(p.body_height + t * p.shoulder_height));
  }
  const float top = p.body_height + p.shoulder_height + p.neck_height;
  const Eigen::Vector2f wall(p.wall_thickness, 0.f);

  Profile profile = {{0.f, 0.f}, {p.body_radius, 0.f}};
  profile.insert(profile.end(), shoulder.begin(), shoulder.end());
  profile.emplace_back(p.neck_radius, top);
  profile.emplace_back(p.neck_radius - p.wall_thickness, top);
  for (auto it = shoulder.rbegin(); it != shoulder.rend(); ++it)
    profile.push_back(*it - wall);
  profile.emplace_back(p.body_radius - p.wall_thickness, p.bottom_thickness);
  profile.emplace_back(0.f, p.bottom_thickness);
  return makeLathe(profile, p.segments);
}

TriangleMesh
makeCan(const CanParameters& p)
{
  const FieldCheck check("makeCan");
  check.positive("radius", p.radius);
  check.positive("height", p.height);
  check.count("segments", p.segments, 3);
  return makeLathe({{0.f, 0.f}, {p.radius, 0.f}, {p.radius, p.height}, {0.f, p.height}},
                   p.segments);
}

TriangleMesh
makeBowl(const BowlParameters& p)
{
  const FieldCheck check("makeBowl");
  check.positive("top_radius", p.top_radius);
  check.positive("base_radius", p.base_radius);
  check.less("base_radius", p.base_radius, "top_radius", p.top_radius);
  check.positive("height", p.height);
  const double rt = p.top_radius, rb = p.base_radius, h = p.height;
  if (rt * rt < rb * rb + h * h)
    check.fail("top_radius", "(" + FieldCheck::text(rt) +
                                 ") must satisfy top_radius^2 >= base_radius^2 + height^2 so that "
                                 "the rim is the bowl's widest circle");
  // Outer sphere through the base circle (z = 0) and the rim circle (z = height).
  const double centre_z = (rt * rt - rb * rb + h * h) / (2.0 * h);
  const double outer_sphere = std::sqrt(rb * rb + centre_z * centre_z);
  check.positive("wall_thickness", p.wall_thickness);
  check.less("wall_thickness", p.wall_thickness, "the largest wall that reaches the rim",
             static_cast<float>(outer_sphere - (centre_z - h)));
  check.positive("bottom_thickness", p.bottom_thickness);
  check.less("bottom_thickness", p.bottom_thickness, "height", p.height);
  check.count("segments", p.segments, 3);
  check.count("arc_segments", p.arc_segments, 1);

  const double inner_sphere = outer_sphere - p.wall_thickness;
  const bool flat_floor = p.bottom_thickness > centre_z - inner_sphere;
  const double floor_z = flat_floor ? p.bottom_thickness : centre_z - inner_sphere;
  auto point = [centre_z](double sphere, double polar) {
    return Eigen::Vector2f(static_cast<float>(sphere * std::sin(polar)),
                           static_cast<float>(centre_z - sphere * std::cos(polar)));
  };
  // Polar angles from the sphere's bottom, at the base, the rim and the inner floor.
  const double outer_base = std::atan2(rb, centre_z);
  const double outer_rim = std::atan2(rt, centre_z - h);
  const double inner_rim = std::atan2(
      std::sqrt(inner_sphere * inner_sphere - (centre_z - h) * (centre_z - h)), centre_z - h);
  const double inner_floor =
      flat_floor ? std::atan2(std::sqrt(inner_sphere * inner_sphere -
                                        (centre_z - floor_z) * (centre_z - floor_z)),
                              centre_z - floor_z)
                 : 0.0;

  Profile profile = {{0.f, 0.f}, {p.base_radius, 0.f}};
  for (int k = 1; k < p.arc_segments; ++k)
    profile.push_back(
        point(outer_sphere, outer_base + (outer_rim - outer_base) * k / p.arc_segments));
  profile.emplace_back(p.top_radius, p.height);
  const Eigen::Vector2f inner_top = point(inner_sphere, inner_rim);
  profile.emplace_back(inner_top.x(), p.height);
  for (int k = 1; k < p.arc_segments; ++k)
    profile.push_back(
        point(inner_sphere, inner_rim + (inner_floor - inner_rim) * k / p.arc_segments));
  if (flat_floor) {
    profile.emplace_back(point(inner_sphere, inner_floor).x(), p.bottom_thickness);
    profile.emplace_back(0.f, p.bottom_thickness);
  }
  else {
    profile.emplace_back(0.f, static_cast<float>(floor_z));
  }
  return makeLathe(profile, p.segments);
}

TriangleMesh
makePlate(const PlateParameters& p)
{
  const FieldCheck check("makePlate");
  check.positive("radius", p.radius);
  check.positive("well_radius", p.well_radius);
  check.positive("rim_width", p.rim_width);
  check.less("rim_width", p.rim_width, "radius - well_radius", p.radius - p.well_radius,
             "the rim and the well leave no room for the slope");
  check.positive("thickness", p.thickness);
  check.positive("height", p.height);
  check.less("thickness", p.thickness, "height", p.height);
  check.count("segments", p.segments, 3);
  // The top surface is the bottom one raised by the thickness.
  const float rim_start = p.radius - p.rim_width, rim_low = p.height - p.thickness;
  return makeLathe({{0.f, 0.f},
                    {p.well_radius, 0.f},
                    {rim_start, rim_low},
                    {p.radius, rim_low},
                    {p.radius, p.height},
                    {rim_start, p.height},
                    {p.well_radius, p.thickness},
                    {0.f, p.thickness}},
                   p.segments);
}

TriangleMesh
makeBox(const BoxParameters& p)
{
  return makeBox(p.size_x, p.size_y, p.size_z);
}

namespace
{
struct ObjectKind
{
  const char* kind;
  const char* object_class;
  TriangleMesh (*make)(int segments);  ///< segments > 0 overrides the default
};

template <typename ParametersT>
ParametersT
withSegments(int segments)
{
  ParametersT parameters;
  if (segments > 0)
    parameters.segments = segments;
  return parameters;
}

const std::vector<ObjectKind>&
kindTable()
{
  static const std::vector<ObjectKind> table = {
      {"mug", "mug", [](int s) { return makeMug(withSegments<MugParameters>(s)); }},
      {"cup", "bottle", [](int s) { return makeCup(withSegments<CupParameters>(s)); }},
      {"glass", "bottle", [](int s) { return makeGlass(withSegments<GlassParameters>(s)); }},
      {"bottle", "bottle", [](int s) { return makeBottle(withSegments<BottleParameters>(s)); }},
      {"can", "bottle", [](int s) { return makeCan(withSegments<CanParameters>(s)); }},
      {"bowl", "plate", [](int s) { return makeBowl(withSegments<BowlParameters>(s)); }},
      {"plate", "plate", [](int s) { return makePlate(withSegments<PlateParameters>(s)); }},
      {"box", "other", [](int) { return makeBox(BoxParameters{}); }},
      {"sphere", "other",
       [](int s) {
         return s > 0 ? makeSphere(kDefaultSphereRadius, s, std::max(2, s / 2))
                      : makeSphere(kDefaultSphereRadius);
       }},
      {"cylinder", "other",
       [](int s) {
         return s > 0 ? makeCylinder(kDefaultCylinderRadius, kDefaultCylinderHeight, s)
                      : makeCylinder(kDefaultCylinderRadius, kDefaultCylinderHeight);
       }},
  };
  return table;
}

const ObjectKind&
findKind(const char* function, const std::string& kind)
{
  for (const auto& entry : kindTable())
    if (kind == entry.kind)
      return entry;
  std::string valid;
  for (const auto& entry : kindTable())
    valid += (valid.empty() ? "" : ", ") + std::string(entry.kind);
  throw ParameterError(std::string(function) + ": unknown object kind '" + kind +
                       "'; valid kinds: " + valid);
}
}  // namespace

std::vector<std::string>
objectKinds()
{
  std::vector<std::string> kinds;
  for (const auto& entry : kindTable())
    kinds.emplace_back(entry.kind);
  return kinds;
}

TriangleMesh
makeObject(const std::string& kind, int segments)
{
  const ObjectKind& entry = findKind("makeObject", kind);
  if (segments != 0 && (segments < 3 || segments > kMaxSegments))
    throw ParameterError("makeObject: segments must be 0 (the kind's default) or in [3, " +
                         std::to_string(kMaxSegments) + "], got " + std::to_string(segments));
  return entry.make(segments);
}

std::string
objectClass(const std::string& kind)
{
  return findKind("objectClass", kind).object_class;
}

}  // namespace synthetic
}  // namespace pcl_grasp
