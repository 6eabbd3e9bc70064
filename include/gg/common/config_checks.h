#ifndef GG_COMMON_CONFIG_CHECKS_H_
#define GG_COMMON_CONFIG_CHECKS_H_

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "gg/common/error.h"

namespace gg {

/// Collects validation problems of a config struct so that one exception lists all of them.
class ConfigChecker {
 public:
  /// @param[in] context the name of the config section, used as a prefix of every message.
  explicit ConfigChecker(std::string context) : context_(std::move(context)) {}

  /// Requires a finite value strictly greater than zero.
  void positive(const char* key, double value) {
    if (!std::isfinite(value) || value <= 0.0) add(key, value, "must be a finite number > 0");
  }
  /// Requires a finite value greater than or equal to zero.
  void nonNegative(const char* key, double value) {
    if (!std::isfinite(value) || value < 0.0) add(key, value, "must be a finite number >= 0");
  }
  /// Requires a finite value (any sign).
  void finite(const char* key, double value) {
    if (!std::isfinite(value)) add(key, value, "must be a finite number");
  }
  /// Requires a finite value in the closed range [lo, hi].
  void inRange(const char* key, double value, double lo, double hi) {
    if (!std::isfinite(value) || value < lo || value > hi) {
      std::ostringstream os;
      os << "must be in [" << lo << ", " << hi << "]";
      add(key, value, os.str());
    }
  }
  /// Requires one non-empty word without '/' (a name that becomes a file or folder name and an
  /// experiment name Planner Arena keeps whole).
  void word(const char* key, const std::string& value) {
    require(!value.empty() && value.find_first_of(" \t\r\n/") == std::string::npos,
            std::string(key) + ": '" + value + "' must be one word without '/'");
  }
  /// Records a free-form problem when the condition does not hold.
  void require(bool condition, const std::string& message) {
    if (!condition) problems_.push_back(context_ + ": " + message);
  }
  /// Throws ConfigError listing every recorded problem; does nothing when there is none.
  void throwIfAny() const {
    if (problems_.empty()) return;
    std::string all;
    for (const auto& p : problems_) all += (all.empty() ? "" : "; ") + p;
    throw ConfigError(all);
  }

 private:
  void add(const char* key, double value, const std::string& rule) {
    std::ostringstream os;
    os << context_ << "." << key << " (" << value << ") " << rule;
    problems_.push_back(os.str());
  }

  std::string context_;
  std::vector<std::string> problems_;
};

}  // namespace gg

#endif  // GG_COMMON_CONFIG_CHECKS_H_
