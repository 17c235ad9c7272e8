#include <pcl_grasp/evaluation/scene_evaluation.h>
#include <pcl_grasp/io/json_writer.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

namespace pcl_grasp
{
namespace
{
using io::jsonBool;
using io::jsonNumber;
using io::jsonString;

std::string
format(const char* pattern, double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), pattern, value);
  return buffer;
}

std::string
ids(const std::vector<int>& values)
{
  std::string out;
  for (const int v : values)
    out += (out.empty() ? "" : ", ") + std::to_string(v);
  return out;
}

std::string
percent(std::size_t part, std::size_t whole)
{
  return whole == 0 ? std::string("-") : format("%.1f%%", 100.0 * part / whole);
}

double
timing(const FrameEvaluation& frame, const std::string& stage)
{
  for (const auto& entry : frame.timings_ms)
    if (entry.first == stage)
      return entry.second;
  return -1.0;
}

std::string
name(const FrameEvaluation& frame)
{
  return std::filesystem::path(frame.file).filename().string();
}

std::string
graspCell(const ObjectEvaluation& o)
{
  if (o.outcome != "found")
    return "-";
  if (!o.grasp_planned)
    return "none";
  std::string cell = o.grasp_feasible ? "feasible" : "infeasible";
  cell += o.grasp_clear ? ", clear" : ", " + o.grasp_problem;
  return cell;
}

double
median(std::vector<double> values)
{
  if (values.empty())
    return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}
}  // namespace

std::string
sceneEvaluationMarkdown(const std::vector<FrameEvaluation>& frames)
{
  const SceneEvaluationSummary s = summarize(frames);
  std::string out;
  out += "### Totals\n\n";
  out += "| figure | value |\n| --- | ---: |\n";
  out += "| frames, tables found | " + std::to_string(s.frames) + ", " +
         std::to_string(s.tables_found) + " |\n";
  out += "| largest table normal error (deg) | " + format("%.3f", s.max_normal_error_deg) + " |\n";
  out += "| labelled objects (apart, touching or stacked) | " + std::to_string(s.objects) + " (" +
         std::to_string(s.apart) + ", " + std::to_string(s.touching) + ") |\n";
  out += "| apart: found with IoU >= 0.5 | " + std::to_string(s.apart_found) + " of " +
         std::to_string(s.apart) + " (" + percent(s.apart_found, s.apart) + "); merged " +
         std::to_string(s.apart_merged) + ", split " + std::to_string(s.apart_split) +
         ", missed " + std::to_string(s.apart_missed) + " |\n";
  out += "| touching or stacked: found / merged / split / missed | " +
         std::to_string(s.touching_found) + " / " + std::to_string(s.touching_merged) + " / " +
         std::to_string(s.touching_split) + " / " + std::to_string(s.touching_missed) + " |\n";
  out += "| class of the found clean objects (bottle, plate, mug) | " +
         std::to_string(s.clean_correct) + " of " + std::to_string(s.clean_found) + " (" +
         percent(s.clean_correct, s.clean_found) + ") |\n";
  out += "| class of every found bottle, plate, mug (ambiguous, occluded too) | " +
         std::to_string(s.labelled_correct) + " of " + std::to_string(s.labelled_found) + " (" +
         percent(s.labelled_correct, s.labelled_found) + ") |\n";
  std::string hidden;
  for (const auto& [label, count] : s.hidden_handle_predicted)
    hidden += (hidden.empty() ? "" : ", ") + label + " " + std::to_string(count);
  out += "| mugs with the handle hidden, found: taken for | " +
         std::to_string(s.hidden_handle_found) + (hidden.empty() ? "" : ": " + hidden) + " |\n";
  out += "| found objects with a grasp / feasible / feasible and clear of table and neighbours | " +
         std::to_string(s.grasps_planned) + " / " + std::to_string(s.grasps_feasible) + " / " +
         std::to_string(s.grasps_feasible_clear) + " |\n";
  if (!s.total_ms.empty())
    out += "| frame time, median and largest (ms, this run) | " + format("%.1f", median(s.total_ms)) +
           ", " + format("%.1f", *std::max_element(s.total_ms.begin(), s.total_ms.end())) + " |\n";

  out += "\n### Frames\n\n";
  out += "| frame | table normal error (deg) | labelled table points | clusters (unmatched) | "
         "objects apart / touching | total ms |\n";
  out += "| --- | ---: | ---: | ---: | ---: | ---: |\n";
  for (const auto& frame : frames) {
    std::size_t apart = 0;
    for (const auto& o : frame.objects)
      apart += o.apart;
    out += "| " + name(frame) + " | " +
           (frame.table_found ? format("%.3f", frame.normal_error_deg) : std::string("no table")) +
           " | " + std::to_string(frame.labelled_table_points) + " | " +
           std::to_string(frame.clusters) + " (" + std::to_string(frame.unmatched_clusters) +
           ") | " + std::to_string(apart) + " / " + std::to_string(frame.objects.size() - apart) +
           " | " + format("%.1f", timing(frame, "total")) + " |\n";
  }

  out += "\n### Objects\n\n";
  out += "| frame | object | manifest label | points | apart | best IoU | outcome | class | "
         "grasp |\n";
  out += "| --- | ---: | --- | ---: | --- | ---: | --- | --- | --- |\n";
  for (const auto& frame : frames)
    for (const auto& o : frame.objects) {
      std::string label = o.truth.label.empty() ? "-" : o.truth.label;
      if (o.truth.ambiguous)
        label += " (ambiguous)";
      if (o.truth.occluded)
        label += " (occluded)";
      std::string outcome = o.outcome;
      if (!o.merged_with.empty())
        outcome += " (with " + ids(o.merged_with) + ")";
      out += "| " + name(frame) + " | " + std::to_string(o.id) + " | " + label + " | " +
             std::to_string(o.points) + " | " +
             (o.apart ? std::string("yes") : "no (" + ids(o.touching) + ")") + " | " +
             format("%.3f", o.iou) + " | " + outcome + " | " +
             (o.predicted.empty() ? std::string("-") : o.predicted) + " | " + graspCell(o) +
             " |\n";
    }
  return out;
}

