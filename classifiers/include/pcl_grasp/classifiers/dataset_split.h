#pragma once

#include <pcl_grasp/io/dataset_manifest.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** Indices into a list of objects, split into a training and a testing side. Both sorted. */
struct TrainTestSplit
{
  std::vector<std::size_t> train;
  std::vector<std::size_t> test;
};

/** Stratified k-fold over groups of near-duplicates. labels[i] and groups[i] describe object i
 * (groups are the manifest's dup_group; an empty group makes the object a group of its own).
 *
 * Returns k sorted test-index sets that together hold every index exactly once; the training set
 * of fold f is every index not in fold f. A group always lands in one fold, so near-duplicates
 * never sit on both sides of a split. Groups are placed greedily, largest first (equal sizes in an
 * order shuffled by seed), each into the fold where its class is least represented so far; ties go
 * to the fold with fewest objects, then to a fold picked by seed. With singleton groups the
 * per-fold count of every class differs by at most 1. Same inputs and seed, same folds.
 *
 * Throws ParameterError if labels and groups differ in size, k < 2, or k exceeds the number of
 * groups (a fold would be empty). */
std::vector<std::vector<std::size_t>>
stratifiedGroupKFold(const std::vector<std::string>& labels, const std::vector<std::string>& groups,
                     std::size_t k, unsigned seed);

/** The paper's protocol: one stratified split with test_fraction of each class (by default 1/4) on
 * the testing side, groups kept whole, placed greedily like stratifiedGroupKFold. Throws
 * ParameterError if labels and groups differ in size, test_fraction is not in (0, 1), or there are
 * fewer than 2 groups. */
TrainTestSplit
holdoutSplit(const std::vector<std::string>& labels, const std::vector<std::string>& groups,
             double test_fraction = 0.25, unsigned seed = 1);

/** Cross-source protocol: objects whose source is in test_sources are tested, all others train.
 * Throws ParameterError if test_sources is empty, names a source no object has, or covers every
 * object (nothing left to train on). */
TrainTestSplit
sourceSplit(const std::vector<std::string>& sources, const std::vector<std::string>& test_sources);

/** The rows that count for accuracy figures over the given classes: quality ok, not ambiguous,
 * label in classes. Order is kept. */
std::vector<ManifestEntry>
scorableForClasses(const std::vector<ManifestEntry>& entries,
                   const std::vector<std::string>& classes);

/** The labels, dup groups and sources of entries, in order: the inputs of the split functions. */
std::vector<std::string>
manifestLabels(const std::vector<ManifestEntry>& entries);
std::vector<std::string>
manifestGroups(const std::vector<ManifestEntry>& entries);
std::vector<std::string>
manifestSources(const std::vector<ManifestEntry>& entries);

}  // namespace pcl_grasp
