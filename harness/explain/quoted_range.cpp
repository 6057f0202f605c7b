// The range a note quotes of a repair (repairs.h, as_quoted): widened over the student's
// own bytes until its brackets balance, so the quote reads as code.
#include "explain/repairs.h"

#include <cctype>

namespace sc {

namespace {

// Brackets left open (`open`) and closed without an opening (`stray`) in `s`.
struct Unmatched {
  int open = 0, stray = 0;
};
Unmatched unmatched(const std::string& s) {
  Unmatched u;
  for (char c : s) {
    if (c == '(' || c == '[') ++u.open;
    if (c == ')' || c == ']') u.open > 0 ? --u.open : ++u.stray;
  }
  return u;
}

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool statement_edge(char c) { return c == ';' || c == '{' || c == '}'; }

Repair with_whole_names(const std::string& original, const Repair& r, Repair q) {
  if (q.begin == r.begin && q.end == r.end) return r;
  // A name the widened quote reaches is quoted whole, and so is the function whose
  // bracket it opens with: `vec3(0.0)`, not `(0.0)` or `3(0.0)`.
  const bool call = original[q.begin] == '(' && q.begin < r.begin;
  while (q.begin > 0 && ident_char(original[q.begin - 1]) && (call || ident_char(original[q.begin]))) {
    --q.begin;
    q.replacement.insert(q.replacement.begin(), original[q.begin]);
  }
  while (q.end < original.size() && q.end > 0 && ident_char(original[q.end]) && ident_char(original[q.end - 1])) {
    q.replacement += original[q.end];
    ++q.end;
  }
  return q;
}

}  // namespace

Repair as_quoted(const std::string& original, const Repair& r) {
  // The same bytes of the student's code are put on both sides: the edit stays the
  // same, and the quote grows to the nearest brackets that balance, within the statement.
  Repair q = r;
  if (q.op == "insert-statement" || q.end > original.size() || q.begin > q.end) return r;
  std::string here = original.substr(q.begin, q.end - q.begin);
  while (q.end - q.begin <= r.end - r.begin + 400) {
    const Unmatched h = unmatched(here), w = unmatched(q.replacement);
    if (h.stray == 0 && w.stray == 0 && h.open == 0 && w.open == 0) return with_whole_names(original, r, q);
    if (h.stray > 0 || w.stray > 0) {
      if (q.begin == 0 || statement_edge(original[q.begin - 1])) return r;
      --q.begin;
      here.insert(here.begin(), original[q.begin]);
      q.replacement.insert(q.replacement.begin(), original[q.begin]);
    } else {
      if (q.end >= original.size() || statement_edge(original[q.end])) return r;
      here += original[q.end];
      q.replacement += original[q.end];
      ++q.end;
    }
  }
  return r;
}

}  // namespace sc
