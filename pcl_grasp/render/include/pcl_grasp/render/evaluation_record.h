#pragma once

#include <pcl_grasp/render/confusion_matrix_figure.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace pcl_grasp
{
/** One experiment of pcl_grasp_eval's --json output (an element of its "results"). */
struct EvaluationRecord
{
  /** Every top-level string or number member as text: "signature", "objects", "split",
   * "views", "kernel", "folds", "repeats", "accuracy", ... (what --select matches against). */
  std::map<std::string, std::string> keys;
  /** Rows and columns: the per_class keys in their order, then the other true labels (e.g.
   * "other") as rows and the other predicted ones (e.g. "unknown") as columns, in order of
   * appearance. */
  ConfusionMatrixData confusion;

  /** "signature kernel split views, objects", from the keys present. */
  std::string
  describe() const;

  /** Every (key, value) of the selection equals this record's. */
  bool
  matches(const std::vector<std::pair<std::string, std::string>>& selection) const;
};

/** Reads pcl_grasp_eval's --json file: either the whole document ({"results": [...]}) or JSON
 * lines, one experiment object per line (Boost.PropertyTree's JSON parser). Objects without a
 * "confusion" member are skipped. Throws InputError "<path>: ..." for a missing or unreadable
 * file, malformed JSON (naming the line) or no experiment at all, and for a malformed confusion
 * key (not "truth->predicted") or count. */
std::vector<EvaluationRecord>
readEvaluationRecords(const std::string& path);

/** Parses "key=value,key=value"; ParameterError for an item without '=' or an empty key. An
 * empty text selects everything. */
std::vector<std::pair<std::string, std::string>>
parseSelection(const std::string& text);

}  // namespace pcl_grasp
