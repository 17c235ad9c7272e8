#pragma once

#include <pcl_grasp/core/triangle_mesh.h>
#include <pcl_grasp/synthetic/lathe.h>

#include <string>
#include <vector>

namespace pcl_grasp
{
namespace synthetic
{
/** Parametric household objects as closed, outward-wound meshes in metres.
 *
 * Every object stands on z = 0 with its body axis on Z. Round objects are surfaces of revolution
 * (makeLathe); vessels are hollow, one closed solid from the outside over the lip down to the
 * inner floor. Wall thicknesses are radial (measured horizontally) unless a field says otherwise.
 * Each make function throws ParameterError naming the field at fault. The defaults are realistic
 * sizes. `segments` always counts the divisions around the Z axis, in [3, kMaxSegments]. */

/** A mug: a straight hollow cylinder with a handle, a torus segment whose centre-line arc is
 * centred on the outer wall at handle_height, bulging out along (cos, sin)(handle_angle_rad).
 * The handle's ends continue into the wall until the centre-line reaches mid-wall, so that the
 * union looks closed; body and handle are two closed parts that share no vertex. */
struct MugParameters
{
  float radius = 0.04f;                ///< outer radius of the body, m
  float height = 0.095f;               ///< m
  float wall_thickness = 0.004f;       ///< m, < radius
  float bottom_thickness = 0.006f;     ///< m, < height
  float handle_major_radius = 0.028f;  ///< radius of the handle's centre-line arc, m
  float handle_minor_radius = 0.006f;  ///< radius of the handle's tube, m, < handle_major_radius
  float handle_height = 0.05f;         ///< height of the arc's centre above the base, m
  float handle_angle_rad = 0.f;        ///< direction of the handle about +Z, from +X, rad
  int segments = 96;
  int handle_arc_segments = 32;   ///< along the handle; even puts its outermost point on a vertex
  int handle_tube_segments = 16;  ///< around the handle's tube
};

/** A tapered hollow vessel (frustum): a disposable cup, wider at the top. */
struct CupParameters
{
  float top_radius = 0.04f;         ///< outer radius at the rim, m
  float bottom_radius = 0.028f;     ///< outer radius at the base, m
  float height = 0.095f;            ///< m
  float wall_thickness = 0.0015f;   ///< m, < both radii
  float bottom_thickness = 0.002f;  ///< m, < height
  int segments = 96;
};

/** A drinking glass: the same shape as a cup, slightly tapered, with a thick base. */
struct GlassParameters
{
  float top_radius = 0.037f;       ///< outer radius at the rim, m
  float bottom_radius = 0.031f;    ///< outer radius at the base, m
  float height = 0.13f;            ///< m
  float wall_thickness = 0.0025f;  ///< m, < both radii
  float bottom_thickness = 0.01f;  ///< m, < height
  int segments = 96;
};

/** A hollow bottle: a cylindrical body, a smooth (cosine) shoulder narrowing to the neck, and a
 * cylindrical neck open at the top. Total height body_height + shoulder_height + neck_height. */
struct BottleParameters
{
  float body_radius = 0.035f;       ///< m
  float body_height = 0.15f;        ///< m, > bottom_thickness
  float shoulder_height = 0.05f;    ///< m
  float neck_radius = 0.0125f;      ///< outer, m, < body_radius
  float neck_height = 0.04f;        ///< m
  float wall_thickness = 0.002f;    ///< m, < neck_radius
  float bottom_thickness = 0.003f;  ///< m
  int segments = 96;
  int shoulder_segments = 12;  ///< profile pieces along the shoulder, >= 1
};

/** A closed drinks can: a solid cylinder (330 ml size). */
struct CanParameters
{
  float radius = 0.033f;  ///< m
  float height = 0.115f;  ///< m
  int segments = 96;
};

/** A bowl: a shell between two concentric spheres, cut flat at the base (z = 0) and at the rim
 * (z = height), with a flat inner floor at bottom_thickness. The outer sphere passes through the
 * base circle and the rim circle; the rim must be the widest circle, i.e.
 * top_radius^2 >= base_radius^2 + height^2. If the inner sphere reaches above bottom_thickness the
 * cavity is the bare sphere (the floor is thicker than asked). */
struct BowlParameters
{
  float top_radius = 0.075f;        ///< outer radius at the rim, m
  float base_radius = 0.035f;       ///< radius of the flat base, m, < top_radius
  float height = 0.06f;             ///< m
  float wall_thickness = 0.004f;    ///< difference of the sphere radii (normal to the wall), m
  float bottom_thickness = 0.005f;  ///< m, < height
  int segments = 96;
  int arc_segments = 16;  ///< profile pieces along each spherical arc, >= 1
};

/** A plate: a sheet of constant (vertical) thickness with a flat well, a conical slope up to the
 * rim, and a flat rim of rim_width at the outer edge. Its volume is pi radius^2 thickness. */
struct PlateParameters
{
  float radius = 0.13f;        ///< outer radius, m
  float well_radius = 0.085f;  ///< radius of the flat centre, m
  float rim_width = 0.025f;    ///< width of the flat rim, m; well_radius + rim_width < radius
  float height = 0.022f;       ///< top of the rim above the base, m, > thickness
  float thickness = 0.004f;    ///< m
  int segments = 96;
};

/** A closed box (a small carton). */
struct BoxParameters
{
  float size_x = 0.06f;  ///< m
  float size_y = 0.1f;   ///< m
  float size_z = 0.16f;  ///< m
};

TriangleMesh makeMug(const MugParameters& parameters = {});
TriangleMesh makeCup(const CupParameters& parameters = {});
TriangleMesh makeGlass(const GlassParameters& parameters = {});
TriangleMesh makeBottle(const BottleParameters& parameters = {});
TriangleMesh makeCan(const CanParameters& parameters = {});
TriangleMesh makeBowl(const BowlParameters& parameters = {});
TriangleMesh makePlate(const PlateParameters& parameters = {});
TriangleMesh makeBox(const BoxParameters& parameters = {});

/** Default sizes of the two plain primitives the factory offers (primitives.h). */
constexpr float kDefaultSphereRadius = 0.035f;    ///< m; a ball
constexpr float kDefaultCylinderRadius = 0.045f;  ///< m; a squat tin
constexpr float kDefaultCylinderHeight = 0.05f;   ///< m

/** The kinds makeObject knows: "mug", "cup", "glass", "bottle", "can", "bowl", "plate", "box",
 * "sphere", "cylinder". */
std::vector<std::string> objectKinds();

/** An object of the given kind with its default parameters. segments overrides the count around
 * the Z axis (0 keeps the kind's default; otherwise in [3, kMaxSegments]; the box has none).
 * Throws ParameterError for an unknown kind (listing the valid ones) or a bad segments. */
TriangleMesh makeObject(const std::string& kind, int segments = 0);

/** The class a kind belongs to for classification: "bottle" (glass, cup, bottle, can), "plate"
 * (bowl, plate), "mug" (mug) or "other" (box, sphere, cylinder). Throws ParameterError for an
 * unknown kind. */
std::string objectClass(const std::string& kind);

}  // namespace synthetic
}  // namespace pcl_grasp
