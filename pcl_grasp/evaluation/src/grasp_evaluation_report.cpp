// The tables, JSON and Markdown of a GraspEvaluation.
#include <pcl_grasp/evaluation/grasp_evaluation.h>
#include <pcl_grasp/io/json_writer.h>

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <map>
#include <sstream>

namespace pcl_grasp
{
namespace
{
const std::vector<std::string> kClasses = {"bottle", "plate", "mug"};
const std::vector<std::string> kReasons = {"collision",    "contact",        "width",
                                           "antipodal",    "planner_infeasible", "no_grasp",
                                           "pipeline_error", "checker_error"};

using io::jsonBool;
using io::jsonNumber;
using io::jsonString;

std::string
rateJson(const GraspRate& rate)
{
  return "{\"n\":" + std::to_string(rate.n) + ",\"successes\":" + std::to_string(rate.successes) +
         ",\"success_rate\":" + jsonNumber(rate.rate()) + "}";
}

std::string
rateMapJson(const std::map<std::string, GraspRate>& rates)
{
  std::string out = "{";
  for (const auto& [name, rate] : rates)
    out += (out.size() > 1 ? "," : "") + jsonString(name) + ":" + rateJson(rate);
  return out + "}";
}

std::string
summaryJson(const GraspSummary& summary)
{
  std::string out = "{\"n\":" + std::to_string(summary.all.n) +
                    ",\"successes\":" + std::to_string(summary.all.successes) +
                    ",\"success_rate\":" + jsonNumber(summary.all.rate()) +
                    ",\"by_class\":" + rateMapJson(summary.by_class) + ",\"by_reason\":{";
  bool first = true;
  for (const auto& [reason, count] : summary.by_reason) {
    out += (first ? "" : ",") + jsonString(reason) + ":" + std::to_string(count);
    first = false;
  }
  return out + "},\"by_strategy\":" + rateMapJson(summary.by_strategy) +
         ",\"by_predicted\":" + rateMapJson(summary.by_predicted) + "}";
}

std::string
pairJson(const GraspSummary& full, const GraspSummary& partial)
{
  return "{\"full\":" + summaryJson(full) + ",\"partial\":" + summaryJson(partial) + "}";
}

std::string
vectorJson(const Eigen::Vector3f& v)
{
  return "[" + jsonNumber(v.x(), 5) + "," + jsonNumber(v.y(), 5) + "," + jsonNumber(v.z(), 5) +
         "]";
}

std::string
recordJson(const GraspRecord& r)
{
  std::ostringstream out;
  out << "{\"object\":" << jsonString(r.object) << ",\"true_class\":" << jsonString(r.true_class)
      << ",\"predicted_class\":" << jsonString(r.predicted_class)
      << ",\"planned_class\":" << jsonString(r.planned_class)
      << ",\"view\":" << jsonString(toString(r.view)) << ",\"view_index\":" << r.view_index
      << ",\"kind\":" << jsonString(toString(r.kind)) << ",\"too_large\":" << jsonBool(r.too_large)
      << ",\"has_grasp\":" << jsonBool(r.has_grasp) << ",\"feasible\":" << jsonBool(r.feasible)
      << ",\"strategy\":" << jsonString(r.strategy) << ",\"success\":" << jsonBool(r.success)
      << ",\"reason\":" << jsonString(r.reason);
  if (r.has_grasp)
    out << ",\"position\":" << vectorJson(r.grasp.position)
        << ",\"approach\":" << vectorJson(r.grasp.approach())
        << ",\"closing\":" << vectorJson(r.grasp.closing())
        << ",\"width\":" << jsonNumber(r.grasp.width, 4);
  out << ",\"checks\":{";
  for (std::size_t c = 0; c < r.verdict.checks.size(); ++c) {
    const GraspCheck& check = r.verdict.checks[c];
    out << (c ? "," : "") << jsonString(check.name) << ":{\"passed\":" << jsonBool(check.passed)
        << ",\"value\":" << jsonNumber(check.value, 4) << ",\"unit\":" << jsonString(check.unit);
    if (!check.detail.empty())
      out << ",\"detail\":" << jsonString(check.detail);
    out << "}";
  }
  out << "},\"warnings\":[";
  for (std::size_t w = 0; w < r.warnings.size(); ++w)
    out << (w ? "," : "") << jsonString(r.warnings[w]);
  out << "]}";
  return out.str();
}

std::string
percent(double value)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << 100.0 * value << "%";
  return out.str();
}

std::string
rateCell(const GraspRate& rate)
{
  if (rate.n == 0)
    return "-";
  return std::to_string(rate.successes) + "/" + std::to_string(rate.n) + " (" +
         percent(rate.rate()) + ")";
}

std::string
millimetres(double metres)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(0) << 1000.0 * metres << " mm";
  return out.str();
}

