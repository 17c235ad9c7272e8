#pragma once
// Internal helpers of the classifiers module: locale-independent number text and bounded file
// reading. Not installed.

#include <cstddef>
#include <string>
#include <vector>

namespace pcl_grasp
{
namespace detail
{
/** Shortest-safe text of a double: max_digits10 digits in the "C" locale; "inf", "-inf", "nan". */
std::string
formatDouble(double value);

/** Parses a whole token as a double (from_chars, locale-independent; accepts inf/nan). */
bool
parseDouble(const std::string& token, double& value);

/** Parses a whole token as a base-10 int / long long. */
bool
parseInt(const std::string& token, int& value);
bool
parseLongLong(const std::string& token, long long& value);

/** Splits on spaces, tabs and '\r'. */
std::vector<std::string>
splitWhitespace(const std::string& line);

/** Splits on '\n'. */
std::vector<std::string>
splitLines(const std::string& text);

/** The whole file; throws ModelError "<what> <path>: ..." if missing, unreadable, larger than
 * max_bytes or holding a NUL byte. */
std::string
readModelFile(const std::string& path, const std::string& what, std::size_t max_bytes);

/** Writes text to path; throws ModelError naming it on failure. */
void
writeModelFile(const std::string& path, const std::string& what, const std::string& text);

}  // namespace detail
}  // namespace pcl_grasp
