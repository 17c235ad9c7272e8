#pragma once

// Reading JSON with Boost.PropertyTree without its failure modes (the pipeline reads the classify
// app's lines back with it, the viewer pcl_grasp_eval's reports).

#include <boost/property_tree/ptree.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace pcl_grasp
{
namespace io
{
/** Deepest nesting of arrays and objects accepted (pcl_grasp's own files nest 3 deep). */
constexpr std::size_t kMaxJsonDepth = 64;
/** Largest JSON file read (pcl_grasp_eval's largest --json output is a few MB). */
constexpr std::uintmax_t kMaxJsonFileBytes = 256u << 20;

/** Throws InputError "<source>: JSON nested deeper than 64 levels" when arrays and objects
 * (outside strings) nest deeper than kMaxJsonDepth: Boost's parser recurses once per level and
 * overflows the stack on a deep enough input instead of failing. */
void checkJsonNesting(std::string_view text, const std::string& source);

/** checkJsonNesting, then Boost's parser; InputError "<source>: malformed JSON (<why>)". */
boost::property_tree::ptree readJson(const std::string& text, const std::string& source);

/** The whole file; InputError "<path>: ..." if it cannot be opened or is over
 * kMaxJsonFileBytes. */
std::string readJsonFile(const std::string& path);

}  // namespace io
}  // namespace pcl_grasp