std::string
frameEvaluationJson(const FrameEvaluation& frame)
{
  std::string out = "{\"file\":" + jsonString(frame.file) +
                    ",\"table_found\":" + jsonBool(frame.table_found) +
                    ",\"normal_error_deg\":" + jsonNumber(frame.normal_error_deg) +
                    ",\"labelled_table_points\":" + std::to_string(frame.labelled_table_points) +
                    ",\"clusters\":" + std::to_string(frame.clusters) +
                    ",\"unmatched_clusters\":" + std::to_string(frame.unmatched_clusters) +
                    ",\"objects\":[";
  for (std::size_t k = 0; k < frame.objects.size(); ++k) {
    const auto& o = frame.objects[k];
    out += std::string(k ? "," : "") + "{\"id\":" + std::to_string(o.id) +
           ",\"points\":" + std::to_string(o.points) + ",\"label\":" + jsonString(o.truth.label) +
           ",\"ambiguous\":" + jsonBool(o.truth.ambiguous) +
           ",\"occluded\":" + jsonBool(o.truth.occluded) + ",\"apart\":" + jsonBool(o.apart) +
           ",\"iou\":" + jsonNumber(o.iou) + ",\"outcome\":" + jsonString(o.outcome) +
           ",\"merged_with\":[" + ids(o.merged_with) + "],\"predicted\":" +
           jsonString(o.predicted) + ",\"grasp_planned\":" + jsonBool(o.grasp_planned) +
           ",\"grasp_feasible\":" + jsonBool(o.grasp_feasible) +
           ",\"grasp_clear\":" + jsonBool(o.grasp_clear) +
           ",\"grasp_problem\":" + jsonString(o.grasp_problem) + "}";
  }
  out += "],\"timings_ms\":{";
  for (std::size_t i = 0; i < frame.timings_ms.size(); ++i)
    out += (i ? "," : "") + jsonString(frame.timings_ms[i].first) + ":" +
           jsonNumber(frame.timings_ms[i].second, 4);
  return out + "}}";
}

}  // namespace pcl_grasp
