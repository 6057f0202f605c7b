// What the explainer's unit tests share: the shipped shaders, a mistake written into one,
// and the terms and phrase of the repair that undoes it.
#pragma once
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/text_util.h"
#include "explain/cause_names.h"
#include "explain/repairs.h"
#include "explain/shader_view.h"

namespace sc {
namespace test {

inline std::string shipped(const std::string& name) {
  std::string text;
  EXPECT_TRUE(read_text_file(std::string(SC_SOURCE_DIR) + "/shaders/" + name, text)) << name;
  return text;
}

inline const Repair* find_text(const std::vector<Repair>& rs, const std::string& text) {
  for (const Repair& r : rs)
    if (r.text == text) return &r;
  return nullptr;
}

// The reference's text with `from` written as `to` (the student's mistake).
inline std::string mistake(const std::string& shader, const std::string& from, const std::string& to) {
  std::string text = shipped(shader);
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The terms of the repair that gives back `fixed` (the reference, unless given), or {"none"}.
inline std::vector<std::string> terms_of_fix(const std::string& shader, const std::string& student, bool vertex,
                                             const std::string& fixed = "") {
  ShaderView s(student), r(shipped(shader));
  const auto rs = make_repairs(s, &r, 1000);
  const Repair* rp = find_text(rs, fixed.empty() ? shipped(shader) : fixed);
  return rp ? repair_terms(*rp, vertex) : std::vector<std::string>{"none"};
}
using Terms = std::vector<std::string>;

// The phrase of the repair of `student` that gives `fixed` ("none" when no repair does).
inline std::string phrase_of_fix(const std::string& shader, const std::string& student, const std::string& fixed) {
  ShaderView s(student), r(shipped(shader));
  const auto rs = make_repairs(s, &r, 1000);
  const Repair* rp = find_text(rs, fixed);
  return rp ? edit_phrase(student, *rp, "here") : "none";
}

}  // namespace test
}  // namespace sc