struct NamedSet
{
  std::string name;
  const GraspSummary* full;
  const GraspSummary* partial;
};

std::vector<NamedSet>
namedSets(const GraspEvaluationTables& t)
{
  return {{"correctly classified, fit", &t.full.correct_fit, &t.partial.correct_fit},
          {"misclassified, fit", &t.full.misclassified, &t.partial.misclassified},
          {"true class, fit", &t.full.truth_fit, &t.partial.truth_fit},
          {"baseline_centroid, fit", &t.full.baseline_fit, &t.partial.baseline_fit},
          {"too large: classified", &t.full.too_large, &t.partial.too_large},
          {"too large: true class", &t.full.truth_too_large, &t.partial.truth_too_large},
          {"too large: baseline_centroid", &t.full.baseline_too_large,
           &t.partial.baseline_too_large},
          {"other objects: classified", &t.full.other, &t.partial.other},
          {"other objects: baseline_centroid", &t.full.other_baseline, &t.partial.other_baseline}};
}

/** "name: k of n failed (reason n, ...)" for each object with a failed grasp in records that
 * pass keep. */
template <typename Keep>
std::vector<std::string>
failingObjects(const GraspEvaluation& evaluation, ViewProtocol view, const Keep& keep)
{
  struct Count
  {
    std::size_t n = 0, failed = 0;
    std::map<std::string, std::size_t> reasons;
    std::map<std::string, std::size_t> predicted;
  };
  std::map<std::string, Count> counts;
  std::vector<std::string> order;
  for (const auto& r : evaluation.records) {
    if (r.view != view || !keep(r))
      continue;
    if (!counts.count(r.object))
      order.push_back(r.object);
    Count& c = counts[r.object];
    ++c.n;
    ++c.predicted[r.planned_class];
    if (!r.success) {
      ++c.failed;
      ++c.reasons[r.reason];
    }
  }
  std::vector<std::string> lines;
  for (const auto& name : order) {
    const Count& c = counts[name];
    if (c.failed == 0)
      continue;
    std::ostringstream line;
    line << '`' << name << "`: " << c.failed << " of " << c.n << " failed (";
    bool first = true;
    for (const auto& [reason, n] : c.reasons) {
      line << (first ? "" : ", ") << reason << ' ' << n;
      first = false;
    }
    line << ')';
    lines.push_back(line.str());
  }
  return lines;
}
}  // namespace

void
GraspSummary::add(const GraspRecord& record)
{
  auto count = [&record](GraspRate& rate) {
    ++rate.n;
    rate.successes += record.success ? 1 : 0;
  };
  count(all);
  count(by_class[record.true_class]);
  count(by_strategy[record.strategy.empty() ? "none" : record.strategy]);
  count(by_predicted[record.planned_class.empty() ? "none" : record.planned_class]);
  if (!record.success)
    ++by_reason[record.reason];
}

