// Evaluates the classifier on a dataset manifest: for each signature, kernel, split and view
// protocol, the paper's Table 2 figures, accuracy and the confusion matrix, as Markdown and JSON.
#include "app_main.h"
#include "json.h"
#include "progress_bar.h"
#include "rejection_option.h"
#include "sensor_origin_options.h"
#include "view_options.h"

#include <pcl_grasp/classifiers/dataset_split.h>
#include <pcl_grasp/classifiers/dataset_views.h>
#include <pcl_grasp/classifiers/evaluation_protocol.h>
#include <pcl_grasp/classifiers/handle_visibility.h>
#include <pcl_grasp/classifiers/one_vs_rest_svm.h>
#include <pcl_grasp/classifiers/real_data_protocol.h>
#include <pcl_grasp/classifiers/synthetic_training_set.h>
#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/signature_estimator.h>

#include <boost/algorithm/string.hpp>
#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

namespace po = boost::program_options;
using namespace pcl_grasp;
using pcl_grasp_apps::jsonNumber;
using pcl_grasp_apps::jsonString;

namespace
{
const std::vector<std::string> kClasses = {"bottle", "plate", "mug"};

std::vector<std::string>
splitList(const std::string& text)
{
  std::vector<std::string> items;
  boost::split(items, text, boost::is_any_of(","));
  items.erase(std::remove(items.begin(), items.end(), std::string()), items.end());
  if (items.empty())
    throw ParameterError("empty list '" + text + "'");
  return items;
}

std::string
percent(double value)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << 100.0 * value << "%";
  return out.str();
}

/** One evaluated configuration, with what it was run on. */
struct Row
{
  std::string signature;
  std::string objects;  // "3 classes" or "3 classes + other"
  ExperimentResult result;
};

/** The object indices of table's rows whose label is one of classes, each once. */
std::vector<std::size_t>
objectsOfClasses(const FeatureTable& table, const std::vector<std::string>& classes)
{
  std::vector<std::size_t> objects;
  for (std::size_t i = 0; i < table.rows.size(); ++i)
    if (std::find(classes.begin(), classes.end(), table.labels[i]) != classes.end())
      objects.push_back(table.object[i]);
  std::sort(objects.begin(), objects.end());
  objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
  return objects;
}

std::string
describeParameters(const std::vector<SvmParameters>& chosen)
{
  std::map<std::string, int> counts;
  for (const auto& p : chosen) {
    std::ostringstream key;
    key << "C=" << p.C;
    if (p.kernel != SvmParameters::Kernel::linear)
      key << " gamma=" << std::setprecision(3) << p.gamma;
    if (p.kernel == SvmParameters::Kernel::quadratic)
      key << " degree=" << p.degree;
    ++counts[key.str()];
  }
  std::vector<double> margins;
  for (const auto& p : chosen)
    if (std::isfinite(p.rejection_margin))
      margins.push_back(p.rejection_margin);
  const auto best = std::max_element(counts.begin(), counts.end(),
                                     [](auto& a, auto& b) { return a.second < b.second; });
  std::string text = best->first + (counts.size() > 1 ? " (" + std::to_string(best->second) +
                                                            "/" + std::to_string(chosen.size()) + ")"
                                                      : "");
  if (!margins.empty()) {
    const auto [low, high] = std::minmax_element(margins.begin(), margins.end());
    std::ostringstream range;
    range << std::setprecision(2) << " margin " << *low;
    if (*high != *low)
      range << ".." << *high;
    text += range.str();
  }
  return text;
}

std::string
tableTwo(const EvaluationResult& result)
{
  std::ostringstream out;
  out << "| |";
  for (const auto& c : result.classes)
    out << ' ' << c << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < result.classes.size(); ++i)
    out << "---|";
  out << '\n';
  const std::vector<std::pair<std::string, double BinaryMetrics::*>> rows = {
      {"Training error", &BinaryMetrics::train_error},
      {"Testing error", &BinaryMetrics::test_error},
      {"Test precision", &BinaryMetrics::precision},
      {"Test recall", &BinaryMetrics::recall},
      {"F1", &BinaryMetrics::f1}};
  for (const auto& [name, member] : rows) {
    out << "| " << name << " |";
    for (const auto& m : result.per_class)
      out << ' ' << percent(m.*member) << " |";
    out << '\n';
  }
  return out.str();
}

/** "name (truth -> predicted, k of n views)" for every object with a wrong view. */
std::vector<std::string>
misclassified(const EvaluationResult& result, const std::vector<ManifestEntry>& entries)
{
  std::map<std::size_t, std::map<std::string, int>> wrong;
  std::map<std::size_t, int> views;
  for (const auto& o : result.outcomes) {
    ++views[o.object];
    const bool known = std::find(result.classes.begin(), result.classes.end(), o.truth) !=
                       result.classes.end();
    if (known ? o.predicted != o.truth : o.predicted != "unknown")
      ++wrong[o.object][o.predicted];
  }
  std::vector<std::string> lines;
  for (const auto& [object, predicted] : wrong) {
    std::ostringstream line;
    line << entries[object].relative_path << " (" << entries[object].label << " ->";
    for (const auto& [label, n] : predicted)
      line << ' ' << label << ' ' << n;
    line << " of " << views[object] << ')';
    lines.push_back(line.str());
  }
  return lines;
}

