#pragma once
// Synthetic rows for the classifier tests.

#include <cstddef>
#include <random>
#include <string>
#include <vector>

namespace pcl_grasp_test
{
struct LabelledRows
{
  std::vector<std::vector<float>> rows;
  std::vector<std::string> labels;
};

inline const std::vector<std::string>&
blobClasses()
{
  static const std::vector<std::string> classes = {"bottle", "plate", "mug"};
  return classes;
}

/** counts[c] rows of class blobClasses()[c]: Gaussian blobs in `dimensions`-D with standard
 * deviation sigma around centres that differ by `separation` in coordinate c (the others share
 * 0.5), interleaved class by class. Deterministic for a seed. */
inline LabelledRows
makeBlobs(const std::vector<std::size_t>& counts, unsigned seed, float sigma = 0.03f,
          float separation = 0.4f, std::size_t dimensions = 14)
{
  std::mt19937 engine(seed);
  std::normal_distribution<float> noise(0.f, sigma);
  LabelledRows data;
  std::vector<std::size_t> made(counts.size(), 0);
  bool more = true;
  while (more) {
    more = false;
    for (std::size_t c = 0; c < counts.size(); ++c) {
      if (made[c] == counts[c])
        continue;
      std::vector<float> row(dimensions, 0.5f);
      row[c] += separation;
      for (auto& value : row)
        value += noise(engine);
      data.rows.push_back(row);
      data.labels.push_back(blobClasses()[c]);
      ++made[c];
      more = more || made[c] < counts[c];
    }
  }
  return data;
}

}  // namespace pcl_grasp_test
