#ifndef GG_SRC_CONFIG_YAML_READER_H_
#define GG_SRC_CONFIG_YAML_READER_H_

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "gg/common/types.h"

namespace gg::config {

/// Strict reader of one YAML mapping: typed getters with defaults, and finish() rejects any key
/// that was not read, so a misspelt key is an error instead of a silent default. Every message
/// names the file and the dotted key path.
class YamlMap {
 public:
  /// @throws ConfigError when `node` is not a mapping.
  YamlMap(const YAML::Node& node, std::string file, std::string path);

  bool has(const std::string& key) const;
  /// The mapping's keys in the file's order.
  std::vector<std::string> keys() const;
  double number(const std::string& key, double fallback);
  double number(const std::string& key);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  Vec2 vec2(const std::string& key);
  Vec3 vec3(const std::string& key);
  /// A list of [x, y, z] lists; absent key = empty list.
  std::vector<Vec3> vec3s(const std::string& key);
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback);
  /// A whole number in [lo, hi] (a YAML number without a fractional part); `fallback` when the
  /// key is absent. @throws ConfigError naming the key otherwise.
  long long whole(const std::string& key, long long fallback, long long lo, long long hi);
  /// A list of whole numbers, each in [lo, hi]; `fallback` when the key is absent.
  std::vector<long long> wholes(const std::string& key, const std::vector<long long>& fallback,
                                long long lo, long long hi);
  std::vector<std::string> strings(const std::string& key,
                                   const std::vector<std::string>& fallback);
  /// Every key of this mapping with its scalar value as written (all keys count as read).
  /// @throws ConfigError when a value is not a scalar.
  std::map<std::string, std::string> scalars();
  /// Sub-mapping; the caller must call finish() on it.
  YamlMap map(const std::string& key);
  /// Calls f for every element (a mapping) of the list under key; absent key = empty list.
  void forEach(const std::string& key, const std::function<void(YamlMap&)>& f);
  /// @throws ConfigError listing every key that was present but never read.
  void finish() const;

  std::string where(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

 private:
  YAML::Node get(const std::string& key);
  double toNumber(const YAML::Node& n, const std::string& key) const;
  long long checkWhole(const std::string& key, double v, long long lo, long long hi,
                       bool list) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

/// While one lives, every YamlMap on its thread records the dotted key of each value it asks
/// for, present in the file or not: the keys a loader accepts. The test of `graphgain explore
/// --print-config` uses it to prove that the printed configuration holds every key.
class KeyRecorder {
 public:
  KeyRecorder();
  ~KeyRecorder();
  KeyRecorder(const KeyRecorder&) = delete;
  KeyRecorder& operator=(const KeyRecorder&) = delete;

  /// Every key asked for, sections included (e.g. "loop" and "loop.max_speed_mps").
  const std::set<std::string>& keys() const { return keys_; }
  /// Records `key`; called by YamlMap.
  static void note(const std::string& key);

 private:
  std::set<std::string> keys_;
  KeyRecorder* previous_;
};

/// The shortest decimal that reads back as `v` (std::to_chars): how graphgain writes a number
/// into YAML or an OMPL parameter string, so that the text is the value itself.
std::string shortest(double v);

/// Loads a YAML file. @throws InputError naming the file when it is missing or malformed.
YAML::Node loadYamlFile(const std::string& path);

/// Sets the dotted key `key` (e.g. "planner.max_extension") of the mapping `root` to `value`,
/// parsed as YAML (so "1.5", "true" and "[1, 2, 3]" keep their types), creating missing
/// mappings on the way. The strict readers then reject a key that does not exist.
/// @throws ConfigError naming `source` and the key when a part of the path is not a mapping or
/// the value is not valid YAML.
void applySetting(YAML::Node root, const std::string& key, const std::string& value,
                  const std::string& source);

}  // namespace gg::config

#endif  // GG_SRC_CONFIG_YAML_READER_H_
