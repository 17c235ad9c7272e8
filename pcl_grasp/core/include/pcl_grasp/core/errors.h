#pragma once

#include <stdexcept>
#include <string>

namespace pcl_grasp
{
/** Base of every exception the library throws. The message always names the file, field or
 * parameter at fault, so that an app can print it as one line. */
class Error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/** A file, cloud or mesh that cannot be used: missing, malformed, empty, non-finite, degenerate. */
class InputError : public Error
{
public:
  using Error::Error;
};

/** A parameter out of its documented range. */
class ParameterError : public Error
{
public:
  using Error::Error;
};

/** A trained model bundle that is missing, corrupt or does not match the feature set. */
class ModelError : public Error
{
public:
  using Error::Error;
};

/** A pipeline configuration that cannot be parsed or names an unknown stage. */
class ConfigError : public Error
{
public:
  using Error::Error;
};

}  // namespace pcl_grasp
