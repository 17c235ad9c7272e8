#include <pcl_grasp/classifiers/real_data_protocol.h>

#include <pcl_grasp/classifiers/dataset_split.h>
#include <pcl_grasp/classifiers/one_vs_rest_svm.h>
#include <pcl_grasp/classifiers/rejection_calibration.h>
#include <pcl_grasp/core/errors.h>

#include <algorithm>
#include <map>

namespace pcl_grasp
{
namespace
{
bool
contains(const std::vector<std::string>& list, const std::string& item)
{
  return std::find(list.begin(), list.end(), item) != list.end();
}

/** Instance keys in the order they first appear. */
std::vector<std::string>
instancesOf(const RealViewRows& real)
{
  std::vector<std::string> keys;
  for (const auto& e : real.entries)
    if (!contains(keys, e.instance_key))
      keys.push_back(e.instance_key);
  return keys;
}

/** One above the largest object index of the mesh tables (at least the number of entries). */
std::size_t
realObjectBase(const ExperimentData& meshes)
{
  std::size_t base = meshes.entries.size();
  for (const FeatureTable* t :
       {&meshes.full, &meshes.partial, &meshes.extra_full, &meshes.extra_partial})
    for (const auto o : t->object)
      base = std::max(base, o + 1);
  return base;
}

const std::vector<std::string>&
columnNames(const ExperimentData& meshes, const RealViewRows& real)
{
  for (const FeatureTable* t :
       {&meshes.full, &meshes.partial, &meshes.extra_full, &meshes.extra_partial})
    if (!t->rows.empty())
      return t->entry_names;
  return real.entry_names;
}
}  // namespace

RealViewRows
computeRealViewRows(const std::vector<RealSegmentEntry>& entries, SignatureEstimator& signature,
                    const ViewPreprocessing& preprocessing,
                    const std::function<void(pcl::PointCloud<pcl::PointXYZ>&)>& set_camera,
                    const std::function<void(std::size_t, std::size_t)>& progress)
{
  RealViewRows result;
  result.entries = entries;
  result.entry_names = signature.entryNames();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    std::vector<float> row;
    try {
      const auto cloud = loadRealSegment(entries[i]);
      if (set_camera)
        set_camera(*cloud);
      row = signature.compute(prepareForSignature(*cloud, preprocessing));
    }
    catch (const InputError& error) {
      result.failures.push_back(entries[i].file + ": " + error.what());
    }
    result.rows.push_back(std::move(row));
    if (progress)
      progress(i + 1, entries.size());
  }
  return result;
}

bool
isRealTrainingRow(const RealSegmentEntry& entry, const std::vector<std::string>& classes,
                  bool with_other)
{
  if (entry.ambiguous || entry.hasHiddenHandle())
    return false;
  return contains(classes, entry.label) || (with_other && entry.label == "other");
}

bool
isRealTestRow(const RealSegmentEntry& entry, const std::vector<std::string>& classes,
              bool with_other)
{
  if (entry.ambiguous)
    return false;
  return contains(classes, entry.label) ||
         (entry.hasHiddenHandle() && contains(classes, entry.classLabel())) ||
         (with_other && entry.label == "other");
}

FeatureTable
realTrainingTable(const ExperimentData& meshes, const RealViewRows& real, const RealDataSpec& spec,
                  const std::string& test_instance)
{
  FeatureTable table;
  table.entry_names = columnNames(meshes, real);
  for (const FeatureTable* t :
       {&meshes.full, &meshes.partial, &meshes.extra_full, &meshes.extra_partial})
    if (!t->rows.empty())
      table.append(*t);
  if (!spec.real_training)
    return table;
  const auto instances = instancesOf(real);
  const std::size_t base = realObjectBase(meshes);
  std::vector<std::vector<std::size_t>> usable(instances.size());
  for (std::size_t i = 0; i < real.entries.size(); ++i) {
    const auto& e = real.entries[i];
    if (e.instance_key != test_instance && !real.rows[i].empty() &&
        isRealTrainingRow(e, spec.classes, spec.with_other))
      usable[static_cast<std::size_t>(
                 std::find(instances.begin(), instances.end(), e.instance_key) -
                 instances.begin())]
          .push_back(i);
  }
  std::vector<bool> take(real.entries.size(), false);
  for (const auto& rows : usable) {
    const std::size_t n = spec.max_views_per_instance == 0
                              ? rows.size()
                              : std::min(rows.size(), spec.max_views_per_instance);
    for (std::size_t j = 0; j < n; ++j)
      take[rows[j * rows.size() / n]] = true;
  }
  for (std::size_t i = 0; i < real.entries.size(); ++i) {
    const auto& e = real.entries[i];
    if (!take[i])
      continue;
    if (!table.entry_names.empty() && real.rows[i].size() != table.entry_names.size())
      throw InputError(e.file + ": its signature row has " + std::to_string(real.rows[i].size()) +
                       " values, the mesh rows " + std::to_string(table.entry_names.size()));
    const auto k = static_cast<std::size_t>(
        std::find(instances.begin(), instances.end(), e.instance_key) - instances.begin());
    table.rows.push_back(real.rows[i]);
    table.object.push_back(base + k);
    table.labels.push_back(e.label);
  }
  return table;
}

