#include "mesh_checks.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

using mesh_checks::connectedParts;
using mesh_checks::hasDegenerateTriangle;
using mesh_checks::isWatertight;
using mesh_checks::polygonFactor;
using mesh_checks::signedVolume;
namespace syn = pcl_grasp::synthetic;

namespace
{
struct Bounds
{
  Eigen::Vector3f min, max;
};

Bounds
boundsOf(const pcl_grasp::TriangleMesh& mesh)
{
  Bounds b;
  mesh.getBounds(b.min, b.max);
  return b;
}

/** Volume of the frustum between radii r0 (bottom) and r1 (top) over height h. */
double
frustumVolume(double r0, double r1, double h)
{
  return M_PI * h / 3.0 * (r0 * r0 + r0 * r1 + r1 * r1);
}

/** pi * integral over [z0, z1] of (R^2 - (z - c)^2) dz: a zone of the sphere of radius R at height
 * c. */
double
sphereZoneVolume(double radius, double centre_z, double z0, double z1)
{
  auto primitive = [&](double z) { return radius * radius * z - std::pow(z - centre_z, 3) / 3.0; };
  return M_PI * (primitive(z1) - primitive(z0));
}

/** Expects a ParameterError whose message starts "<function>: <field> ". */
void
expectFieldError(const std::function<void()>& make, const std::string& function,
                 const std::string& field)
{
  try {
    make();
    ADD_FAILURE() << "no ParameterError for " << function << " " << field;
  }
  catch (const pcl_grasp::ParameterError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(function + ": " + field + " ", 0), 0u) << e.what();
  }
}

/** The mug split as (body, handle): the handle is the part with the smaller volume. */
std::pair<pcl_grasp::TriangleMesh, pcl_grasp::TriangleMesh>
mugParts(const syn::MugParameters& parameters)
{
  auto parts = connectedParts(syn::makeMug(parameters));
  EXPECT_EQ(parts.size(), 2u);
  if (parts.size() != 2)
    return {};
  if (signedVolume(parts[0]) < signedVolume(parts[1]))
    std::swap(parts[0], parts[1]);
  return {parts[0], parts[1]};
}

/** Material volume of a tapered cup or glass (a frustum with a frustum-shaped cavity above its floor),
 * for the lathe's n-gon cross-section. */
template <typename TaperedParameters>
double
hollowFrustumVolume(const TaperedParameters& p)
{
  const double floor_outer =
      p.bottom_radius + (p.top_radius - p.bottom_radius) * p.bottom_thickness / p.height;
  const double material =
      frustumVolume(p.bottom_radius, p.top_radius, p.height) -
      frustumVolume(floor_outer - p.wall_thickness, p.top_radius - p.wall_thickness,
                    p.height - p.bottom_thickness);
  return polygonFactor(p.segments) * material;
}
}  // namespace

TEST(HouseholdObjects, EveryKindIsClosedStandsOnTheTableAndHasVolume)
{
  for (const auto& kind : syn::objectKinds()) {
    SCOPED_TRACE(kind);
    const auto mesh = syn::makeObject(kind);
    EXPECT_TRUE(isWatertight(mesh));
    EXPECT_FALSE(hasDegenerateTriangle(mesh));
    EXPECT_GT(signedVolume(mesh), 0.0);
    const Bounds b = boundsOf(mesh);
    EXPECT_NEAR(b.min.z(), 0.f, 1e-7f);
    if (kind != "mug") {  // the handle makes the mug asymmetric in x
      EXPECT_NEAR(b.min.x() + b.max.x(), 0.f, 1e-6f);
      EXPECT_NEAR(b.min.y() + b.max.y(), 0.f, 1e-6f);
    }
  }
}

TEST(HouseholdObjects, CanIsACylinder)
{
  syn::CanParameters p;
  const auto can = syn::makeCan(p);
  const double expected = polygonFactor(p.segments) * M_PI * p.radius * p.radius * p.height;
  EXPECT_NEAR(signedVolume(can), expected, 1e-5 * expected);
  const Bounds b = boundsOf(can);
  EXPECT_FLOAT_EQ(b.max.x(), p.radius);
  EXPECT_FLOAT_EQ(b.max.z(), p.height);
}

