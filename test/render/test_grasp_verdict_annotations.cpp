#include <pcl_grasp/render/grasp_verdict_annotations.h>

#include <gtest/gtest.h>

namespace
{
pcl_grasp::GraspVerdict
verdict(bool success)
{
  pcl_grasp::GraspVerdict v;
  v.checks = {{"collision", success, success ? 0.0 : 0.005, "m", success ? "" : "the palm hits"},
              {"contact", true, 0.001, "m", ""},
              {"width", true, 0.03, "m", ""},
              {"antipodal", true, 5.0, "deg", ""},
              {"stability", true, 0.002, "m", ""}};
  v.success = success;
  v.contacts = {Eigen::Vector3f(0.f, -0.015f, 0.f), Eigen::Vector3f(0.f, 0.015f, 0.f)};
  v.normals = {-Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitY()};
  v.has_contact = {true, false};
  return v;
}
}  // namespace

TEST(GraspVerdictAnnotations, ContactsAreMappedIntoTheFigureFrame)
{
  const Eigen::Affine3f to_figure(Eigen::Translation3f(0.f, 0.f, 1.f) *
                                  Eigen::AngleAxisf(static_cast<float>(M_PI) / 2.f,
                                                    Eigen::Vector3f::UnitZ()));
  const auto annotations = pcl_grasp::makeGraspVerdictAnnotations(verdict(true), to_figure, 0.02f);
  // Only the contact that was found.
  ASSERT_EQ(annotations.markers.size(), 1u);
  EXPECT_TRUE(annotations.markers[0].position.isApprox(Eigen::Vector3f(0.015f, 0.f, 1.f)));
  EXPECT_TRUE(annotations.markers[0].direction.isApprox(Eigen::Vector3f(0.02f, 0.f, 0.f)));
  EXPECT_EQ(annotations.markers[0].label, "c0");
  ASSERT_GE(annotations.caption_lines.size(), 2u);
  EXPECT_EQ(annotations.caption_lines[0].text, "check: success");
  EXPECT_EQ(annotations.caption_lines[0].colour, pcl_grasp::palette::kSuccess);
  EXPECT_NE(annotations.caption_lines[1].text.find("antipodal 5.0 deg"), std::string::npos);
  EXPECT_NE(annotations.caption_lines[1].text.find("width 30.0 mm"), std::string::npos);
}

TEST(GraspVerdictAnnotations, FailureNamesTheFailedChecksAndWhy)
{
  const auto annotations = pcl_grasp::makeGraspVerdictAnnotations(verdict(false));
  ASSERT_EQ(annotations.caption_lines.size(), 3u);
  EXPECT_EQ(annotations.caption_lines[0].text, "check: failed: collision");
  EXPECT_EQ(annotations.caption_lines[0].colour, pcl_grasp::palette::kFailure);
  EXPECT_NE(annotations.caption_lines[1].text.find("collision 5.0 mm (failed)"), std::string::npos);
  EXPECT_EQ(annotations.caption_lines[2].text, "collision: the palm hits");
}