std::vector<std::vector<std::size_t>>
objectAndInstanceFolds(const ExperimentData& meshes, const RealViewRows& real,
                       const FeatureTable& train, std::size_t k, unsigned seed)
{
  const auto instances = instancesOf(real);
  const std::size_t base = realObjectBase(meshes);
  std::vector<std::string> labels = manifestLabels(meshes.entries);
  std::vector<std::string> groups = manifestGroups(meshes.entries);
  std::vector<std::size_t> unit_object(meshes.entries.size());
  for (std::size_t i = 0; i < unit_object.size(); ++i)
    unit_object[i] = i;
  std::map<std::size_t, std::string> real_label;  // the first training label of each instance
  for (std::size_t r = 0; r < train.rows.size(); ++r)
    if (train.object[r] >= base)
      real_label.emplace(train.object[r], train.labels[r]);
  for (const auto& [object, label] : real_label) {
    if (object - base >= instances.size())
      throw InputError("objectAndInstanceFolds: object " + std::to_string(object) +
                       " is no mesh object and no real instance");
    labels.push_back(label);
    groups.push_back(instances[object - base]);
    unit_object.push_back(object);
  }
  std::vector<std::vector<std::size_t>> folds;
  for (const auto& fold : stratifiedGroupKFold(labels, groups, k, seed)) {
    folds.emplace_back();
    for (const auto unit : fold)
      folds.back().push_back(unit_object[unit]);
    std::sort(folds.back().begin(), folds.back().end());
  }
  return folds;
}

RealDataResult
runRealDataProtocol(const ExperimentData& meshes, const RealViewRows& real,
                    const RealDataSpec& spec,
                    const std::function<void(std::size_t, std::size_t)>& progress)
{
  if (real.rows.size() != real.entries.size())
    throw InputError("runRealDataProtocol: " + std::to_string(real.rows.size()) + " rows for " +
                     std::to_string(real.entries.size()) + " real views");
  const auto instances = instancesOf(real);
  const std::size_t base = realObjectBase(meshes);
  std::vector<std::string> tested;
  for (const auto& e : real.entries)
    if (isRealTestRow(e, spec.classes, spec.with_other) && !contains(tested, e.instance_key))
      tested.push_back(e.instance_key);
  // Without real training rows every instance meets the same model: train it once.
  const std::vector<std::string> sides =
      spec.real_training ? tested : std::vector<std::string>{std::string()};

  RealDataResult result;
  for (std::size_t s = 0; s < sides.size(); ++s) {
    const FeatureTable train = realTrainingTable(meshes, real, spec, sides[s]);
    if (train.rows.empty())
      throw InputError("runRealDataProtocol: no training rows");

    SvmParameters parameters = spec.parameters;
    if (spec.grid || spec.calibrate_rejection) {
      std::vector<std::size_t> objects = train.object;
      std::sort(objects.begin(), objects.end());
      objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
      const auto inner =
          objectAndInstanceFolds(meshes, real, train, spec.inner_folds, spec.seed + 1000);
      if (spec.grid)
        parameters = gridSearch(train, objects, inner, spec.classes, parameters, spec.grid_values);
      if (spec.calibrate_rejection)
        parameters.rejection_margin =
            calibrateRejectionMargin(train, train, objects, inner, spec.classes, parameters).margin;
    }
    OneVsRestSvm svm;
    svm.train(train.rows, train.labels, spec.classes, parameters);

    RealInstanceModel model;
    model.instance = sides[s];
    model.parameters = parameters;
    model.training_rows = train.rows.size();
    model.real_training_rows = static_cast<std::size_t>(
        std::count_if(train.object.begin(), train.object.end(),
                      [&](std::size_t o) { return o >= base; }));
    result.models.push_back(model);

    for (std::size_t i = 0; i < real.entries.size(); ++i) {
      const auto& e = real.entries[i];
      if (!isRealTestRow(e, spec.classes, spec.with_other) ||
          (spec.real_training && e.instance_key != sides[s]))
        continue;
      result.outcomes.push_back(
          {i, real.rows[i].empty() ? std::string("error") : svm.predict(real.rows[i]).label});
    }
    if (progress)
      progress(s + 1, sides.size());
  }
  std::sort(result.outcomes.begin(), result.outcomes.end(),
            [](const RealOutcome& a, const RealOutcome& b) { return a.row < b.row; });
  return result;
}

RealDataScore
scoreRealOutcomes(const RealDataResult& result, const RealViewRows& real,
                  const std::vector<std::string>& classes, const std::string& set_name)
{
  RealDataScore score;
  for (const auto& o : result.outcomes) {
    const auto& e = real.entries.at(o.row);
    if (!set_name.empty() && e.set != set_name)
      continue;
    if (e.hasHiddenHandle()) {
      ++score.hidden_handle[o.predicted];
      continue;
    }
    const bool is_class = contains(classes, e.label);
    const bool ok = is_class ? o.predicted == e.label : o.predicted == kUnknownLabel;
    ++score.total;
    score.correct += ok;
    if (is_class) {
      ++score.class_total;
      score.class_correct += ok;
    }
    else {
      ++score.other_total;
      score.other_correct += ok;
    }
  }
  return score;
}

}  // namespace pcl_grasp