TEST(HouseholdObjects, CupIsAHollowFrustum)
{
  syn::CupParameters p;
  const double expected = hollowFrustumVolume(p);
  const auto cup = syn::makeCup(p);
  EXPECT_NEAR(signedVolume(cup), expected, 1e-4 * expected);
  const Bounds b = boundsOf(cup);
  EXPECT_FLOAT_EQ(b.max.x(), p.top_radius);
  EXPECT_FLOAT_EQ(b.max.z(), p.height);
}

TEST(HouseholdObjects, GlassIsAHollowFrustumWithAThickBase)
{
  syn::GlassParameters p;
  const double expected = hollowFrustumVolume(p);
  const auto glass = syn::makeGlass(p);
  EXPECT_NEAR(signedVolume(glass), expected, 1e-4 * expected);
  EXPECT_FLOAT_EQ(boundsOf(glass).max.z(), p.height);
}

TEST(HouseholdObjects, BottleHasBodyShoulderAndOpenNeck)
{
  syn::BottleParameters p;
  const double R = p.body_radius, rn = p.neck_radius, w = p.wall_thickness;
  // Inner wall = outer wall moved in by w, so the shell is pi * integral of (2 r w - w^2) dz; the
  // sampled cosine shoulder averages r to (R + rn) / 2 exactly (the samples are symmetric).
  const double material =
      M_PI * (R * R * p.body_height - (R - w) * (R - w) * (p.body_height - p.bottom_thickness) +
              w * p.shoulder_height * (R + rn - w) + p.neck_height * w * (2 * rn - w));
  const double expected = polygonFactor(p.segments) * material;
  const auto bottle = syn::makeBottle(p);
  EXPECT_NEAR(signedVolume(bottle), expected, 1e-4 * expected);
  const Bounds b = boundsOf(bottle);
  EXPECT_FLOAT_EQ(b.max.x(), p.body_radius);
  EXPECT_FLOAT_EQ(b.max.z(), p.body_height + p.shoulder_height + p.neck_height);
  // The neck is open: no vertex on the axis at the top.
  for (const auto& v : bottle.vertices)
    if (v.z() > p.body_height + p.shoulder_height)
      EXPECT_GT(std::hypot(v.x(), v.y()), rn - w - 1e-6f);
}

TEST(HouseholdObjects, BowlIsASphericalShellWithAFlatFloor)
{
  syn::BowlParameters p;
  p.segments = 256;
  p.arc_segments = 64;
  const double rt = p.top_radius, rb = p.base_radius, h = p.height;
  const double c = (rt * rt - rb * rb + h * h) / (2 * h);  // the sphere through both circles
  const double outer = std::sqrt(rb * rb + c * c), inner = outer - p.wall_thickness;
  ASSERT_GT(p.bottom_thickness, c - inner);  // the defaults have a flat floor
  const double expected =
      sphereZoneVolume(outer, c, 0.0, h) - sphereZoneVolume(inner, c, p.bottom_thickness, h);
  const auto bowl = syn::makeBowl(p);
  EXPECT_TRUE(isWatertight(bowl));
  EXPECT_NEAR(signedVolume(bowl), expected, 5e-3 * expected);
  const Bounds b = boundsOf(bowl);
  EXPECT_FLOAT_EQ(b.max.x(), p.top_radius);
  EXPECT_FLOAT_EQ(b.max.z(), p.height);
}

