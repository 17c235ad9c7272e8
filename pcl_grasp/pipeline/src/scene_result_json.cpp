#include <pcl_grasp/io/json_writer.h>
#include <pcl_grasp/pipeline/scene_result_json.h>

namespace pcl_grasp
{
namespace
{
using io::jsonBool;
using io::jsonNumber;
using io::jsonString;

std::string
vectorJson(const Eigen::Vector3f& v)
{
  return "[" + jsonNumber(v.x()) + "," + jsonNumber(v.y()) + "," + jsonNumber(v.z()) + "]";
}

std::string
stringsJson(const std::vector<std::string>& values)
{
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    out += (i ? "," : "") + jsonString(values[i]);
  return out + "]";
}

std::string
timingsJson(const std::vector<std::pair<std::string, double>>& timings)
{
  std::string out = "{";
  for (std::size_t i = 0; i < timings.size(); ++i)
    out += (i ? "," : "") + jsonString(timings[i].first) + ":" + jsonNumber(timings[i].second, 4);
  return out + "}";
}

std::string
objectJson(const SceneObjectResult& object, bool with_indices)
{
  std::string out = "{\"id\":" + std::to_string(object.id) +
                    ",\"points\":" + std::to_string(object.segment.indices.size());
  if (with_indices) {
    out += ",\"indices\":[";
    for (std::size_t i = 0; i < object.segment.indices.size(); ++i)
      out += (i ? "," : "") + std::to_string(object.segment.indices[i]);
    out += "]";
  }
  out += ",\"centroid\":" + vectorJson(object.segment.centroid) +
         ",\"height_m\":" + jsonNumber(object.segment.max_height_m);
  const PipelineResult& result = object.result;
  if (object.classified) {
    out += ",\"class\":" + jsonString(result.label) + ",\"rejected\":" + jsonBool(result.rejected) +
           ",\"margins\":{";
    for (std::size_t i = 0; i < result.classes.size() && i < result.margins.size(); ++i)
      out += (i ? "," : "") + jsonString(result.classes[i]) + ":" + jsonNumber(result.margins[i]);
    out += "}";
  }
  else
    out += ",\"class\":null,\"rejected\":false,\"margins\":{}";
  out += ",\"grasp\":";
  if (object.has_grasp) {
    const Grasp& g = object.grasp;
    out += "{\"position\":" + vectorJson(g.position) + ",\"approach\":" + vectorJson(g.approach()) +
           ",\"closing\":" + vectorJson(g.closing()) + ",\"width\":" + jsonNumber(g.width) +
           ",\"score\":" + jsonNumber(g.score) + ",\"strategy\":" + jsonString(g.strategy) +
           ",\"feasible\":" + jsonBool(g.feasible) + "}";
  }
  else
    out += "null";
  out += ",\"warnings\":" + stringsJson(result.warnings);
  if (!object.classified)
    out += ",\"error\":" + jsonString(object.error);
  return out + "}";
}
}  // namespace

std::string
sceneResultJson(const SceneResult& result, const SceneJsonContext& context)
{
  std::string out = "{";
  if (!context.file.empty())
    out += "\"file\":" + jsonString(context.file) + ",";
  out += "\"table\":";
  if (result.table.found) {
    const Eigen::Vector4f& c = result.table.coefficients;
    // Nine digits: a float's own, so that the plane read back is the plane found.
    out += "{\"coefficients\":[" + jsonNumber(c[0], 9) + "," + jsonNumber(c[1], 9) + "," +
           jsonNumber(c[2], 9) + "," + jsonNumber(c[3], 9) +
           "],\"inliers\":" + std::to_string(result.table.inliers.size()) + ",\"hull\":[";
    for (std::size_t i = 0; i < result.table.hull.size(); ++i)
      out += (i ? "," : "") + vectorJson(result.table.hull[i]);
    out += "]}";
  }
  else
    out += "null";
  out += ",\"objects\":[";
  for (std::size_t i = 0; i < result.objects.size(); ++i)
    out += (i ? "," : "") + objectJson(result.objects[i], context.with_indices);
  out += "],\"sensor_origin\":" + vectorJson(result.sensor_origin) +
         ",\"organized\":" + jsonBool(result.organized) +
         ",\"timings_ms\":" + timingsJson(result.timings_ms) +
         ",\"warnings\":" + stringsJson(result.warnings) +
         ",\"points\":{\"input\":" + std::to_string(result.input_points) +
         ",\"finite\":" + std::to_string(result.finite_points) + "}}";
  return out;
}

}  // namespace pcl_grasp
