#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/synthetic/primitives.h>

#include <gtest/gtest.h>

#include "mesh_checks.h"

#include <cmath>

using mesh_checks::isWatertight;
using mesh_checks::signedVolume;

TEST(Primitives, BoxIsClosedWithExactVolumeAndArea)
{
  const auto box = pcl_grasp::synthetic::makeBox(0.1f, 0.2f, 0.3f);
  EXPECT_TRUE(isWatertight(box));
  EXPECT_NEAR(signedVolume(box), 0.1 * 0.2 * 0.3, 1e-9);
  EXPECT_NEAR(box.surfaceArea(), 2 * (0.1 * 0.2 + 0.1 * 0.3 + 0.2 * 0.3), 1e-7);
  Eigen::Vector3f lo, hi;
  box.getBounds(lo, hi);
  EXPECT_FLOAT_EQ(lo.z(), 0.f);
  EXPECT_FLOAT_EQ(hi.z(), 0.3f);
}

TEST(Primitives, SphereApproachesAnalyticVolume)
{
  const float r = 0.05f;
  const auto sphere = pcl_grasp::synthetic::makeSphere(r, 96, 48);
  EXPECT_TRUE(isWatertight(sphere));
  EXPECT_NEAR(signedVolume(sphere), 4.0 / 3.0 * M_PI * r * r * r, 0.01 * 4.0 / 3.0 * M_PI * r * r * r);
}

TEST(Primitives, CylinderApproachesAnalyticVolume)
{
  const auto cyl = pcl_grasp::synthetic::makeCylinder(0.04f, 0.12f, 128);
  EXPECT_TRUE(isWatertight(cyl));
  EXPECT_NEAR(signedVolume(cyl), M_PI * 0.04 * 0.04 * 0.12, 0.005 * M_PI * 0.04 * 0.04 * 0.12);
}

TEST(Primitives, NonPositiveSizeIsAParameterError)
{
  EXPECT_THROW(pcl_grasp::synthetic::makeBox(0.f, 1.f, 1.f), pcl_grasp::ParameterError);
  EXPECT_THROW(pcl_grasp::synthetic::makeSphere(-1.f), pcl_grasp::ParameterError);
  EXPECT_THROW(pcl_grasp::synthetic::makeCylinder(1.f, NAN), pcl_grasp::ParameterError);
}