TEST(HouseholdObjects, BowlWithAThickBottomHasASphericalCavity)
{
  syn::BowlParameters p;
  p.segments = 256;
  p.arc_segments = 64;
  p.wall_thickness = 0.012f;
  p.bottom_thickness = 0.001f;
  const double rt = p.top_radius, rb = p.base_radius, h = p.height;
  const double c = (rt * rt - rb * rb + h * h) / (2 * h);
  const double outer = std::sqrt(rb * rb + c * c), inner = outer - p.wall_thickness;
  ASSERT_LT(p.bottom_thickness, c - inner);
  const double expected =
      sphereZoneVolume(outer, c, 0.0, h) - sphereZoneVolume(inner, c, c - inner, h);
  const auto bowl = syn::makeBowl(p);
  EXPECT_TRUE(isWatertight(bowl));
  EXPECT_FALSE(hasDegenerateTriangle(bowl));
  EXPECT_NEAR(signedVolume(bowl), expected, 5e-3 * expected);
}

TEST(HouseholdObjects, PlateVolumeIsRadiusSquaredTimesThickness)
{
  syn::PlateParameters p;
  const auto plate = syn::makePlate(p);
  const double expected = polygonFactor(p.segments) * M_PI * p.radius * p.radius * p.thickness;
  EXPECT_NEAR(signedVolume(plate), expected, 1e-4 * expected);
  const Bounds b = boundsOf(plate);
  EXPECT_FLOAT_EQ(b.max.x(), p.radius);
  EXPECT_FLOAT_EQ(b.max.z(), p.height);
}

TEST(HouseholdObjects, BoxMatchesItsSizes)
{
  syn::BoxParameters p;
  const auto box = syn::makeBox(p);
  EXPECT_NEAR(signedVolume(box), double(p.size_x) * p.size_y * p.size_z, 1e-9);
  const Bounds b = boundsOf(box);
  EXPECT_FLOAT_EQ(b.max.x() - b.min.x(), p.size_x);
  EXPECT_FLOAT_EQ(b.max.y() - b.min.y(), p.size_y);
  EXPECT_FLOAT_EQ(b.max.z(), p.size_z);
}

TEST(HouseholdObjects, MugIsTwoClosedParts)
{
  const auto parts = connectedParts(syn::makeMug());
  ASSERT_EQ(parts.size(), 2u);
  for (const auto& part : parts) {
    EXPECT_TRUE(isWatertight(part));
    EXPECT_GT(signedVolume(part), 0.0);
  }
}

TEST(HouseholdObjects, MugBodyIsAHollowCylinder)
{
  syn::MugParameters p;
  const auto [body, handle] = mugParts(p);
  const double R = p.radius, r = p.radius - p.wall_thickness;
  const double expected = polygonFactor(p.segments) * M_PI *
                          (R * R * p.height - r * r * (p.height - p.bottom_thickness));
  EXPECT_NEAR(signedVolume(body), expected, 1e-4 * expected);
  const Bounds b = boundsOf(body);
  EXPECT_FLOAT_EQ(b.max.x(), p.radius);
  EXPECT_FLOAT_EQ(b.max.z(), p.height);
}

TEST(HouseholdObjects, MugHandleIsATorusSegmentReachingAlongPlusX)
{
  syn::MugParameters p;
  const auto [body, handle] = mugParts(p);
  const double span = M_PI + 2.0 * std::asin(0.5 * p.wall_thickness / p.handle_major_radius);
  const int arc = p.handle_arc_segments, tube = p.handle_tube_segments;
  const double expected = arc * std::sin(span / arc) * p.handle_major_radius * 0.5 * tube *
                          p.handle_minor_radius * p.handle_minor_radius *
                          std::sin(2.0 * M_PI / tube);
  EXPECT_NEAR(signedVolume(handle), expected, 1e-3 * expected);
  const Bounds b = boundsOf(handle);
  EXPECT_NEAR(b.max.x(), p.radius + p.handle_major_radius + p.handle_minor_radius, 1e-6f);
  // The top and bottom of the arc fall between two rings: lower by at most the chord's sagitta.
  const float half_height = p.handle_major_radius + p.handle_minor_radius;
  const float sagitta = half_height * static_cast<float>(1.0 - std::cos(0.5 * span / arc));
  EXPECT_LE(b.max.z(), p.handle_height + half_height + 1e-6f);
  EXPECT_GE(b.max.z(), p.handle_height + half_height - sagitta);
  EXPECT_GE(b.min.z(), p.handle_height - half_height - 1e-6f);
  EXPECT_LE(b.min.z(), p.handle_height - half_height + sagitta);
  EXPECT_NEAR(b.max.y(), p.handle_minor_radius, 1e-6f);
  EXPECT_NEAR(b.min.y(), -p.handle_minor_radius, 1e-6f);
  EXPECT_NEAR(boundsOf(syn::makeMug(p)).max.x(), b.max.x(), 1e-7f);
}