GraspEvaluationTables
summarizeGraspEvaluation(const GraspEvaluation& evaluation)
{
  GraspEvaluationTables tables;
  for (const auto& r : evaluation.records) {
    GraspViewTables& t = r.view == ViewProtocol::full ? tables.full : tables.partial;
    if (r.true_class == "other") {
      if (r.kind == GraspKind::classified)
        t.other.add(r);
      else if (r.kind == GraspKind::baseline_centroid)
        t.other_baseline.add(r);
      continue;
    }
    switch (r.kind) {
    case GraspKind::classified:
      if (r.too_large)
        t.too_large.add(r);
      else if (r.planned_class == r.true_class)
        t.correct_fit.add(r);
      else
        t.misclassified.add(r);
      break;
    case GraspKind::truth:
      (r.too_large ? t.truth_too_large : t.truth_fit).add(r);
      break;
    case GraspKind::baseline_centroid:
      (r.too_large ? t.baseline_too_large : t.baseline_fit).add(r);
      break;
    }
  }
  return tables;
}

std::string
graspEvaluationJson(const GraspEvaluation& evaluation, bool with_records)
{
  const GraspEvaluationTables t = summarizeGraspEvaluation(evaluation);
  const GripperModel& g = evaluation.gripper;
  std::ostringstream out;
  out << "{\"manifest\":" << jsonString(evaluation.manifest)
      << ",\"config\":" << jsonString(evaluation.config)
      << ",\"classes\":" << jsonString(toString(evaluation.classes))
      << ",\"full_points\":" << evaluation.parameters.views.full_points
      << ",\"partial_views\":" << evaluation.parameters.views.partial_views
      << ",\"through_files\":" << jsonBool(!evaluation.parameters.through_files_folder.empty())
      << ",\"classified_results\":" << jsonString(evaluation.parameters.classified_results)
      << ",\"app_views\":" << evaluation.app_views
      << ",\"app_views_agreeing\":" << evaluation.app_views_agreeing
      << ",\"sensor_origin\":"
      << jsonString(evaluation.parameters.ignore_sensor_origin ? "ignored" : "the view's camera")
      << ",\"gripper\":{\"max_opening\":" << jsonNumber(g.max_opening)
      << ",\"finger_depth\":" << jsonNumber(g.finger_depth)
      << ",\"finger_width\":" << jsonNumber(g.finger_width)
      << ",\"palm_width\":" << jsonNumber(g.palm_width)
      << ",\"palm_depth\":" << jsonNumber(g.palm_depth) << "}"
      << ",\"seconds\":" << jsonNumber(evaluation.seconds)
      << ",\"training_seconds\":" << jsonNumber(evaluation.training_seconds)
      << ",\"too_large_rule\":"
      << jsonString("a bottle (or other object) whose narrowest horizontal width at its centre of "
                    "mass height exceeds the gripper's max_opening; plates (rim) and mugs "
                    "(handle) are never too large")
      << ",\n\"full\":" << summaryJson(t.full.correct_fit)
      << ",\n\"partial\":" << summaryJson(t.partial.correct_fit)
      << ",\n\"misclassified\":" << pairJson(t.full.misclassified, t.partial.misclassified)
      << ",\n\"too_large\":" << pairJson(t.full.too_large, t.partial.too_large)
      << ",\n\"truth\":{\"full\":" << summaryJson(t.full.truth_fit)
      << ",\"partial\":" << summaryJson(t.partial.truth_fit)
      << ",\"too_large\":" << pairJson(t.full.truth_too_large, t.partial.truth_too_large) << "}"
      << ",\n\"baseline_centroid\":{\"strategy\":"
      << jsonString("bottle_side, the paper's placement (at the centroid of the points)")
      << ",\"full\":" << summaryJson(t.full.baseline_fit)
      << ",\"partial\":" << summaryJson(t.partial.baseline_fit)
      << ",\"too_large\":" << pairJson(t.full.baseline_too_large, t.partial.baseline_too_large)
      << "}"
      << ",\n\"other\":{\"classified\":" << pairJson(t.full.other, t.partial.other)
      << ",\"baseline_centroid\":" << pairJson(t.full.other_baseline, t.partial.other_baseline)
      << "}"
      << ",\n\"objects\":[";
  for (std::size_t i = 0; i < evaluation.objects.size(); ++i) {
    const auto& o = evaluation.objects[i];
    out << (i ? ",\n" : "\n") << "{\"name\":" << jsonString(o.name)
        << ",\"label\":" << jsonString(o.label) << ",\"classifier\":" << jsonString(o.classifier)
        << ",\"side_width_m\":" << jsonNumber(o.side_width_m, 4)
        << ",\"too_large\":" << jsonBool(o.too_large) << ",\"full_views\":" << o.full_views
        << ",\"partial_views\":" << o.partial_views << ",\"error\":" << jsonString(o.error) << "}";
  }
  out << "],\n\"failures\":[";
  for (std::size_t i = 0; i < evaluation.failures.size(); ++i)
    out << (i ? "," : "") << jsonString(evaluation.failures[i]);
  out << "]";
  if (with_records) {
    out << ",\n\"records\":[";
    for (std::size_t i = 0; i < evaluation.records.size(); ++i)
      out << (i ? ",\n" : "\n") << recordJson(evaluation.records[i]);
    out << "]";
  }
  out << "}\n";
  return out.str();
}

