#pragma once

// Internal to the library's manifest readers; installed only because modules outside core use it.

#include <cstddef>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

namespace pcl_grasp
{
namespace io
{
/** A tab-separated file whose first line names the columns, read whole. Empty lines are skipped;
 * a trailing '\r' is dropped from every line. Columns are looked up by name; a column the header
 * lacks reads as an empty field. Every error is an InputError: "<file>: ..." for the file as a
 * whole, "<file>:<line>: column <name>: <problem>" for a field. */
class TsvTable
{
public:
  /** Reads path. InputError "<path>: cannot open <kind>" or "<path>: empty <kind>". */
  explicit TsvTable(const std::string& path, const std::string& kind = "manifest");

  const std::string&
  path() const
  {
    return path_;
  }

  /** InputError "<path>: the header has no '<name>' column" for the first one missing. */
  void
  requireColumns(std::initializer_list<const char*> names) const;

  bool
  hasColumn(const std::string& name) const
  {
    return column_.count(name) != 0;
  }

  /** Data rows (non-empty lines after the header). */
  std::size_t
  rows() const
  {
    return rows_.size();
  }

  /** The field of column in row; empty if the header has no such column. InputError (column "*")
   * if the row's field count differs from the header's. */
  const std::string&
  field(std::size_t row, const std::string& column) const;

  /** The column exists and the row's field is not empty. */
  bool
  has(std::size_t row, const std::string& column) const;

  /** A finite number; "'<text>' is not a finite number" otherwise (an empty field included). */
  double
  number(std::size_t row, const std::string& column) const;

  /** A non-negative integer; "'<text>' is not a non-negative integer" otherwise. */
  long long
  count(std::size_t row, const std::string& column) const;

  /** "1" is true, "0" or empty is false; "'<text>' is not 0 or 1" otherwise. */
  bool
  flag(std::size_t row, const std::string& column) const;

  /** The field split into exactly `expected` finite numbers: at each separator, or at runs of
   * whitespace if separator is ' '. Each item is checked as by number(); a wrong count is
   * "expected <n> space-separated numbers, got <m>" (comma-separated for ','). */
  std::vector<double>
  numbers(std::size_t row, const std::string& column, char separator, std::size_t expected) const;

  /** Throws InputError "<file>:<line>: column <column>: <problem>". */
  [[noreturn]] void
  fail(std::size_t row, const std::string& column, const std::string& problem) const;

private:
  struct Row
  {
    std::size_t line;
    std::vector<std::string> fields;
  };

  double
  parseNumber(std::size_t row, const std::string& column, const std::string& text) const;

  std::string path_;
  std::vector<std::string> names_;
  std::map<std::string, std::size_t> column_;
  std::vector<Row> rows_;
};

}  // namespace io
}  // namespace pcl_grasp