/** Known views answered with their class, other views rejected, and what the views tested apart
 * (hidden-handle mugs) were called. */
struct OpenSetCounts
{
  std::size_t known = 0, known_right = 0, other = 0, other_rejected = 0;
  std::map<std::string, std::size_t> apart;  ///< predicted label -> views
  std::size_t apartViews() const
  {
    std::size_t n = 0;
    for (const auto& [label, count] : apart)
      n += count;
    return n;
  }
};

OpenSetCounts
openSetCounts(const EvaluationResult& result)
{
  OpenSetCounts counts;
  for (const auto& o : result.outcomes) {
    if (std::find(kClasses.begin(), kClasses.end(), o.truth) != kClasses.end()) {
      ++counts.known;
      counts.known_right += o.predicted == o.truth;
    }
    else {
      ++counts.other;
      counts.other_rejected += o.predicted == kUnknownLabel;
    }
  }
  for (const auto& o : result.apart_outcomes)
    ++counts.apart[o.predicted];
  return counts;
}

std::string
resultJson(const Row& row, const std::vector<ManifestEntry>& entries)
{
  const auto& r = row.result;
  const auto [mean, deviation] = meanAndDeviation(r.repeat_accuracy);
  std::ostringstream out;
  out << "{\"signature\":" << jsonString(row.signature) << ",\"objects\":" << jsonString(row.objects)
      << ",\"split\":" << jsonString(toString(r.spec.split))
      << ",\"views\":" << jsonString(toString(r.spec.views))
      << ",\"kernel\":" << jsonString(kernelName(r.spec.parameters.kernel))
      << ",\"folds\":" << r.spec.folds << ",\"repeats\":" << r.repeat_accuracy.size()
      << ",\"accuracy\":" << jsonNumber(r.pooled.accuracy)
      << ",\"accuracy_mean\":" << jsonNumber(mean) << ",\"accuracy_sd\":" << jsonNumber(deviation)
      << ",\"object_accuracy\":" << jsonNumber(r.pooled.object_accuracy)
      << ",\"test_rows\":" << r.pooled.outcomes.size();
  const OpenSetCounts open_set = openSetCounts(r.pooled);
  out << ",\"known_views\":" << open_set.known << ",\"known_right\":" << open_set.known_right
      << ",\"other_views\":" << open_set.other << ",\"other_rejected\":" << open_set.other_rejected
      << ",\"hidden_handle_views\":{";
  bool first_apart = true;
  for (const auto& [label, n] : open_set.apart) {
    out << (first_apart ? "" : ",") << jsonString(label) << ":" << n;
    first_apart = false;
  }
  out << "},\"per_class\":{";
  for (std::size_t c = 0; c < r.pooled.classes.size(); ++c) {
    const auto& m = r.pooled.per_class[c];
    out << (c ? "," : "") << jsonString(r.pooled.classes[c])
        << ":{\"train_error\":" << jsonNumber(m.train_error)
        << ",\"test_error\":" << jsonNumber(m.test_error)
        << ",\"precision\":" << jsonNumber(m.precision) << ",\"recall\":" << jsonNumber(m.recall)
        << ",\"f1\":" << jsonNumber(m.f1) << "}";
  }
  out << "},\"confusion\":{";
  const auto& labels = r.pooled.confusion.labels();
  bool first = true;
  for (const auto& truth : labels)
    for (const auto& predicted : labels) {
      const auto n = r.pooled.confusion.count(truth, predicted);
      if (n == 0)
        continue;
      out << (first ? "" : ",") << jsonString(truth + "->" + predicted) << ":" << n;
      first = false;
    }
  out << "},\"parameters\":"
      << pcl_grasp_apps::jsonArray(r.chosen,
                                   [](const SvmParameters& p) { return jsonString(p.toString()); })
      << ",\"misclassified\":"
      << pcl_grasp_apps::jsonArray(misclassified(r.pooled, entries),
                                   [](const std::string& s) { return jsonString(s); })
      << "}";
  return out.str();
}

/** One run of the by-instance real-data protocol, scored per set and pooled. */
struct RealDataRow
{
  std::string signature, kernel, objects;
  RealDataResult result;
  std::vector<std::pair<std::string, RealDataScore>> scores;  // per set, then "pooled"
};

std::string
ratio(std::size_t correct, std::size_t total)
{
  return std::to_string(correct) + "/" + std::to_string(total) +
         (total ? " (" + percent(double(correct) / total) + ")" : std::string());
}