TEST(HouseholdObjects, MugHandleEndsAreBuriedInTheWallNotInTheCavity)
{
  syn::MugParameters p;
  const auto [body, handle] = mugParts(p);
  int inside_outer_wall = 0;
  for (const auto& v : handle.vertices) {
    const float r = std::hypot(v.x(), v.y());
    if (r < p.radius) {
      ++inside_outer_wall;
      EXPECT_GT(r, p.radius - p.wall_thickness);
    }
  }
  EXPECT_GT(inside_outer_wall, 0);  // the ends do go into the wall
}

TEST(HouseholdObjects, MugHandleAngleTurnsTheHandleAboutZ)
{
  syn::MugParameters p;
  p.handle_angle_rad = static_cast<float>(0.5 * M_PI);
  const auto [body, handle] = mugParts(p);
  const Bounds b = boundsOf(handle);
  const float reach = p.radius + p.handle_major_radius + p.handle_minor_radius;
  EXPECT_NEAR(b.max.y(), reach, 1e-5f);
  EXPECT_NEAR(b.max.x(), p.handle_minor_radius, 1e-5f);
  EXPECT_NEAR(b.min.x(), -p.handle_minor_radius, 1e-5f);
  EXPECT_NEAR(boundsOf(body).max.x(), p.radius, 1e-7f);  // the body is not moved
}

TEST(HouseholdObjects, BadMugParametersNameTheField)
{
  auto mug = [](auto change) {
    return [change]() {
      syn::MugParameters p;
      change(p);
      syn::makeMug(p);
    };
  };
  expectFieldError(mug([](auto& p) { p.wall_thickness = 0.05f; }), "makeMug", "wall_thickness");
  expectFieldError(mug([](auto& p) { p.radius = -1.f; }), "makeMug", "radius");
  expectFieldError(mug([](auto& p) { p.bottom_thickness = 0.2f; }), "makeMug", "bottom_thickness");
  expectFieldError(mug([](auto& p) { p.handle_minor_radius = 0.03f; }), "makeMug",
                   "handle_minor_radius");
  expectFieldError(mug([](auto& p) { p.handle_height = 0.08f; }), "makeMug", "handle_height");
  expectFieldError(mug([](auto& p) { p.handle_height = 0.02f; }), "makeMug", "handle_height");
  expectFieldError(mug([](auto& p) { p.handle_angle_rad = NAN; }), "makeMug", "handle_angle_rad");
  expectFieldError(mug([](auto& p) { p.segments = 2; }), "makeMug", "segments");
  expectFieldError(mug([](auto& p) { p.handle_tube_segments = 1 << 20; }), "makeMug",
                   "handle_tube_segments");
}

