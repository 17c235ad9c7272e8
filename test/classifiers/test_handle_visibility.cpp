#include <pcl_grasp/classifiers/handle_visibility.h>
#include <pcl_grasp/classifiers/object_views.h>
#include <pcl_grasp/classifiers/synthetic_training_set.h>
#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace
{
/** Angle between two directions about +Z, in [0, pi]. */
double
angleBetween(double a, double b)
{
  const double d = std::remainder(a - b, 2.0 * M_PI);
  return std::abs(d);
}

}  // namespace

TEST(HandleVisibility, AMugSeenFromItsHandleSideShowsItAndFromBehindDoesNot)
{
  // The handle points along +X of the mesh; each view turns the mug by yaw_rad and puts the
  // camera at azimuth_rad, so the camera looks at the handle when the two agree.
  const auto mug = pcl_grasp::synthetic::makeMug();
  pcl_grasp::ViewProtocolParameters parameters;
  parameters.partial_views = 40;
  parameters.min_elevation_deg = 15.0;
  parameters.max_elevation_deg = 30.0;  // from above, a handle shows over the rim
  pcl_grasp::ViewReport report;
  const auto views =
      pcl_grasp::makeViews(mug, pcl_grasp::ViewProtocol::partial, parameters, 11, &report);
  const auto visible = pcl_grasp::handleVisibleInViews(mug, views, report.poses);
  ASSERT_EQ(visible.size(), views.size());
  std::size_t front = 0, back = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const double off = angleBetween(report.poses[v].yaw_rad, report.poses[v].azimuth_rad);
    if (off < M_PI / 3) {
      EXPECT_TRUE(visible[v]) << "view " << v << " looks at the handle";
      ++front;
    }
    if (off > 5 * M_PI / 6) {
      EXPECT_FALSE(visible[v]) << "view " << v << " looks at the mug from behind";
      ++back;
    }
  }
  EXPECT_GT(front, 3u);
  EXPECT_GT(back, 3u);
}

TEST(HandleVisibility, AnObjectWithoutAHandleShowsItInEveryView)
{
  const auto glass = pcl_grasp::synthetic::makeObject("glass");
  pcl_grasp::ViewProtocolParameters parameters;
  parameters.partial_views = 6;
  pcl_grasp::ViewReport report;
  const auto views =
      pcl_grasp::makeViews(glass, pcl_grasp::ViewProtocol::partial, parameters, 3, &report);
  for (const bool v : pcl_grasp::handleVisibleInViews(glass, views, report.poses))
    EXPECT_TRUE(v);
}

TEST(HandleVisibility, BadArgumentsAreErrors)
{
  const auto mug = pcl_grasp::synthetic::makeMug();
  std::vector<pcl::PointCloud<pcl::PointXYZ>> views(2);
  std::vector<pcl_grasp::ViewPose> poses(1);
  EXPECT_THROW(pcl_grasp::handleVisibleInViews(mug, views, poses), pcl_grasp::InputError);
  pcl_grasp::HandleVisibilityParameters bad;
  bad.min_seen_fraction = 0.0;
  EXPECT_THROW(pcl_grasp::handleVisibleInViews(mug, {}, {}, bad), pcl_grasp::ParameterError);
}

TEST(SyntheticOtherObjects, FourShapesPerKindAllOtherAndReproducible)
{
  const auto a = pcl_grasp::makeSyntheticOtherObjects(3, 5);
  const auto b = pcl_grasp::makeSyntheticOtherObjects(3, 5);
  ASSERT_EQ(a.size(), 12u);
  std::set<std::string> names;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].label, "other");
    names.insert(a[i].name);
    ASSERT_EQ(a[i].mesh.vertices.size(), b[i].mesh.vertices.size());
    EXPECT_EQ(a[i].mesh.vertices.front(), b[i].mesh.vertices.front());
    Eigen::Vector3f low, high;
    a[i].mesh.getBounds(low, high);
    EXPECT_NEAR(low.z(), 0.f, 1e-5) << a[i].name << " stands on the table";
  }
  EXPECT_EQ(names.size(), 12u);
  EXPECT_THROW(pcl_grasp::makeSyntheticOtherObjects(10001), pcl_grasp::ParameterError);
}