std::string
hiddenHandleText(const RealDataScore& score)
{
  std::ostringstream out;
  for (const char* answer : {"mug", "bottle", "plate", "unknown", "error"}) {
    const auto it = score.hidden_handle.find(answer);
    const std::size_t n = it == score.hidden_handle.end() ? 0 : it->second;
    if (n > 0 || std::string(answer) != "error")
      out << (out.tellp() > 0 ? ", " : "") << answer << ' ' << n;
  }
  return out.str();
}

std::string
scoreJson(const RealDataScore& score)
{
  std::ostringstream out;
  out << "{\"correct\":" << score.correct << ",\"total\":" << score.total
      << ",\"class_correct\":" << score.class_correct << ",\"class_total\":" << score.class_total
      << ",\"other_correct\":" << score.other_correct << ",\"other_total\":" << score.other_total
      << ",\"hidden_handle\":{";
  bool first = true;
  for (const auto& [answer, n] : score.hidden_handle) {
    out << (first ? "" : ",") << jsonString(answer) << ":" << n;
    first = false;
  }
  out << "}}";
  return out.str();
}

}  // namespace

int
main(int argc, char** argv)
{
  return pcl_grasp_apps::runApp("pcl_grasp_eval", [&]() {
    std::string manifest_path, signatures_text, kernels_text, splits_text, views_text;
    std::string json_path, markdown_path, test_renderer_name;
    bool test_without_artefacts = false;
    std::vector<std::string> real_paths, real_segment_paths;
    bool no_real_training = false;
    std::size_t real_max_views = 0;
    ExperimentSpec base;
    ViewProtocolParameters view_parameters;
    ViewPreprocessing preprocessing;
    bool with_other = false, no_grid = false, quiet = false;
    std::string rejection_text = "auto";
    std::size_t max_per_class = 0, synthetic_per_kind = 0, synthetic_other_per_kind = 0;
    po::options_description options(
        "Usage: pcl_grasp_eval [--manifest PATH] [options]\n"
        "Cross-validates the one-vs-rest SVM classifier on the objects of a dataset manifest and "
        "prints the results as Markdown (and JSON with --json)");
    options.add_options()("help,h", "show this help")(
        "manifest", po::value(&manifest_path)->default_value("../shared/datasets/manifest.tsv"),
        "dataset manifest.tsv (paths relative to its folder)")(
        "signatures", po::value(&signatures_text)->default_value("ours,esf,vfh"),
        "comma-separated signature names (registry names, e.g. ours, esf, vfh, ours+esf)")(
        "kernels", po::value(&kernels_text)->default_value("linear,quadratic,rbf"),
        "comma-separated kernels: linear, quadratic, rbf")(
        "splits", po::value(&splits_text)->default_value("cv,holdout,source"),
        "comma-separated splits: cv (stratified group k-fold), holdout (3/4 - 1/4), source "
        "(leave one source out); none: no mesh protocol (with --real)")(
        "views", po::value(&views_text)->default_value("full,partial"),
        "comma-separated tested views: full, partial")(
        "folds", po::value(&base.folds)->default_value(base.folds), "k of the k-fold split")(
        "repeats", po::value(&base.repeats)->default_value(base.repeats),
        "repetitions of cv and holdout with seeds seed, seed+1, ...")(
        "seed", po::value(&base.seed)->default_value(base.seed), "split seed")(
        "no-grid", po::bool_switch(&no_grid),
        "use --C/--gamma as given instead of a nested grid search")(
        "C", po::value(&base.parameters.C)->default_value(base.parameters.C), "SVM C without grid")(
        "gamma", po::value(&base.parameters.gamma)->default_value(base.parameters.gamma),
        "kernel gamma without grid (0: 1 / number of features)")(
        "other", po::bool_switch(&with_other),
        "also evaluate with the 'other' objects added (negatives in training; correct when "
        "rejected as unknown)")(
        "rejection-margin", po::value(&rejection_text)->default_value(rejection_text),
        "with --other: below this largest margin a view is 'unknown'; auto: chosen on each "
        "training side by its inner 3-fold CV (the balanced accuracy of known and other views)")(
        "synthetic", po::value(&synthetic_per_kind)->default_value(0),
        "add this many generated objects of each household kind to every training side (never "
        "tested)")(
        "synthetic-other", po::value(&synthetic_other_per_kind)->default_value(0),
        "with --other: add this many generated balls, ellipsoids, boxes and bars ('other') to "
        "every training side (never tested)")(
        "max-per-class", po::value(&max_per_class)->default_value(0),
        "use at most this many objects per label (0: all), for quick runs")(
        "real", po::value(&real_paths)->composing(),
        "a real-data manifest (real_segments/ or real_views/ manifest.tsv; repeatable): each "
        "physical instance is tested by a model trained on every object's views plus the real "
        "views of every other instance (--sensor-origin and --no-sensor-origin apply to them)")(
        "real-segments", po::value(&real_segment_paths)->composing(), "the same as --real")(
        "no-real-training", po::bool_switch(&no_real_training),
        "with --real: train on the meshes alone (one model tests every instance)")(
        "real-max-views", po::value(&real_max_views)->default_value(0),
        "with --real: at most this many training views per real instance (0: all)")(
        "test-renderer", po::value(&test_renderer_name),
        "test partial views made by this renderer alone (scanner or hpr), noise scale 1; "
        "--renderers and --noise-scale-* then make only the training views")(
        "test-without-artefacts", po::bool_switch(&test_without_artefacts),
        "with --test-renderer: tested views without grazing dropout, edge shadows and the "
        "--min-height cut (an ideal camera)")(
        "json", po::value(&json_path), "write every result as JSON to this file")(
        "markdown,o", po::value(&markdown_path), "write the Markdown report here, not to stdout")(
        "quiet,q", po::bool_switch(&quiet), "no progress bars");
    pcl_grasp_apps::addViewOptions(options, view_parameters, preprocessing);
    // The camera position matters to the signatures that use a viewpoint (VFH).
    pcl_grasp_apps::SensorOriginOptions sensor_origin_options;
    sensor_origin_options.add(options);
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, options), vm);
    if (vm.count("help")) {
      std::cout << options << std::endl;
      return 0;
    }
    po::notify(vm);
    const pcl_grasp::SensorOriginPolicy sensor_policy = sensor_origin_options.policy();
    base.grid = !no_grid;
    const pcl_grasp_apps::RejectionOption rejection =
        pcl_grasp_apps::parseRejectionOption(rejection_text);

    const auto signature_names = splitList(signatures_text);
    std::vector<SvmParameters::Kernel> kernels;
    for (const auto& name : splitList(kernels_text))
      kernels.push_back(kernelFromName(name));
    std::vector<SplitKind> splits;
    if (splits_text != "none")
      for (const auto& name : splitList(splits_text))
        splits.push_back(parseSplitKind(name));
    std::vector<ViewProtocol> view_kinds;
    for (const auto& name : splitList(views_text))
      view_kinds.push_back(parseViewProtocol(name));
    for (const auto& name : signature_names)
      makeSignatureEstimator(name);  // unknown names fail before the long work starts
    if (!test_renderer_name.empty())
      parseViewRenderer(test_renderer_name);
    if (test_without_artefacts && test_renderer_name.empty())
      throw ParameterError("--test-without-artefacts needs --test-renderer");
    real_paths.insert(real_paths.end(), real_segment_paths.begin(), real_segment_paths.end());
    std::vector<RealSegmentEntry> segments;
    std::vector<std::string> real_sets;
    for (const auto& path : real_paths) {
      const auto entries = readRealSegmentManifest(path);
      for (const auto& e : entries)
        if (std::find(real_sets.begin(), real_sets.end(), e.set) == real_sets.end())
          real_sets.push_back(e.set);
      segments.insert(segments.end(), entries.begin(), entries.end());
    }
    if (splits.empty() && segments.empty())
      throw ParameterError("--splits none needs --real");

    pcl_grasp_apps::ProgressBar bar(!quiet);
    const auto started = std::chrono::steady_clock::now();
    std::vector<std::string> labels_used = kClasses;
    if (with_other)
      labels_used.push_back("other");
    auto objects = scorableForClasses(readManifest(manifest_path), labels_used);
    if (max_per_class > 0) {
      std::map<std::string, std::size_t> taken;
      std::vector<ManifestEntry> kept;
      for (const auto& e : objects)
        if (taken[e.label]++ < max_per_class)
          kept.push_back(e);
      objects = kept;
    }
    if (objects.empty())
      throw InputError(manifest_path + ": no scorable objects of the classes bottle, plate, mug");

    const bool need_partial =
        !segments.empty() ||
        std::find(view_kinds.begin(), view_kinds.end(), ViewProtocol::partial) != view_kinds.end();
    const DatasetViews full_views =
        makeDatasetViews(objects, ViewProtocol::full, view_parameters,
                         [&](std::size_t d, std::size_t t) { bar.update("full views", d, t); });
    DatasetViews partial_views;
    if (need_partial)
      partial_views = makeDatasetViews(
          objects, ViewProtocol::partial, view_parameters,
          [&](std::size_t d, std::size_t t) { bar.update("partial views", d, t); });
    for (const auto& failure : full_views.failures)
      std::cerr << "pcl_grasp_eval: warning: " << failure << '\n';
    // Partial views of mugs that do not show the handle are tested apart (and never trained on).
    const auto splitHiddenHandleViews = [&](DatasetViews& views) {
      DatasetViews hidden;
      hidden.views.resize(objects.size());
      for (std::size_t i = 0; i < objects.size() && need_partial; ++i) {
        if (objects[i].label != "mug" || views.views[i].empty())
          continue;
        const auto visible =
            handleVisibleInViews(loadUprightMesh(objects[i]), views.views[i], views.poses[i]);
        auto& kept = views.views[i];
        std::vector<pcl::PointCloud<pcl::PointXYZ>> shown;
        for (std::size_t v = 0; v < kept.size(); ++v)
          (visible[v] ? shown : hidden.views[i]).push_back(std::move(kept[v]));
        kept = std::move(shown);
      }
      return hidden;
    };
    DatasetViews hidden_handle_views = splitHiddenHandleViews(partial_views);
    std::optional<DatasetViews> tested_partial_views;
    if (!test_renderer_name.empty() && need_partial) {
      ViewProtocolParameters test_parameters = view_parameters;
      test_parameters.renderers = {parseViewRenderer(test_renderer_name)};
      // One fixed camera, as unseen data has: the training noise range does not apply.
      test_parameters.min_noise_scale = test_parameters.max_noise_scale = 1.0;
      if (test_without_artefacts)
        test_parameters.artefact_fraction = 0.0;  // an ideal camera at the same poses
      tested_partial_views = makeDatasetViews(
          objects, ViewProtocol::partial, test_parameters,
          [&](std::size_t d, std::size_t t) { bar.update("tested partial views", d, t); });
      hidden_handle_views = splitHiddenHandleViews(*tested_partial_views);
    }

    std::size_t hidden_handle_count = 0;
    for (const auto& views : hidden_handle_views.views)
      hidden_handle_count += views.size();
    std::vector<std::size_t> three_class_objects;
    std::vector<ManifestEntry> three_class_entries;
    for (std::size_t i = 0; i < objects.size(); ++i)
      if (objects[i].label != "other") {
        three_class_objects.push_back(i);
        three_class_entries.push_back(objects[i]);
      }

    auto synthetic = makeSyntheticTrainingObjects(synthetic_per_kind, view_parameters.seed);
    if (with_other)
      for (auto& object : makeSyntheticOtherObjects(synthetic_other_per_kind, view_parameters.seed))
        synthetic.push_back(std::move(object));
    std::vector<std::string> synthetic_names, synthetic_labels;
    for (const auto& object : synthetic) {
      synthetic_names.push_back(object.name);
      synthetic_labels.push_back(object.label);
    }
    const DatasetViews synthetic_full =
        makeSyntheticViews(synthetic, ViewProtocol::full, view_parameters);
    DatasetViews synthetic_partial;
    if (need_partial)
      synthetic_partial = makeSyntheticViews(synthetic, ViewProtocol::partial, view_parameters);

    std::vector<Row> rows;
    std::vector<RealDataRow> real_rows;
    std::map<std::string, std::map<std::string, std::size_t>> real_wrong;
    std::map<std::string, std::pair<double, std::size_t>> signature_cost;
    for (const auto& signature_name : signature_names) {
      const auto signature = makeSignatureEstimator(signature_name);
      const auto names = manifestNames(objects);
      const auto labels = manifestLabels(objects);
      ExperimentData all;
      all.entries = objects;
      all.full = computeFeatureTable(full_views.views, labels, names, *signature, preprocessing);
      if (need_partial)
        all.partial = computeFeatureTable(partial_views.views, labels, names, *signature,
                                          preprocessing);
      else
        all.partial.entry_names = all.full.entry_names;
      all.apart_partial = computeFeatureTable(hidden_handle_views.views, labels, names,
                                              *signature, preprocessing);
      if (tested_partial_views)
        all.tested_partial = computeFeatureTable(tested_partial_views->views, labels, names,
                                                 *signature, preprocessing);
      signature_cost[signature_name] = {
          all.full.compute_microseconds + all.partial.compute_microseconds,
          all.full.rows.size() + all.partial.rows.size()};
      for (const auto& failure : all.full.failures)
        std::cerr << "pcl_grasp_eval: warning: " << signature_name << ": " << failure << '\n';
      for (const auto& failure : all.partial.failures)
        std::cerr << "pcl_grasp_eval: warning: " << signature_name << ": " << failure << '\n';

      // The three-class data: objects renumbered 0..n-1 in three_class_objects order.
      ExperimentData three;
      three.entries = three_class_entries;
      std::map<std::size_t, std::size_t> renumber;
      for (std::size_t k = 0; k < three_class_objects.size(); ++k)
        renumber[three_class_objects[k]] = k;
      for (auto [source, target] : {std::make_pair(&all.full, &three.full),
                                    std::make_pair(&all.partial, &three.partial),
                                    std::make_pair(&all.apart_partial, &three.apart_partial)}) {
        *target = source->subset(three_class_objects);
        for (auto& o : target->object)
          o = renumber.at(o);
      }
      if (all.tested_partial) {
        three.tested_partial = all.tested_partial->subset(three_class_objects);
        for (auto& o : three.tested_partial->object)
          o = renumber.at(o);
      }

      // Generated objects train only; their object indices follow each data set's entries.
      const FeatureTable synthetic_full_table = computeFeatureTable(
          synthetic_full.views, synthetic_labels, synthetic_names, *signature, preprocessing);
      FeatureTable synthetic_partial_table;
      synthetic_partial_table.entry_names = synthetic_full_table.entry_names;
      if (need_partial)
        synthetic_partial_table = computeFeatureTable(
            synthetic_partial.views, synthetic_labels, synthetic_names, *signature, preprocessing);
      for (ExperimentData* data : {&three, &all}) {
        data->extra_full = synthetic_full_table;
        data->extra_partial = synthetic_partial_table;
        for (FeatureTable* table : {&data->extra_full, &data->extra_partial}) {
          if (data == &three)  // generated "other" objects are negatives of the open set only
            *table = table->subset(objectsOfClasses(*table, kClasses));
          for (auto& o : table->object)
            o += data->entries.size();
        }
      }

      std::vector<std::pair<std::string, const ExperimentData*>> datasets = {
          {"3 classes", &three}};
      if (with_other)
        datasets.emplace_back("3 classes + other", &all);
      for (const auto& [objects_name, data] : datasets)
        for (const auto split : splits)
          for (const auto views : view_kinds)
            for (const auto kernel : kernels) {
              ExperimentSpec spec = base;
              spec.split = split;
              spec.views = views;
              spec.parameters.kernel = kernel;
              if (data == &all) {
                spec.parameters.rejection_margin = rejection.margin;
                spec.calibrate_rejection = rejection.calibrate;
              }
              const std::string label = signature_name + " " + kernelName(kernel) + " " +
                                        toString(split) + " " + toString(views);
              rows.push_back({signature_name, objects_name,
                              runExperiment(*data, spec, [&](std::size_t d, std::size_t t) {
                                bar.update(label, d, t);
                              })});
            }

      if (!segments.empty()) {
        const auto real = computeRealViewRows(
            segments, *signature, preprocessing,
            [&](pcl::PointCloud<pcl::PointXYZ>& cloud) {
              const auto camera =
                  chooseSensorOrigin(sensor_policy, cloud.sensor_origin_.head<3>(), 1.0).origin;
              cloud.sensor_origin_.setZero();
              if (camera)
                cloud.sensor_origin_.head<3>() = *camera;
            },
            [&](std::size_t d, std::size_t t) { bar.update(signature_name + " real views", d, t); });
        for (const auto& failure : real.failures)
          std::cerr << "pcl_grasp_eval: warning: " << signature_name << ": " << failure << '\n';
        for (const auto kernel : kernels)
          for (const auto& [objects_name, data] : datasets) {
            RealDataSpec spec;
            spec.parameters = base.parameters;
            spec.parameters.kernel = kernel;
            spec.with_other = data == &all;
            if (spec.with_other) {
              spec.parameters.rejection_margin = rejection.margin;
              spec.calibrate_rejection = rejection.calibrate;
            }
            spec.real_training = !no_real_training;
            spec.max_views_per_instance = real_max_views;
            spec.grid = base.grid;
            spec.grid_values = base.grid_values;
            spec.seed = base.seed;
            RealDataRow row{signature_name, kernelName(kernel), objects_name, {}, {}};
            const std::string label = signature_name + " " + row.kernel + " real, " + objects_name;
            row.result = runRealDataProtocol(*data, real, spec, [&](std::size_t d, std::size_t t) {
              bar.update(label, d, t);
            });
            for (const auto& set : real_sets)
              row.scores.emplace_back(set, scoreRealOutcomes(row.result, real, kClasses, set));
            row.scores.emplace_back("pooled", scoreRealOutcomes(row.result, real, kClasses));
            for (const auto& o : row.result.outcomes) {
              const auto& e = real.entries[o.row];
              const bool known =
                  std::find(kClasses.begin(), kClasses.end(), e.classLabel()) != kClasses.end();
              if (known ? o.predicted != e.classLabel() : o.predicted != kUnknownLabel)
                ++real_wrong[row.signature + ", " + row.kernel + ", " + objects_name]
                            [e.instance_key + ": " + e.label + " -> " + o.predicted];
            }
            real_rows.push_back(std::move(row));
          }
      }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

    // Markdown report.
    std::map<std::string, std::size_t> class_counts;
    for (const auto& e : objects)
      ++class_counts[e.label];
    std::ostringstream md;
    md << "# Classifier evaluation\n\nManifest `" << manifest_path << "`: " << objects.size()
       << " scorable objects (";
    bool first = true;
    for (const auto& [label, n] : class_counts) {
      md << (first ? "" : ", ") << label << ' ' << n;
      first = false;
    }
    md << "). Full views: " << view_parameters.full_points << " surface points; partial views: "
       << view_parameters.partial_views << " per object (renderers "
       << toString(view_parameters.renderers) << ", depth noise x["
       << view_parameters.min_noise_scale << ", " << view_parameters.max_noise_scale
       << "], elevation " << view_parameters.min_elevation_deg << "-"
       << view_parameters.max_elevation_deg << " deg, grazing dropout above "
       << view_parameters.max_incidence_deg << " deg, edge shadow "
       << view_parameters.edge_shadow_px << " px, points from " << view_parameters.min_height_m
       << " m above the table, in " << view_parameters.artefact_fraction << " of the views), "
       << partial_views.skipped_views
       << " skipped, " << hidden_handle_count << " mug views without the handle tested apart"
       << (tested_partial_views ? "; tested partial views by " + test_renderer_name + " only" +
                                      (test_without_artefacts ? " (ideal camera), " : ", ") +
                                      std::to_string(tested_partial_views->skipped_views) +
                                      " skipped"
                                : std::string())
       << ". "
       << (synthetic.empty() ? std::string()
                             : std::to_string(synthetic.size()) +
                                   " generated objects added to every training side. ") << base.folds << "-fold CV and holdout "
       << "repeated " << base.repeats << "x from seed " << base.seed << "; dup groups kept on one "
       << "side; " << (base.grid ? "C, gamma, degree by nested 3-fold grid search" : "no grid search")
       << ". Preprocessing of every view: " << preprocessing.toString()
       << ". Accuracy is over tested views (mean +- sd over repeats). " << std::fixed
       << std::setprecision(0) << seconds << " s.\n\n";
    md << "## Summary\n\n| objects | split | views | signature | kernel | accuracy | per object | "
          "test views | parameters |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& row : rows) {
      const auto& r = row.result;
      const auto [mean, deviation] = meanAndDeviation(r.repeat_accuracy);
      md << "| " << row.objects << " | " << toString(r.spec.split) << " | "
         << toString(r.spec.views) << " | " << row.signature << " | "
         << kernelName(r.spec.parameters.kernel) << " | " << percent(r.pooled.accuracy);
      if (r.repeat_accuracy.size() > 1)
        md << " (" << percent(mean) << " +- " << percent(deviation) << ")";
      md << " | " << percent(r.pooled.object_accuracy) << " | " << r.pooled.outcomes.size()
         << " | " << describeParameters(r.chosen) << " |\n";
    }
    md << "\n## Known and other views, and mugs that do not show their handle\n\n"
          "Known: views of bottles, plates and mugs answered with their class (a rejected one is "
          "wrong). Other: views of other objects answered `unknown`. Partial views of a mug that "
          "show less than a tenth of its handle (`handleVisibleInViews`) are tested apart, never "
          "trained on, and counted in neither.\n\n"
          "| objects | split | views | signature | kernel | known right | other rejected | "
          "hidden-handle mug views (apart) |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& row : rows) {
      const auto& r = row.result;
      const OpenSetCounts c = openSetCounts(r.pooled);
      md << "| " << row.objects << " | " << toString(r.spec.split) << " | "
         << toString(r.spec.views) << " | " << row.signature << " | "
         << kernelName(r.spec.parameters.kernel) << " | " << c.known_right << "/" << c.known
         << " (" << percent(c.known ? double(c.known_right) / c.known : 0.0) << ") | ";
      if (c.other)
        md << c.other_rejected << "/" << c.other << " ("
           << percent(double(c.other_rejected) / c.other) << ")";
      else
        md << "-";
      md << " | ";
      if (c.apart.empty())
        md << "-";
      for (auto it = c.apart.begin(); it != c.apart.end(); ++it)
        md << (it == c.apart.begin() ? "" : ", ") << it->first << " " << it->second;
      md << " |\n";
    }
    md << "\n## Signature cost\n\n| signature | mean time per view |\n|---|---|\n";
    for (const auto& [name, cost] : signature_cost)
      md << "| " << name << " | " << std::setprecision(2)
         << (cost.second ? cost.first / cost.second / 1000.0 : 0.0) << " ms |\n";
    if (!real_rows.empty()) {
      std::map<std::string, std::pair<std::size_t, std::size_t>> instance_views;  // all, scored
      for (const auto& e : segments) {
        ++instance_views[e.instance_key].first;
        instance_views[e.instance_key].second += isRealTestRow(e, kClasses, with_other);
      }
      md << "\n## Real data by instance\n\nManifests:";
      for (const auto& path : real_paths)
        md << " `" << path << "`";
      md << ". "
         << (no_real_training
                 ? "One model trained on every object's full and partial views (no real view) "
                   "tests every instance. "
                 : "Each instance is tested by a model trained on every object's full and partial "
                   "views plus the real views of every other instance (never the same physical "
                   "object on both sides)" +
                       (real_max_views ? ", at most " + std::to_string(real_max_views) +
                                             " training views per instance. "
                                       : std::string(". ")))
         << (!base.grid           ? ""
             : no_real_training ? "C, gamma, degree by the same nested 3-fold grid search over "
                                  "objects. "
                                : "C, gamma, degree by the same nested 3-fold grid search, over "
                                  "objects and the training side's real instances. ")
         << "Ambiguous views are not scored; mugs whose handle the camera cannot see are counted "
            "apart (never trained as mugs). With other: the other objects train as negatives and "
            "are right only when rejected (margin "
         << (rejection.calibrate ? std::string("chosen by the inner folds")
                                 : jsonNumber(rejection.margin))
         << ").\n\nInstances (views, scored):";
      for (const auto& [key, n] : instance_views)
        md << " `" << key << "` " << n.first << ", " << n.second << ";";
      md << "\n\n| signature | kernel | objects | set | 3 classes | other rejected | all | "
            "hidden-handle mugs called |\n|---|---|---|---|---|---|---|---|\n";
      for (const auto& row : real_rows)
        for (const auto& [set, score] : row.scores)
          md << "| " << row.signature << " | " << row.kernel << " | " << row.objects << " | "
             << set << " | " << ratio(score.class_correct, score.class_total) << " | "
             << (score.other_total ? ratio(score.other_correct, score.other_total) : "-") << " | "
             << ratio(score.correct, score.total) << " | " << hiddenHandleText(score) << " |\n";
      for (const auto& row : real_rows) {
        const std::string key = row.signature + ", " + row.kernel + ", " + row.objects;
        std::vector<SvmParameters> chosen;
        for (const auto& m : row.result.models)
          chosen.push_back(m.parameters);
        md << "\n" << key << ": " << describeParameters(chosen) << ". Wrong:";
        for (const auto& [what, n] : real_wrong[key])
          md << " `" << what << "` " << n << ";";
        md << '\n';
      }
    }
    md << "\n## Details (paper's Table 2 layout: each binary SVM's errors, precision, recall, F1)"
          "\n";
    for (const auto& row : rows) {
      const auto& r = row.result;
      md << "\n### " << row.objects << ", " << toString(r.spec.split) << ", "
         << toString(r.spec.views) << " views, " << row.signature << ", "
         << kernelName(r.spec.parameters.kernel) << ": " << percent(r.pooled.accuracy) << "\n\n"
         << tableTwo(r.pooled) << '\n'
         << r.pooled.confusion.toMarkdown();
      const auto wrong =
          misclassified(r.pooled, row.objects == "3 classes" ? three_class_entries : objects);
      if (!wrong.empty()) {
        md << "\nMisclassified (" << wrong.size() << "):";
        for (const auto& w : wrong)
          md << " `" << w << "`;";
        md << '\n';
      }
    }
    if (markdown_path.empty())
      std::cout << md.str();
    else {
      std::ofstream out(markdown_path);
      out << md.str();
      if (!out)
        throw InputError(markdown_path + ": cannot write");
    }

    if (!json_path.empty()) {
      std::ofstream out(json_path);
      out << "{\"manifest\":" << jsonString(manifest_path) << ",\"objects\":" << objects.size()
          << ",\"seconds\":" << jsonNumber(seconds)
          << ",\"renderers\":" << jsonString(toString(view_parameters.renderers))
          << ",\"test_renderer\":"
          << jsonString(test_renderer_name.empty() ? toString(view_parameters.renderers)
                                                   : test_renderer_name)
          << ",\"results\":[";
      for (std::size_t i = 0; i < rows.size(); ++i)
        out << (i ? ",\n" : "\n")
            << resultJson(rows[i], rows[i].objects == "3 classes" ? three_class_entries : objects);
      out << "\n],\"real\":[";
      for (std::size_t i = 0; i < real_rows.size(); ++i) {
        const auto& row = real_rows[i];
        out << (i ? ",\n" : "\n") << "{\"signature\":" << jsonString(row.signature)
            << ",\"kernel\":" << jsonString(row.kernel) << ",\"objects\":" << jsonString(row.objects)
            << ",\"real_training\":" << (no_real_training ? "false" : "true") << ",\"sets\":{";
        for (std::size_t k = 0; k < row.scores.size(); ++k)
          out << (k ? "," : "") << jsonString(row.scores[k].first) << ":"
              << scoreJson(row.scores[k].second);
        out << "},\"parameters\":"
            << pcl_grasp_apps::jsonArray(row.result.models, [](const RealInstanceModel& m) {
                 return "{\"instance\":" + jsonString(m.instance) + ",\"parameters\":" +
                        jsonString(m.parameters.toString()) +
                        ",\"training_rows\":" + std::to_string(m.training_rows) +
                        ",\"real_training_rows\":" + std::to_string(m.real_training_rows) + "}";
               })
            << "}";
      }
      out << "]}\n";
      if (!out)
        throw InputError(json_path + ": cannot write");
    }
    return 0;
  });
}
