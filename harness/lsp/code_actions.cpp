#include "lsp/code_actions.h"

#include "core/glsl_lexer.h"
#include "lint/stage.h"
#include "core/rule_ids.h"

using nlohmann::json;

namespace sc::lsp {
namespace {

struct Edit {
  size_t begin, end;  // bytes
  std::string text;
};

json position_at(const std::string& text, const LineIndex& index, size_t offset, Encoding e) {
  // The line holding `offset`: the last line start at or before it.
  size_t lo = 0, hi = index.lines();
  while (hi - lo > 1) {
    size_t mid = (lo + hi) / 2;
    if (index.offset(text, mid, 0, e) <= offset) lo = mid;
    else hi = mid;
  }
  const size_t start = index.offset(text, lo, 0, e);
  return {{"line", lo}, {"character", units_in(index.line(text, lo), offset - start, e)}};
}

json action(const Document& doc, const json& diagnostic, const std::string& title, const std::vector<Edit>& edits,
            bool preferred, Encoding e) {
  LineIndex index(doc.text);
  json list = json::array();
  for (const Edit& ed : edits)
    list.push_back({{"range", {{"start", position_at(doc.text, index, ed.begin, e)},
                               {"end", position_at(doc.text, index, ed.end, e)}}},
                    {"newText", ed.text}});
  return {{"title", title}, {"kind", "quickfix"}, {"diagnostics", json::array({diagnostic})},
          {"isPreferred", preferred}, {"edit", {{"changes", {{doc.uri, list}}}}}};
}

// The arguments of the call whose name is tokens[at] ("pow" "(" ...): each as a
// token range [first, last]; empty when the parentheses do not close.
std::vector<std::pair<size_t, size_t>> call_arguments(const std::vector<glsl::Token>& t, size_t at) {
  std::vector<std::pair<size_t, size_t>> args;
  if (at + 1 >= t.size() || t[at + 1].text != "(") return args;
  int depth = 0;
  size_t first = at + 2;
  for (size_t k = at + 1; k < t.size(); ++k) {
    const std::string& x = t[k].text;
    if (x == "(" || x == "[" || x == "{") ++depth;
    if (x == ")" || x == "]" || x == "}") --depth;
    if ((x == "," && depth == 1) || depth == 0) {
      if (k > first) args.push_back({first, k - 1});
      first = k + 1;
      if (depth == 0) return args;
    }
  }
  return {};
}

std::string source(const std::string& text, const std::vector<glsl::Token>& t, std::pair<size_t, size_t> r) {
  return text.substr(t[r.first].begin, t[r.second].end - t[r.first].begin);
}

bool simple_operand(const std::vector<glsl::Token>& t, std::pair<size_t, size_t> r) {
  if (r.first == r.second) return true;  // one name
  // a call or a member chain: name(...)... has no operator at depth 0
  int depth = 0;
  for (size_t k = r.first; k <= r.second; ++k) {
    const std::string& x = t[k].text;
    if (x == "(" || x == "[") ++depth;
    else if (x == ")" || x == "]") --depth;
    else if (depth == 0 && t[k].kind == glsl::TokenKind::punct && x != ".") return false;
  }
  return true;
}

// The argument of a call (dot(a, b), reflect(...)) that starts at token `at`, as a
// token range; {at, at - 1} (empty) when `at` begins no argument of a call nearby.
std::pair<size_t, size_t> argument_starting_at(const std::vector<glsl::Token>& t, size_t at) {
  constexpr size_t kLookBack = 256;  // tokens: an argument list longer than that gets no fix
  for (size_t c = at; c-- > 0 && at - c <= kLookBack;) {
    if (t[c].kind != glsl::TokenKind::identifier || c + 1 >= t.size() || t[c + 1].text != "(") continue;
    for (const auto& arg : call_arguments(t, c))
      if (arg.first == at) return arg;
  }
  return {at, at - 1};
}

// The value of the one assignment to `name` before token `before` (`vec3 d = a - b;` or
// `d = a - b;`) as a token range; empty when there is none or more than one, or it does
// not end at a ';'.
std::pair<size_t, size_t> only_assigned_value(const std::vector<glsl::Token>& t, const std::string& name, size_t before) {
  std::pair<size_t, size_t> value{1, 0};
  int found = 0;
  for (size_t k = 0; k + 1 < before; ++k) {
    if (t[k].text != name || t[k].kind != glsl::TokenKind::identifier) continue;
    if (t[k + 1].text != "=" && t[k + 1].text != "+=" && t[k + 1].text != "-=" && t[k + 1].text != "*=" &&
        t[k + 1].text != "/=")
      continue;
    if (++found > 1 || t[k + 1].text != "=") return {1, 0};
    int depth = 0;
    size_t end = k + 2;
    for (; end < before; ++end) {
      const std::string& x = t[end].text;
      if (x == "(" || x == "[" || x == "{") ++depth;
      if (x == ")" || x == "]" || x == "}") --depth;
      if (depth < 0 || (depth == 0 && (x == ";" || x == ","))) break;
    }
    if (end >= before || t[end].text != ";" || end == k + 2) return {1, 0};
    value = {k + 2, end - 1};
  }
  return value;
}

}  // namespace

json fix_actions(const Document& doc, const json& diagnostics, Encoding e) {
  json out = json::array();
  if (!diagnostics.is_array()) return out;
  glsl::LexedText lexed = glsl::lex(doc.text);
  const std::vector<glsl::Token>& t = lexed.tokens;
  LineIndex index(doc.text);
  for (const json& d : diagnostics) {
    if (!d.is_object() || d.value("source", "") != "shadercheck" || !d.contains("code") || !d["code"].is_string()) continue;
    const std::string rule = d["code"];
    if (rule == rule_id::kMissingVersion) {
      out.push_back(action(doc, d, "Add #version 330 core", {{0, 0, "#version 330 core\n"}}, true, e));
      continue;
    }
    if (!d.contains("range")) continue;
    const json& start = d["range"]["start"];
    if (!start.is_object() || !start.contains("line") || !start.contains("character") ||
        !start["line"].is_number_integer() || !start["character"].is_number_integer() || start["line"].get<long long>() < 0 ||
        start["character"].get<long long>() < 0)
      continue;
    const size_t offset = index.offset(doc.text, start["line"].get<size_t>(), start["character"].get<size_t>(), e);
    size_t at = t.size();
    for (size_t k = 0; k < t.size(); ++k)
      if (t[k].begin == offset) {
        at = k;
        break;
      }
    if (at == t.size()) continue;
    const std::string& name = t[at].text;
    if (rule == rule_id::kPowUnclampedBase && name == "pow") {
      auto args = call_arguments(t, at);
      if (args.size() != 2) continue;
      const std::string base = source(doc.text, t, args[0]);
      const size_t b = t[args[0].first].begin, en = t[args[0].second].end;
      out.push_back(action(doc, d, "Clamp the pow() base: max(" + base + ", 0.0)", {{b, en, "max(" + base + ", 0.0)"}},
                           true, e));
      out.push_back(action(doc, d, "Clamp the pow() base to [0, 1]: clamp(" + base + ", 0.0, 1.0)",
                           {{b, en, "clamp(" + base + ", 0.0, 1.0)"}}, false, e));
    } else if (rule == rule_id::kReflectLightDirection && name == "reflect") {
      auto args = call_arguments(t, at);
      if (args.size() != 2) continue;
      const std::string l = source(doc.text, t, args[0]);
      std::string neg = simple_operand(t, args[0]) ? "-" + l : "-(" + l + ")";
      // A direction already negated in place (reflect(-sunDir, n)): the fix, as the
      // rule's message says, is to take the minus away, not to add a second one.
      const std::pair<size_t, size_t> after_minus{args[0].first + 1, args[0].second};
      if (t[args[0].first].text == "-" && after_minus.first <= after_minus.second &&
          simple_operand(t, after_minus))
        neg = source(doc.text, t, after_minus);
      out.push_back(action(doc, d, "Negate the light direction: reflect(" + neg + ", ...)",
                           {{t[args[0].first].begin, t[args[0].second].end, neg}}, true, e));
    } else if (rule == rule_id::kNormalMatrix && name == "mat3") {
      auto args = call_arguments(t, at);
      if (args.size() != 1) continue;
      const std::string m = source(doc.text, t, args[0]);
      out.push_back(action(doc, d, "Use the normal matrix: mat3(transpose(inverse(" + m + ")))",
                           {{t[args[0].first].begin, t[args[0].second].end, "transpose(inverse(" + m + "))"}}, true, e));
    } else if (rule == rule_id::kUnnormalizedDirection) {
      const auto arg = argument_starting_at(t, at);
      if (arg.second < arg.first) continue;
      const std::string v = source(doc.text, t, arg);
      // A local set once: normalize it there, which fixes its other uses too.
      const auto set = arg.first == arg.second ? only_assigned_value(t, v, at) : std::pair<size_t, size_t>{1, 0};
      const bool at_set = set.first <= set.second;
      if (at_set) {
        const std::string value = source(doc.text, t, set);
        out.push_back(action(doc, d, "Normalize '" + v + "' where it is set: normalize(" + value + ")",
                             {{t[set.first].begin, t[set.second].end, "normalize(" + value + ")"}}, true, e));
      }
      out.push_back(action(doc, d, "Normalize it here: normalize(" + v + ")",
                           {{t[arg.first].begin, t[arg.second].end, "normalize(" + v + ")"}}, !at_set, e));
    } else if (rule == rule_id::kDeprecatedBuiltin) {
      lint::Stage stage = lint::Stage::fragment;
      const bool known = lint::stage_from_path(doc.path, stage);
      std::string with;
      if (name == "texture2D" || name == "texture3D" || name == "textureCube") with = "texture";
      if (name == "attribute") with = "in";
      if (name == "varying" && known) with = stage == lint::Stage::vertex ? "out" : "in";
      if (with.empty()) continue;
      out.push_back(action(doc, d, "Replace '" + name + "' with '" + with + "'", {{t[at].begin, t[at].end, with}}, true, e));
    }
  }
  return out;
}

}  // namespace sc::lsp
