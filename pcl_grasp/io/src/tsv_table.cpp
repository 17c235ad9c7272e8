#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/tsv_table.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace pcl_grasp
{
namespace io
{
namespace
{
std::vector<std::string>
splitTabs(const std::string& line)
{
  std::vector<std::string> fields;
  std::string::size_type start = 0;
  while (true) {
    const auto tab = line.find('\t', start);
    fields.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos)
      return fields;
    start = tab + 1;
  }
}

void
dropCarriageReturn(std::string& line)
{
  if (!line.empty() && line.back() == '\r')
    line.pop_back();
}

const std::string kEmpty;
}  // namespace

TsvTable::TsvTable(const std::string& path, const std::string& kind) : path_(path)
{
  std::ifstream in(path);
  if (!in)
    throw InputError(path + ": cannot open " + kind);
  std::string line;
  if (!std::getline(in, line))
    throw InputError(path + ": empty " + kind);
  dropCarriageReturn(line);
  names_ = splitTabs(line);
  for (std::size_t i = 0; i < names_.size(); ++i)
    column_[names_[i]] = i;

  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    dropCarriageReturn(line);
    if (!line.empty())
      rows_.push_back({line_number, splitTabs(line)});
  }
}

void
TsvTable::requireColumns(std::initializer_list<const char*> names) const
{
  for (const char* required : names)
    if (!hasColumn(required))
      throw InputError(path_ + ": the header has no '" + required + "' column");
}

const std::string&
TsvTable::field(std::size_t row, const std::string& column) const
{
  const auto& fields = rows_.at(row).fields;
  // Checked on first access rather than on reading, so that a reader meets a row's errors in the
  // order of the rows.
  if (fields.size() != names_.size())
    fail(row, "*", "expected " + std::to_string(names_.size()) + " tab-separated fields, got " +
                       std::to_string(fields.size()));
  const auto it = column_.find(column);
  return it == column_.end() ? kEmpty : fields[it->second];
}

bool
TsvTable::has(std::size_t row, const std::string& column) const
{
  return !field(row, column).empty();
}

double
TsvTable::number(std::size_t row, const std::string& column) const
{
  return parseNumber(row, column, field(row, column));
}

long long
TsvTable::count(std::size_t row, const std::string& column) const
{
  const std::string& text = field(row, column);
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || value < 0)
    fail(row, column, "'" + text + "' is not a non-negative integer");
  return value;
}

bool
TsvTable::flag(std::size_t row, const std::string& column) const
{
  const std::string& text = field(row, column);
  if (text == "0" || text.empty())
    return false;
  if (text == "1")
    return true;
  fail(row, column, "'" + text + "' is not 0 or 1");
}

std::vector<double>
TsvTable::numbers(std::size_t row, const std::string& column, char separator,
                  std::size_t expected) const
{
  std::vector<double> values;
  std::stringstream ss(field(row, column));
  std::string item;
  if (separator == ' ') {
    while (ss >> item)
      values.push_back(parseNumber(row, column, item));
  }
  else {
    while (std::getline(ss, item, separator))
      values.push_back(parseNumber(row, column, item));
  }
  if (values.size() != expected) {
    const std::string separated = separator == ' '   ? "space"
                                  : separator == ',' ? "comma"
                                                     : "'" + std::string(1, separator) + "'";
    fail(row, column,
         "expected " + std::to_string(expected) + " " + separated + "-separated numbers, got " +
             std::to_string(values.size()));
  }
  return values;
}

void
TsvTable::fail(std::size_t row, const std::string& column, const std::string& problem) const
{
  throw InputError(path_ + ":" + std::to_string(rows_.at(row).line) + ": column " + column + ": " +
                   problem);
}

double
TsvTable::parseNumber(std::size_t row, const std::string& column, const std::string& text) const
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
    fail(row, column, "'" + text + "' is not a finite number");
  return value;
}

}  // namespace io
}  // namespace pcl_grasp
