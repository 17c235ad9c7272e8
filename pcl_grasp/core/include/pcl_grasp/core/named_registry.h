#pragma once

// Internal to the library's plugin registries; installed only because modules outside core use it.

#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace pcl_grasp
{
/** "a, b, c": names for an error message that lists the valid ones. */
inline std::string
joinNames(const std::vector<std::string>& names)
{
  std::string joined;
  for (const auto& name : names)
    joined += (joined.empty() ? "" : ", ") + name;
  return joined;
}

/** Factories by name, safe to use from several threads. Factory must be default-constructible and
 * test false when empty (a std::function). Callers check names and build their own messages. */
template <typename Factory>
class NamedRegistry
{
public:
  explicit NamedRegistry(std::map<std::string, Factory> factories = {})
  : factories_(std::move(factories))
  {}

  /** Adds or replaces. */
  void
  add(const std::string& name, Factory factory)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    factories_[name] = std::move(factory);
  }

  /** Registered names, sorted. */
  std::vector<std::string>
  names() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> names;
    names.reserve(factories_.size());
    for (const auto& entry : factories_)
      names.push_back(entry.first);
    return names;
  }

  /** The registered names, sorted, joined with ", ". */
  std::string
  joinedNames() const
  {
    return joinNames(names());
  }

  /** A copy of the factory (so that it can run outside the lock); empty if name is unknown. */
  Factory
  find(const std::string& name) const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto found = factories_.find(name);
    return found == factories_.end() ? Factory() : found->second;
  }

private:
  mutable std::mutex mutex_;
  std::map<std::string, Factory> factories_;
};

}  // namespace pcl_grasp
