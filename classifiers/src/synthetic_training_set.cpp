#include <pcl_grasp/classifiers/synthetic_training_set.h>

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/synthetic/household_objects.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace pcl_grasp
{
using namespace synthetic;

std::vector<LabelledMesh>
makeSyntheticTrainingObjects(std::size_t per_kind, unsigned seed)
{
  if (per_kind > 10000)
    throw ParameterError("makeSyntheticTrainingObjects: per_kind must be at most 10000, got " +
                         std::to_string(per_kind));
  std::mt19937_64 random(seed);
  const auto uniform = [&](float lo, float hi) {
    return std::uniform_real_distribution<float>(lo, hi)(random);
  };
  constexpr int kSegments = 48;
  std::vector<LabelledMesh> objects;
  for (std::size_t i = 0; i < per_kind; ++i) {
    const std::string n = std::to_string(i);
    {
      MugParameters p;
      p.radius = uniform(0.03f, 0.055f);
      p.height = uniform(0.07f, 0.13f);
      p.handle_minor_radius = uniform(0.004f, 0.008f);
      p.handle_major_radius = uniform(0.018f, std::min(0.035f, 0.42f * p.height));
      p.handle_height = 0.5f * p.height;
      p.segments = kSegments;
      objects.push_back({"synthetic/mug_" + n, "mug", makeMug(p)});
    }
    {
      CupParameters p;
      p.top_radius = uniform(0.03f, 0.05f);
      p.bottom_radius = p.top_radius * uniform(0.6f, 0.9f);
      p.height = uniform(0.07f, 0.14f);
      p.segments = kSegments;
      objects.push_back({"synthetic/cup_" + n, "bottle", makeCup(p)});
    }
    {
      GlassParameters p;
      p.top_radius = uniform(0.025f, 0.045f);
      p.bottom_radius = p.top_radius * uniform(0.7f, 1.0f);
      p.height = uniform(0.09f, 0.2f);
      p.segments = kSegments;
      objects.push_back({"synthetic/glass_" + n, "bottle", makeGlass(p)});
    }
    {
      BottleParameters p;
      p.body_radius = uniform(0.025f, 0.05f);
      p.body_height = uniform(0.1f, 0.25f);
      p.shoulder_height = uniform(0.02f, 0.06f);
      p.neck_radius = uniform(0.01f, 0.018f);
      p.neck_height = uniform(0.02f, 0.06f);
      p.segments = kSegments;
      objects.push_back({"synthetic/bottle_" + n, "bottle", makeBottle(p)});
    }
    {
      CanParameters p;
      p.radius = uniform(0.025f, 0.1f);
      p.height = uniform(0.05f, 0.25f);
      p.segments = kSegments;
      TriangleMesh can = makeCan(p);
      if (i % 4 == 3)
        can.transform(Eigen::Affine3f(Eigen::AngleAxisf(float(M_PI / 2), Eigen::Vector3f::UnitX())));
      objects.push_back({"synthetic/can_" + n, "bottle", can});
    }
    {
      BowlParameters p;
      p.top_radius = uniform(0.05f, 0.12f);
      p.base_radius = p.top_radius * uniform(0.3f, 0.6f);
      // The rim must stay the widest circle: height^2 <= top^2 - base^2.
      p.height = std::sqrt(p.top_radius * p.top_radius - p.base_radius * p.base_radius) *
                 uniform(0.4f, 0.95f);
      p.segments = kSegments;
      objects.push_back({"synthetic/bowl_" + n, "plate", makeBowl(p)});
    }
    {
      PlateParameters p;
      p.radius = uniform(0.08f, 0.15f);
      p.well_radius = p.radius * uniform(0.55f, 0.7f);
      p.rim_width = p.radius * uniform(0.1f, 0.2f);
      p.height = uniform(0.015f, 0.03f);
      p.segments = kSegments;
      objects.push_back({"synthetic/plate_" + n, "plate", makePlate(p)});
    }
  }
  return objects;
}

std::vector<LabelledMesh>
makeSyntheticOtherObjects(std::size_t per_kind, unsigned seed)
{
  if (per_kind > 10000)
    throw ParameterError("makeSyntheticOtherObjects: per_kind must be at most 10000, got " +
                         std::to_string(per_kind));
  std::mt19937_64 random(seed + 7919);
  const auto uniform = [&](float lo, float hi) {
    return std::uniform_real_distribution<float>(lo, hi)(random);
  };
  const auto scaled = [](TriangleMesh mesh, const Eigen::Vector3f& scale) {
    mesh.transform(Eigen::Affine3f(Eigen::Scaling(scale)));
    return mesh;
  };
  std::vector<LabelledMesh> objects;
  for (std::size_t i = 0; i < per_kind; ++i) {
    const std::string n = std::to_string(i);
    objects.push_back({"synthetic/ball_" + n, "other", makeSphere(uniform(0.02f, 0.08f), 32, 16)});
    // The unit sphere rests on z = 0 (centre at z = 1), so scaling keeps it on the table.
    const Eigen::Vector3f axes(uniform(0.015f, 0.1f), uniform(0.015f, 0.1f), uniform(0.015f, 0.1f));
    objects.push_back(
        {"synthetic/ellipsoid_" + n, "other", scaled(makeSphere(1.f, 32, 16), axes)});
    objects.push_back({"synthetic/box_" + n, "other",
                       makeBox(uniform(0.02f, 0.25f), uniform(0.02f, 0.25f), uniform(0.02f, 0.25f))});
    const float width = uniform(0.015f, 0.05f);
    objects.push_back({"synthetic/bar_" + n, "other",
                       makeBox(width * uniform(3.f, 8.f), width, width * uniform(0.3f, 1.f))});
  }
  return objects;
}

}  // namespace pcl_grasp
