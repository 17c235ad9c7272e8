#include <pcl_grasp/render/grasp_verdict_annotations.h>

#include <cstdio>
#include <string>

namespace pcl_grasp
{
FigureAnnotations
makeGraspVerdictAnnotations(const GraspVerdict& verdict, const Eigen::Affine3f& to_figure,
                            float normal_length_m)
{
  FigureAnnotations annotations;
  annotations.legend = "contacts c0, c1 and normals";
  for (std::size_t i = 0; i < 2; ++i) {
    if (!verdict.has_contact[i])
      continue;
    FigureMarker marker;
    marker.position = to_figure * verdict.contacts[i];
    marker.colour = palette::kContact;
    marker.label = "c" + std::to_string(i);
    const Eigen::Vector3f normal = to_figure.linear() * verdict.normals[i];
    if (normal.allFinite() && normal.norm() > 0.f)
      marker.direction = normal_length_m * normal.normalized();
    annotations.markers.push_back(marker);
  }

  std::string failed;
  for (const auto& name : verdict.failedChecks())
    failed += (failed.empty() ? "" : ", ") + name;
  if (verdict.success)
    annotations.caption_lines.push_back({"check: success", palette::kSuccess});
  else
    annotations.caption_lines.push_back(
        {"check: failed: " + (failed.empty() ? std::string("-") : failed), palette::kFailure});

  std::string values;
  std::string detail;
  for (const auto& check : verdict.checks) {
    char text[128];
    if (check.unit == "m")
      std::snprintf(text, sizeof(text), "%s %.1f mm", check.name.c_str(), 1000.0 * check.value);
    else
      std::snprintf(text, sizeof(text), "%s %.1f %s", check.name.c_str(), check.value,
                    check.unit.c_str());
    values += (values.empty() ? "" : "   ") + std::string(text) + (check.passed ? "" : " (failed)");
    if (!check.passed && detail.empty() && !check.detail.empty())
      detail = check.name + ": " + check.detail;
  }
  if (!values.empty())
    annotations.caption_lines.push_back(
        {values, verdict.success ? palette::kText : palette::kFailure});
  if (!detail.empty())
    annotations.caption_lines.push_back({detail, palette::kFailure});
  return annotations;
}

}  // namespace pcl_grasp
