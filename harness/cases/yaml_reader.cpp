#include "cases/yaml_reader.h"

#include <algorithm>

#include "core/text_util.h"

namespace sc {

SourcePos YamlReader::pos(const YAML::Node& n) const {
  YAML::Mark m = n.Mark();
  if (n.IsNull())
    for (const auto& [node, key_mark] : null_values_)
      if (node.is(n)) m = key_mark;
  if (m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

void YamlReader::error(const YAML::Node& n, const std::string& key_path, const std::string& message,
                       const std::string& rule_id) {
  SourcePos p = pos(n);
  diagnostics.push_back(make_error(file_, p.line, p.column, rule_id.empty() ? rule("invalid") : rule_id,
                                   key_path + ": " + message));
}

void YamlReader::remember_null_values(const YAML::Node& map) {
  for (auto it = map.begin(); it != map.end(); ++it)
    if (it->second.IsNull()) null_values_.emplace_back(it->second, it->first.Mark());
}

bool YamlReader::check_map(const YAML::Node& n, const std::string& key_path,
                           const std::vector<std::string>& allowed) {
  if (!n.IsMap()) {
    error(n, key_path, "expected a mapping (key: value)", rule("type"));
    return false;
  }
  remember_null_values(n);
  std::vector<std::pair<std::string, int>> seen;  // key, line
  for (auto it = n.begin(); it != n.end(); ++it) {
    if (!it->first.IsScalar()) {
      error(it->first, key_path.empty() ? "(key)" : key_path, "a key must be plain text", rule("type"));
      continue;
    }
    std::string key = it->first.Scalar();
    std::string where = key_path.empty() ? key : key_path + "." + key;
    auto first = std::find_if(seen.begin(), seen.end(), [&](const auto& k) { return k.first == key; });
    if (first != seen.end()) {
      // yaml-cpp keeps both and n[key] sees only the first: the second would be ignored silently.
      error(it->first, where, "duplicate key '" + key + "' (first at line " + std::to_string(first->second) + ")",
            rule("duplicate"));
      continue;
    }
    seen.emplace_back(key, pos(it->first).line);
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string hint = closest_match(key, allowed);
    error(it->first, where, "unknown key '" + key + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"),
          rule("unknown-key"));
  }
  return true;
}

}  // namespace sc
