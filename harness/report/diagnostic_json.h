// A Diagnostic as JSON, written one way for every JSON output (run's --json,
// lint's --format json, grade's results.json): file, line, column, severity,
// rule, message, and `text` (the one-line `path:line:col: severity: message
// [rule]` form). Notes attached to a finding are separate diagnostics.
#pragma once
#include <nlohmann/json.hpp>

#include "core/diagnostic.h"

namespace sc {

nlohmann::json diagnostic_json(const Diagnostic& d);
nlohmann::json diagnostics_json(const Diagnostics& ds);
// Reads what diagnostic_json wrote (unknown severities become errors).
Diagnostic diagnostic_from_json(const nlohmann::json& j);

// Pretty-printed, invalid UTF-8 replaced (messages quote users' bytes).
std::string dump_json(const nlohmann::json& j);

}  // namespace sc
