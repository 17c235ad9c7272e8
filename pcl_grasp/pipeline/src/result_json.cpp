#include <pcl_grasp/io/json_writer.h>
#include <pcl_grasp/pipeline/result_json.h>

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
perClassJson(const std::vector<std::string>& classes, const std::vector<double>& values)
{
  std::string out = "{";
  for (std::size_t i = 0; i < classes.size() && i < values.size(); ++i)
    out += (i ? "," : "") + jsonString(classes[i]) + ":" + jsonNumber(values[i]);
  return out + "}";
}

std::string
graspJson(const Grasp& g)
{
  return "{\"position\":" + vectorJson(g.position) + ",\"approach\":" + vectorJson(g.approach()) +
         ",\"closing\":" + vectorJson(g.closing()) + ",\"width\":" + jsonNumber(g.width) +
         ",\"score\":" + jsonNumber(g.score) + ",\"strategy\":" + jsonString(g.strategy) +
         ",\"feasible\":" + jsonBool(g.feasible) + "}";
}
}  // namespace

std::string
resultJson(const PipelineResult& result, const ResultJsonContext& context)
{
  std::string out = "{";
  if (!context.file.empty())
    out += "\"file\":" + jsonString(context.file) + ",";
  if (!context.expected.empty())
    out += "\"expected\":" + jsonString(context.expected) + ",";
  out += "\"class\":" + jsonString(result.label) + ",\"rejected\":" + jsonBool(result.rejected) +
         ",\"margins\":" + perClassJson(result.classes, result.margins);
  if (!result.probabilities.empty())
    out += ",\"probabilities\":" + perClassJson(result.classes, result.probabilities);
  out += ",\"grasp\":" + (result.has_grasp ? graspJson(result.grasp) : std::string("null"));
  out += ",\"sensor_origin\":" +
         (result.sensor_origin ? vectorJson(*result.sensor_origin) : std::string("null"));
  out += ",\"sensor_origin_source\":" + jsonString(toString(context.sensor_origin_source));
  out += ",\"up\":" + vectorJson(result.up);
  out += ",\"timings_ms\":{";
  for (std::size_t i = 0; i < result.timings_ms.size(); ++i)
    out += (i ? "," : "") + jsonString(result.timings_ms[i].first) + ":" +
           jsonNumber(result.timings_ms[i].second, 4);
  out += "},\"warnings\":[";
  for (std::size_t i = 0; i < result.warnings.size(); ++i)
    out += (i ? "," : "") + jsonString(result.warnings[i]);
  out += "],\"points\":{\"input\":" + std::to_string(result.input_points) +
         ",\"filtered\":" + std::to_string(result.filtered_points) + "}}";
  return out;
}

}  // namespace pcl_grasp