std::string
graspEvaluationMarkdown(const GraspEvaluation& evaluation)
{
  const GraspEvaluationTables t = summarizeGraspEvaluation(evaluation);
  const auto& p = evaluation.parameters;
  std::map<std::string, std::size_t> labels;
  std::size_t too_large = 0;
  for (const auto& o : evaluation.objects)
    if (o.error.empty()) {
      ++labels[o.label];
      too_large += o.too_large && o.label != "other";
    }
  std::ostringstream md;
  md << "Manifest `" << evaluation.manifest << "`: " << evaluation.objects.size()
     << " metric objects (";
  bool first = true;
  for (const auto& [label, n] : labels) {
    md << (first ? "" : ", ") << label << ' ' << n;
    first = false;
  }
  md << "), each as 1 full view (" << p.views.full_points << " points) and "
     << p.views.partial_views << " partial views. Classes: **" << toString(evaluation.classes)
     << "**";
  if (evaluation.classes == GraspClassSource::cv)
    md << " (" << p.folds << "-fold, seed " << p.fold_seed << ", over dup groups; "
       << p.training_partial_views << " partial views per training object)";
  md << ". Views "
     << (p.through_files_folder.empty()
             ? "handed to the pipeline in memory"
             : "written as PCD files (camera in VIEWPOINT) and read back as pcl_grasp_classify "
               "reads them")
     << (p.ignore_sensor_origin ? ", the camera position ignored"
                                : ", the camera position given to the grasp strategies");
  if (!p.classified_results.empty())
    md << ". Classified grasps: pcl_grasp_classify's lines in `" << p.classified_results << "` ("
       << evaluation.app_views << " views; on " << evaluation.app_views_agreeing
       << " the app gave the in-process run's class and grasp)";
  md << ". Gripper: max opening " << millimetres(evaluation.gripper.max_opening)
     << ", fingers " << millimetres(evaluation.gripper.finger_depth) << " deep. " << too_large
     << (too_large == 1 ? " object" : " objects")
     << " too large (narrowest body width at the centre of mass above the max opening). "
     << "Run: " << std::fixed << std::setprecision(0) << evaluation.seconds << " s.\n\n";

  md << "| grasps | views | success | bottle | plate | mug |\n|---|---|---|---|---|---|\n";
  for (const auto& set : namedSets(t)) {
    const bool other = set.name.rfind("other", 0) == 0;
    for (const auto& [view, summary] :
         {std::make_pair("full", set.full), std::make_pair("partial", set.partial)}) {
      md << "| " << set.name << " | " << view << " | " << rateCell(summary->all);
      if (other) {
        md << " | | | |\n";
        continue;
      }
      for (const auto& c : kClasses) {
        const auto found = summary->by_class.find(c);
        md << " | " << (found == summary->by_class.end() ? "-" : rateCell(found->second));
      }
      md << " |\n";
    }
  }

  // The reasons that occur at all, in kReasons order.
  std::vector<std::string> reasons;
  for (const auto& reason : kReasons)
    for (const auto& set : namedSets(t))
      if (set.full->by_reason.count(reason) || set.partial->by_reason.count(reason)) {
        reasons.push_back(reason);
        break;
      }
  md << "\nFailures by first failed check (or why there was no usable grasp):\n\n"
        "| grasps | views |";
  for (const auto& reason : reasons)
    md << ' ' << reason << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < reasons.size(); ++i)
    md << "---|";
  md << '\n';
  for (const auto& set : namedSets(t))
    for (const auto& [view, summary] :
         {std::make_pair("full", set.full), std::make_pair("partial", set.partial)}) {
      if (summary->all.n == 0)
        continue;
      md << "| " << set.name << " | " << view << " |";
      for (const auto& reason : reasons) {
        const auto found = summary->by_reason.find(reason);
        md << ' ' << (found == summary->by_reason.end() ? 0 : found->second) << " |";
      }
      md << '\n';
    }

  md << "\nCorrectly classified, fit objects by the strategy that gave the grasp (the planner falls "
        "back to the next strategy of the class when one finds no grasp):\n\n"
        "| views | class | strategy | success |\n|---|---|---|---|\n";
  for (const auto view : {ViewProtocol::full, ViewProtocol::partial}) {
    std::map<std::pair<std::string, std::string>, GraspRate> by_strategy;
    for (const auto& r : evaluation.records)
      if (r.view == view && r.kind == GraspKind::classified && r.true_class != "other" &&
          !r.too_large && r.planned_class == r.true_class) {
        GraspRate& rate = by_strategy[{r.true_class, r.strategy.empty() ? "none" : r.strategy}];
        ++rate.n;
        rate.successes += r.success;
      }
    for (const auto& [key, rate] : by_strategy)
      md << "| " << toString(view) << " | " << key.first << " | " << key.second << " | "
         << rateCell(rate) << " |\n";
  }

  md << "\nMisclassified grasps by the class they were planned for (true -> planned):\n\n"
        "| views | confusion | success |\n|---|---|---|\n";
  for (const auto view : {ViewProtocol::full, ViewProtocol::partial}) {
    std::map<std::string, GraspRate> confusion;
    for (const auto& r : evaluation.records)
      if (r.view == view && r.kind == GraspKind::classified && r.true_class != "other" &&
          !r.too_large && r.planned_class != r.true_class) {
        GraspRate& rate = confusion[r.true_class + " -> " + r.planned_class];
        ++rate.n;
        rate.successes += r.success;
      }
    for (const auto& [name, rate] : confusion)
      md << "| " << toString(view) << " | " << name << " | " << rateCell(rate) << " |\n";
  }

  md << "\n\"Other\" objects by the class they were taken for (classified grasps):\n\n"
        "| views | planned as | success |\n|---|---|---|\n";
  for (const auto& [view, summary] :
       {std::make_pair("full", &t.full.other), std::make_pair("partial", &t.partial.other)})
    for (const auto& [name, rate] : summary->by_predicted)
      md << "| " << view << " | " << name << " | " << rateCell(rate) << " |\n";

  md << "\nToo large for the gripper:";
  first = true;
  for (const auto& o : evaluation.objects)
    if (o.too_large && o.label != "other") {
      md << (first ? " " : "; ") << '`' << o.name << "` (" << o.label << ", "
         << millimetres(o.side_width_m) << ")";
      first = false;
    }
  md << (first ? " none.\n" : ".\n");

  for (const auto view : {ViewProtocol::full, ViewProtocol::partial}) {
    const auto lines = failingObjects(evaluation, view, [](const GraspRecord& r) {
      return r.kind == GraspKind::classified && r.true_class != "other" && !r.too_large &&
             r.planned_class == r.true_class;
    });
    md << "\nFailed grasps of correctly classified, fit objects, " << toString(view)
       << " views (" << lines.size() << (lines.size() == 1 ? " object):" : " objects):");
    if (lines.empty())
      md << " none.\n";
    else {
      md << "\n\n";
      for (const auto& line : lines)
        md << "- " << line << '\n';
    }
  }
  if (!evaluation.failures.empty()) {
    md << "\nNot evaluated:";
    for (const auto& f : evaluation.failures)
      md << " `" << f << "`;";
    md << '\n';
  }
  return md.str();
}

}  // namespace pcl_grasp
