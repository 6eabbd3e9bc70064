#ifndef GG_TESTS_SUPPORT_METRICS_SCHEMA_H_
#define GG_TESTS_SUPPORT_METRICS_SCHEMA_H_

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace gg::test {

/// docs/metrics.schema.json, the one definition of metrics.json (JSON is read as YAML).
inline YAML::Node loadMetricsSchema() {
  return YAML::LoadFile(std::string(GG_DOCS_DIR) + "/metrics.schema.json");
}

/// The schema of `node` with its "$ref" (a "#/$defs/<name>" pointer) followed.
inline YAML::Node resolveRef(const YAML::Node& root, const YAML::Node& node) {
  if (!node["$ref"]) return node;
  const std::string ref = node["$ref"].as<std::string>();
  const std::string prefix = "#/$defs/";
  if (ref.rfind(prefix, 0) != 0) return YAML::Node();
  return root["$defs"][ref.substr(prefix.size())];
}

/// One "x-db" annotation: the dotted metrics.json path and its coverage.db column.
struct SchemaColumn {
  std::string path;
  std::string column;
};

/// Every "x-db" annotation of the schema, depth first in the schema's order.
inline void collectColumns(const YAML::Node& root, const YAML::Node& object,
                           const std::string& prefix, std::vector<SchemaColumn>* out) {
  for (const auto& kv : object["properties"]) {
    const std::string key = prefix + kv.first.as<std::string>();
    const YAML::Node p = kv.second;
    if (p["x-db"]) {
      std::string path = key;
      if (p["x-db"]["field"]) path += "." + p["x-db"]["field"].as<std::string>();
      out->push_back({path, p["x-db"]["column"].as<std::string>()});
    }
    const YAML::Node resolved = resolveRef(root, p);
    if (resolved["properties"] && !p["x-db"]) collectColumns(root, resolved, key + ".", out);
  }
}

}  // namespace gg::test

#endif  // GG_TESTS_SUPPORT_METRICS_SCHEMA_H_
