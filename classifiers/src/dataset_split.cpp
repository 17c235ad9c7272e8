#include <pcl_grasp/classifiers/dataset_split.h>
#include <pcl_grasp/core/errors.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <set>

namespace pcl_grasp
{
namespace
{
struct Group
{
  std::vector<std::size_t> members;
  std::map<std::size_t, std::size_t> class_counts;  // class id -> members of that class
};

std::vector<Group>
collectGroups(const std::vector<std::string>& labels, const std::vector<std::string>& groups,
              std::vector<std::size_t>& class_totals, const std::string& who)
{
  if (labels.size() != groups.size())
    throw ParameterError(who + ": labels and groups differ in size (" +
                         std::to_string(labels.size()) + " and " + std::to_string(groups.size()) +
                         ")");
  std::map<std::string, std::size_t> class_id;
  std::map<std::string, std::size_t> group_id;
  std::vector<Group> result;
  class_totals.clear();
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const auto c = class_id.emplace(labels[i], class_id.size()).first->second;
    if (c == class_totals.size())
      class_totals.push_back(0);
    ++class_totals[c];
    std::size_t g;
    if (groups[i].empty()) {
      g = result.size();
    }
    else {
      const auto it = group_id.emplace(groups[i], result.size()).first;
      g = it->second;
    }
    if (g == result.size())
      result.emplace_back();
    result[g].members.push_back(i);
    ++result[g].class_counts[c];
  }
  return result;
}

/** Puts every group into one of the bins, bin b aiming at the share weights[b] of every class.
 * Returns the bin of each object. */
std::vector<std::size_t>
assignGroups(const std::vector<Group>& groups, const std::vector<std::size_t>& class_totals,
             std::size_t n_objects, const std::vector<double>& weights, unsigned seed)
{
  std::mt19937_64 engine(seed);
  std::vector<std::size_t> order(groups.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), engine);
  std::stable_sort(order.begin(), order.end(), [&groups](std::size_t a, std::size_t b) {
    return groups[a].members.size() > groups[b].members.size();
  });

  const std::size_t n_bins = weights.size();
  std::vector<std::vector<std::size_t>> counts(n_bins,
                                               std::vector<std::size_t>(class_totals.size(), 0));
  std::vector<std::size_t> sizes(n_bins, 0);
  std::vector<std::size_t> bin_of(n_objects, 0);
  std::vector<std::size_t> bins(n_bins);
  std::iota(bins.begin(), bins.end(), std::size_t{0});
  constexpr double eps = 1e-12;
  for (const std::size_t g : order) {
    const Group& group = groups[g];
    std::shuffle(bins.begin(), bins.end(), engine);
    std::size_t best = bins.front();
    double best_cost = 0.0, best_fill = 0.0;
    for (std::size_t j = 0; j < n_bins; ++j) {
      const std::size_t b = bins[j];
      // How full each of the group's classes would be in this bin, relative to the bin's share,
      // weighted by how many of that class the group brings.
      double cost = 0.0;
      for (const auto& [c, n] : group.class_counts)
        cost += static_cast<double>(n) * static_cast<double>(counts[b][c] + n) /
                (static_cast<double>(class_totals[c]) * weights[b]);
      const double fill = static_cast<double>(sizes[b] + group.members.size()) / weights[b];
      if (j == 0 || cost < best_cost - eps ||
          (cost < best_cost + eps && fill < best_fill - eps)) {
        best = b;
        best_cost = cost;
        best_fill = fill;
      }
    }
    for (const auto& [c, n] : group.class_counts)
      counts[best][c] += n;
    sizes[best] += group.members.size();
    for (const std::size_t i : group.members)
      bin_of[i] = best;
  }
  return bin_of;
}
}  // namespace

std::vector<std::vector<std::size_t>>
stratifiedGroupKFold(const std::vector<std::string>& labels, const std::vector<std::string>& groups,
                     std::size_t k, unsigned seed)
{
  const std::string who = "stratifiedGroupKFold";
  std::vector<std::size_t> class_totals;
  const auto all_groups = collectGroups(labels, groups, class_totals, who);
  if (k < 2)
    throw ParameterError(who + ": k must be at least 2 (got " + std::to_string(k) + ")");
  if (k > all_groups.size())
    throw ParameterError(who + ": k (" + std::to_string(k) +
                         ") exceeds the number of dup groups (" +
                         std::to_string(all_groups.size()) + "); a fold would be empty");
  const auto bin_of =
      assignGroups(all_groups, class_totals, labels.size(), std::vector<double>(k, 1.0), seed);
  std::vector<std::vector<std::size_t>> folds(k);
  for (std::size_t i = 0; i < bin_of.size(); ++i)
    folds[bin_of[i]].push_back(i);
  return folds;
}

TrainTestSplit
holdoutSplit(const std::vector<std::string>& labels, const std::vector<std::string>& groups,
             double test_fraction, unsigned seed)
{
  const std::string who = "holdoutSplit";
  std::vector<std::size_t> class_totals;
  const auto all_groups = collectGroups(labels, groups, class_totals, who);
  if (!(test_fraction > 0.0 && test_fraction < 1.0))
    throw ParameterError(who + ": test_fraction must be in (0, 1) (got " +
                         std::to_string(test_fraction) + ")");
  if (all_groups.size() < 2)
    throw ParameterError(who + ": needs at least 2 dup groups (got " +
                         std::to_string(all_groups.size()) + ")");
  const auto bin_of = assignGroups(all_groups, class_totals, labels.size(),
                                   {1.0 - test_fraction, test_fraction}, seed);
  TrainTestSplit split;
  for (std::size_t i = 0; i < bin_of.size(); ++i)
    (bin_of[i] == 1 ? split.test : split.train).push_back(i);
  return split;
}

TrainTestSplit
sourceSplit(const std::vector<std::string>& sources, const std::vector<std::string>& test_sources)
{
  const std::string who = "sourceSplit";
  if (test_sources.empty())
    throw ParameterError(who + ": test_sources is empty");
  const std::set<std::string> present(sources.begin(), sources.end());
  for (const auto& s : test_sources)
    if (!present.count(s))
      throw ParameterError(who + ": no object has source '" + s + "'");
  const std::set<std::string> tested(test_sources.begin(), test_sources.end());
  TrainTestSplit split;
  for (std::size_t i = 0; i < sources.size(); ++i)
    (tested.count(sources[i]) ? split.test : split.train).push_back(i);
  if (split.train.empty())
    throw ParameterError(who + ": test_sources cover every object; nothing is left to train on");
  return split;
}

std::vector<ManifestEntry>
scorableForClasses(const std::vector<ManifestEntry>& entries,
                   const std::vector<std::string>& classes)
{
  std::vector<ManifestEntry> kept;
  for (const auto& e : entries)
    if (e.isScorable() && std::find(classes.begin(), classes.end(), e.label) != classes.end())
      kept.push_back(e);
  return kept;
}

std::vector<std::string>
manifestLabels(const std::vector<ManifestEntry>& entries)
{
  std::vector<std::string> out;
  for (const auto& e : entries)
    out.push_back(e.label);
  return out;
}

std::vector<std::string>
manifestGroups(const std::vector<ManifestEntry>& entries)
{
  std::vector<std::string> out;
  for (const auto& e : entries)
    out.push_back(e.dup_group);
  return out;
}

std::vector<std::string>
manifestSources(const std::vector<ManifestEntry>& entries)
{
  std::vector<std::string> out;
  for (const auto& e : entries)
    out.push_back(e.source);
  return out;
}

}  // namespace pcl_grasp
