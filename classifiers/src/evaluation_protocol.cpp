#include <pcl_grasp/classifiers/evaluation_protocol.h>

#include <pcl_grasp/classifiers/dataset_split.h>
#include <pcl_grasp/classifiers/rejection_calibration.h>
#include <pcl_grasp/core/errors.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace pcl_grasp
{
const char*
toString(SplitKind kind)
{
  switch (kind) {
  case SplitKind::cv:
    return "cv";
  case SplitKind::holdout:
    return "holdout";
  case SplitKind::source:
    return "source";
  }
  return "?";
}

SplitKind
parseSplitKind(const std::string& name)
{
  for (const SplitKind kind : {SplitKind::cv, SplitKind::holdout, SplitKind::source})
    if (name == toString(kind))
      return kind;
  throw ParameterError("unknown split '" + name + "' (valid: cv, holdout, source)");
}

std::pair<double, double>
meanAndDeviation(const std::vector<double>& values)
{
  if (values.empty())
    return {0.0, 0.0};
  const double mean =
      std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  if (values.size() < 2)
    return {mean, 0.0};
  double sum = 0.0;
  for (const double v : values)
    sum += (v - mean) * (v - mean);
  return {mean, std::sqrt(sum / static_cast<double>(values.size() - 1))};
}

namespace
{
std::vector<std::size_t>
pick(const std::vector<std::size_t>& indices, const std::vector<std::size_t>& positions)
{
  std::vector<std::size_t> picked;
  picked.reserve(positions.size());
  for (const auto p : positions)
    picked.push_back(indices[p]);
  return picked;
}

template <typename T>
std::vector<T>
pickValues(const std::vector<T>& values, const std::vector<std::size_t>& indices)
{
  std::vector<T> picked;
  picked.reserve(indices.size());
  for (const auto i : indices)
    picked.push_back(values[i]);
  return picked;
}


/** Test-object sets of one pass of the split. */
std::vector<std::vector<std::size_t>>
outerFolds(const ExperimentSpec& spec, const std::vector<ManifestEntry>& entries, unsigned seed)
{
  const auto labels = manifestLabels(entries);
  const auto groups = manifestGroups(entries);
  switch (spec.split) {
  case SplitKind::cv:
    return stratifiedGroupKFold(labels, groups, spec.folds, seed);
  case SplitKind::holdout:
    return {holdoutSplit(labels, groups, 0.25, seed).test};
  case SplitKind::source: {
    std::map<std::string, std::vector<std::size_t>> by_source;
    for (std::size_t i = 0; i < entries.size(); ++i)
      by_source[entries[i].source].push_back(i);
    std::vector<std::vector<std::size_t>> folds;
    for (auto& [source, objects] : by_source)
      folds.push_back(objects);
    if (folds.size() < 2)
      throw ParameterError("source split: the objects come from fewer than 2 sources");
    return folds;
  }
  }
  return {};
}

}  // namespace

ExperimentResult
runExperiment(const ExperimentData& data, const ExperimentSpec& spec,
              const std::function<void(std::size_t, std::size_t)>& progress)
{
  if (data.entries.empty())
    throw InputError("runExperiment: no objects");
  if (spec.repeats == 0)
    throw ParameterError("runExperiment: repeats must be at least 1");
  spec.parameters.validate();

  // Every view of the training objects trains, whichever kind is tested (the shipped model's
  // recipe): a full-view test then also sees a model that learnt from partial views.
  FeatureTable train_table = data.full;
  train_table.append(data.partial);
  const FeatureTable* test_table = &data.full;
  if (spec.views == ViewProtocol::partial)
    test_table = data.tested_partial ? &*data.tested_partial : &data.partial;
  std::vector<std::size_t> extra_objects;
  for (const FeatureTable* extra : {&data.extra_full, &data.extra_partial}) {
    if (extra->rows.empty())
      continue;
    train_table.append(*extra);
    for (const auto object : extra->object) {
      if (object < data.entries.size())
        throw InputError("runExperiment: an extra training row has object index " +
                         std::to_string(object) + ", which is a tested object");
      extra_objects.push_back(object);
    }
  }
  std::sort(extra_objects.begin(), extra_objects.end());
  extra_objects.erase(std::unique(extra_objects.begin(), extra_objects.end()), extra_objects.end());

  ExperimentResult result;
  result.spec = spec;
  std::vector<EvaluationResult> passes;
  const std::size_t repeats = spec.split == SplitKind::source ? 1 : spec.repeats;
  const auto labels = manifestLabels(data.entries);
  const auto groups = manifestGroups(data.entries);

  std::vector<std::size_t> dataset_objects(data.entries.size());
  std::iota(dataset_objects.begin(), dataset_objects.end(), std::size_t{0});
  std::vector<std::vector<std::vector<std::size_t>>> all_folds;
  for (std::size_t r = 0; r < repeats; ++r)
    all_folds.push_back(outerFolds(spec, data.entries, spec.seed + static_cast<unsigned>(r)));
  std::size_t total_steps = 0, done_steps = 0;
  for (const auto& folds : all_folds)
    total_steps += folds.size();

  EvaluationAccumulator pool(spec.classes);
  for (std::size_t r = 0; r < repeats; ++r) {
    EvaluationAccumulator pass(spec.classes);
    for (const auto& test_objects : all_folds[r]) {
      const std::vector<std::size_t> tested_side_objects =
          complementOf(dataset_objects, test_objects);
      std::vector<std::size_t> train_objects = tested_side_objects;
      train_objects.insert(train_objects.end(), extra_objects.begin(), extra_objects.end());
      SvmParameters parameters = spec.parameters;
      if (spec.grid || spec.calibrate_rejection) {
        // Inner folds over the dataset's objects only: generated objects always train.
        const auto inner_positions = stratifiedGroupKFold(
            pickValues(labels, tested_side_objects), pickValues(groups, tested_side_objects),
            std::min<std::size_t>(3, tested_side_objects.size()), spec.seed + 1000);
        std::vector<std::vector<std::size_t>> inner;
        for (const auto& positions : inner_positions)
          inner.push_back(pick(tested_side_objects, positions));
        if (spec.grid)
          parameters = gridSearch(train_table, train_objects, inner, spec.classes,
                                  spec.parameters, spec.grid_values);
        // On the training renderer's views of the tested kind: a renderer kept for testing
        // (tested_partial) must not choose the threshold.
        if (spec.calibrate_rejection)
          parameters.rejection_margin =
              calibrateRejectionMargin(
                  train_table, spec.views == ViewProtocol::partial ? data.partial : data.full,
                  train_objects, inner, spec.classes, parameters)
                  .margin;
      }
      result.chosen.push_back(parameters);
      pass.addSplit(train_table, train_objects, *test_table, test_objects, parameters,
                    spec.views == ViewProtocol::partial ? &data.apart_partial : nullptr);
      if (progress)
        progress(++done_steps, total_steps);
    }
    result.repeat_accuracy.push_back(pass.result().accuracy);
    pool.merge(pass);
  }
  result.pooled = pool.result();
  return result;
}

}  // namespace pcl_grasp