TEST(HouseholdObjects, BadParametersOfTheOtherKindsNameTheField)
{
  {
    syn::CupParameters p;
    p.wall_thickness = p.bottom_radius;
    expectFieldError([&] { syn::makeCup(p); }, "makeCup", "wall_thickness");
  }
  {
    syn::GlassParameters p;
    p.bottom_thickness = p.height;
    expectFieldError([&] { syn::makeGlass(p); }, "makeGlass", "bottom_thickness");
  }
  {
    syn::BottleParameters p;
    p.neck_radius = p.body_radius;
    expectFieldError([&] { syn::makeBottle(p); }, "makeBottle", "neck_radius");
  }
  {
    syn::BottleParameters p;
    p.wall_thickness = p.neck_radius;
    expectFieldError([&] { syn::makeBottle(p); }, "makeBottle", "wall_thickness");
  }
  {
    syn::CanParameters p;
    p.height = 0.f;
    expectFieldError([&] { syn::makeCan(p); }, "makeCan", "height");
  }
  {
    syn::BowlParameters p;
    p.height = p.top_radius;  // deeper than a hemisphere: the rim is no longer the widest circle
    expectFieldError([&] { syn::makeBowl(p); }, "makeBowl", "top_radius");
  }
  {
    syn::BowlParameters p;
    p.wall_thickness = 0.07f;
    expectFieldError([&] { syn::makeBowl(p); }, "makeBowl", "wall_thickness");
  }
  {
    syn::PlateParameters p;
    p.rim_width = p.radius - p.well_radius;
    expectFieldError([&] { syn::makePlate(p); }, "makePlate", "rim_width");
  }
  {
    syn::PlateParameters p;
    p.thickness = p.height;
    expectFieldError([&] { syn::makePlate(p); }, "makePlate", "thickness");
  }
  {
    syn::BoxParameters p;
    p.size_y = -0.1f;
    expectFieldError([&] { syn::makeBox(p); }, "makeBox", "size_y");
  }
}

TEST(ObjectFactory, MakesEachKindWithItsDefaults)
{
  EXPECT_EQ(syn::objectKinds(),
            (std::vector<std::string>{"mug", "cup", "glass", "bottle", "can", "bowl", "plate",
                                      "box", "sphere", "cylinder"}));
  EXPECT_EQ(syn::makeObject("mug").vertices, syn::makeMug().vertices);
  EXPECT_EQ(syn::makeObject("plate").vertices, syn::makePlate().vertices);
  const Bounds sphere = boundsOf(syn::makeObject("sphere"));
  EXPECT_NEAR(sphere.max.z(), 2.f * syn::kDefaultSphereRadius, 1e-6f);
  const Bounds cylinder = boundsOf(syn::makeObject("cylinder"));
  EXPECT_NEAR(cylinder.max.z(), syn::kDefaultCylinderHeight, 1e-6f);
  EXPECT_NEAR(cylinder.max.x(), syn::kDefaultCylinderRadius, 1e-6f);
}

TEST(ObjectFactory, SegmentsOverrideTheCountAroundTheAxis)
{
  syn::CanParameters p;
  p.segments = 10;
  EXPECT_EQ(syn::makeObject("can", 10).vertices, syn::makeCan(p).vertices);
  EXPECT_EQ(syn::makeObject("box", 10).vertices.size(), 8u);
  EXPECT_THROW(syn::makeObject("can", 2), pcl_grasp::ParameterError);
  EXPECT_THROW(syn::makeObject("sphere", -5), pcl_grasp::ParameterError);
  EXPECT_THROW(syn::makeObject("cylinder", syn::kMaxSegments + 1), pcl_grasp::ParameterError);
}

TEST(ObjectFactory, UnknownKindListsTheValidOnes)
{
  try {
    syn::makeObject("teapot");
    FAIL() << "no ParameterError";
  }
  catch (const pcl_grasp::ParameterError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'teapot'"), std::string::npos) << message;
    for (const auto& kind : syn::objectKinds())
      EXPECT_NE(message.find(kind), std::string::npos) << kind;
  }
  EXPECT_THROW(syn::objectClass("teapot"), pcl_grasp::ParameterError);
}

TEST(ObjectFactory, EachKindBelongsToItsClass)
{
  for (const char* kind : {"glass", "cup", "bottle", "can"})
    EXPECT_EQ(syn::objectClass(kind), "bottle") << kind;
  for (const char* kind : {"bowl", "plate"})
    EXPECT_EQ(syn::objectClass(kind), "plate") << kind;
  EXPECT_EQ(syn::objectClass("mug"), "mug");
  for (const char* kind : {"box", "sphere", "cylinder"})
    EXPECT_EQ(syn::objectClass(kind), "other") << kind;
}
