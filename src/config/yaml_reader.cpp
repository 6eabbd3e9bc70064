#include "yaml_reader.h"

#include <charconv>
#include <cmath>
#include <fstream>

#include "gg/common/error.h"

namespace gg::config {

namespace {
thread_local KeyRecorder* g_recorder = nullptr;
}  // namespace

KeyRecorder::KeyRecorder() : previous_(g_recorder) { g_recorder = this; }

KeyRecorder::~KeyRecorder() { g_recorder = previous_; }

void KeyRecorder::note(const std::string& key) {
  if (g_recorder != nullptr) g_recorder->keys_.insert(key);
}

std::string shortest(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, r.ptr);
}

YAML::Node loadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open (missing or unreadable)");
  try {
    return YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": invalid YAML: " + e.what());
  }
}

void applySetting(YAML::Node root, const std::string& key, const std::string& value,
                  const std::string& source) {
  if (key.empty() || key.front() == '.' || key.back() == '.' ||
      key.find("..") != std::string::npos) {
    throw ConfigError(source + ": setting '" + key +
                      "': expected a dotted key such as "
                      "planner.max_extension");
  }
  YAML::Node parsed;
  try {
    parsed = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": setting " + key + "=" + value + ": invalid YAML value");
  }
  if (!root.IsMap() && !root.IsNull()) {
    throw ConfigError(source + ": setting " + key + ": the file is not a mapping");
  }
  // Node handles alias the tree, so assigning to the last one writes into `root`.
  std::vector<YAML::Node> chain{root};
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (dot == std::string::npos) {
      chain.back()[part] = parsed;
      return;
    }
    YAML::Node next = chain.back()[part];
    if (next.IsDefined() && !next.IsNull() && !next.IsMap()) {
      throw ConfigError(source + ": setting " + key + ": '" + key.substr(0, dot) +
                        "' is not a section");
    }
    if (!next.IsDefined() || next.IsNull()) {
      chain.back()[part] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[part];
    }
    chain.push_back(next);
    start = dot + 1;
  }
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw ConfigError(file_ + ": " + (path_.empty() ? std::string("top level") : path_) +
                      ": expected a mapping of keys to values");
  }
}

std::string YamlMap::where(const std::string& key) const {
  return file_ + ": " + (path_.empty() ? key : path_ + "." + key);
}

void YamlMap::fail(const std::string& key, const std::string& problem) const {
  throw ConfigError(where(key) + ": " + problem);
}

bool YamlMap::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node YamlMap::get(const std::string& key) {
  read_.insert(key);
  KeyRecorder::note(path_.empty() ? key : path_ + "." + key);
  return node_[key];
}

double YamlMap::toNumber(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(key, "expected a number");
  double v = 0.0;
  if (!YAML::convert<double>::decode(n, v))
    fail(key, "expected a number, got '" + n.Scalar() + "'");
  if (!std::isfinite(v)) fail(key, "must be a finite number, got '" + n.Scalar() + "'");
  return v;
}

double YamlMap::number(const std::string& key, double fallback) {
  const YAML::Node n = get(key);
  return n ? toNumber(n, key) : fallback;
}

double YamlMap::number(const std::string& key) {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required");
  return toNumber(n, key);
}

bool YamlMap::boolean(const std::string& key, bool fallback) {
  const YAML::Node n = get(key);
  if (!n) return fallback;
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(key, "expected true or false");
  return v;
}

std::string YamlMap::string(const std::string& key, const std::string& fallback) {
  const YAML::Node n = get(key);
  if (!n) return fallback;
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}

std::vector<double> YamlMap::numbers(const std::string& key, const std::vector<double>& fallback) {
  const YAML::Node n = get(key);
  if (!n) return fallback;
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(toNumber(n[i], key + "[" + std::to_string(i) + "]"));
  }
  return out;
}

long long YamlMap::checkWhole(const std::string& key, double v, long long lo, long long hi,
                              bool list) const {
  if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
    fail(key, std::string(list ? "expects whole numbers in [" : "expects a whole number in [") +
                  std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return static_cast<long long>(v);
}

long long YamlMap::whole(const std::string& key, long long fallback, long long lo, long long hi) {
  if (!has(key)) return fallback;
  return checkWhole(key, number(key), lo, hi, false);
}

std::vector<long long> YamlMap::wholes(const std::string& key,
                                       const std::vector<long long>& fallback, long long lo,
                                       long long hi) {
  if (!has(key)) return fallback;
  std::vector<long long> out;
  for (const double v : numbers(key, {})) out.push_back(checkWhole(key, v, lo, hi, true));
  return out;
}

std::vector<std::string> YamlMap::strings(const std::string& key,
                                          const std::vector<std::string>& fallback) {
  const YAML::Node n = get(key);
  if (!n) return fallback;
  if (!n.IsSequence()) fail(key, "expected a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) fail(key + "[" + std::to_string(i) + "]", "expected a string");
    out.push_back(n[i].Scalar());
  }
  return out;
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.as<std::string>());
  return out;
}

std::map<std::string, std::string> YamlMap::scalars() {
  std::map<std::string, std::string> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    read_.insert(key);
    KeyRecorder::note(path_.empty() ? key : path_ + "." + key);
    if (!it->second.IsScalar()) fail(key, "expected a single value");
    out[key] = it->second.Scalar();
  }
  return out;
}

Vec2 YamlMap::vec2(const std::string& key) {
  const std::vector<double> v = numbers(key, {});
  if (v.size() != 2) fail(key, "expected a list [x, y] of 2 numbers");
  return Vec2(v[0], v[1]);
}

Vec3 YamlMap::vec3(const std::string& key) {
  const std::vector<double> v = numbers(key, {});
  if (v.size() != 3) fail(key, "expected a list [x, y, z] of 3 numbers");
  return Vec3(v[0], v[1], v[2]);
}

std::vector<Vec3> YamlMap::vec3s(const std::string& key) {
  const YAML::Node n = get(key);
  std::vector<Vec3> out;
  if (!n) return out;
  if (!n.IsSequence()) fail(key, "expected a list of [x, y, z] lists");
  out.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node& e = n[i];
    if (!e.IsSequence() || e.size() != 3) {
      fail(key, "element " + std::to_string(i) + " is not a list [x, y, z] of 3 numbers");
    }
    out.emplace_back(toNumber(e[0], key), toNumber(e[1], key), toNumber(e[2], key));
  }
  return out;
}

YamlMap YamlMap::map(const std::string& key) {
  const YAML::Node n = get(key);
  if (!n) fail(key, "is required");
  return YamlMap(n, file_, path_.empty() ? key : path_ + "." + key);
}

void YamlMap::forEach(const std::string& key, const std::function<void(YamlMap&)>& f) {
  const YAML::Node n = get(key);
  if (!n) return;
  if (!n.IsSequence()) fail(key, "expected a list");
  for (std::size_t i = 0; i < n.size(); ++i) {
    YamlMap m(n[i], file_,
              (path_.empty() ? key : path_ + "." + key) + "[" + std::to_string(i) + "]");
    f(m);
    m.finish();
  }
}

void YamlMap::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (read_.count(key) == 0) fail(key, "unknown key");
  }
}

}  // namespace gg::config
