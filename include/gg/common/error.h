#ifndef GG_COMMON_ERROR_H_
#define GG_COMMON_ERROR_H_

#include <stdexcept>
#include <string>

namespace gg {

/// Thrown when a configuration value is invalid (negative size, NaN, unknown key, wrong type).
/// The message names the key and the problem.
class ConfigError : public std::invalid_argument {
 public:
  explicit ConfigError(const std::string& what) : std::invalid_argument(what) {}
};

/// Thrown when an input file is missing, truncated or of the wrong kind. The message names the
/// file and the problem.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace gg

#endif  // GG_COMMON_ERROR_H_
