#ifndef GG_TESTS_SUPPORT_VALIDATION_MESSAGE_H_
#define GG_TESTS_SUPPORT_VALIDATION_MESSAGE_H_

#include <string>

#include "gg/common/error.h"

namespace gg::test {

/// What `config.validate()` throws as a ConfigError (its message), or "" when it accepts it: the
/// tests of a config's checks look for the key the message names.
template <typename Config>
std::string validationMessage(const Config& config) {
  try {
    config.validate();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return std::string();
}

}  // namespace gg::test

#endif  // GG_TESTS_SUPPORT_VALIDATION_MESSAGE_H_
