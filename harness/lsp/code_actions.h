// Quick fixes for the lint findings that have a mechanical one, computed on the
// document's tokens (core/glsl_lexer.h) at the finding's place:
//   pow-unclamped-base       pow(x, y) -> pow(max(x, 0.0), y), or pow(clamp(x, 0.0, 1.0), y)
//   reflect-light-direction  reflect(L, n) -> reflect(-L, n)
//   normal-matrix            mat3(M) -> mat3(transpose(inverse(M)))
//   unnormalized-direction   vec3 v = a - b; -> vec3 v = normalize(a - b); where a local is set
//                            once, and dot(n, v) -> dot(n, normalize(v)) at the argument
//   deprecated-builtin       texture2D -> texture; attribute -> in; varying -> out/in by stage
//   missing-version          #version 330 core on the first line
// A finding whose text has moved since (the tokens there are not what the rule
// saw) gets no fix rather than a wrong one.
#pragma once
#include <nlohmann/json.hpp>

#include "lsp/documents.h"

namespace sc::lsp {

nlohmann::json fix_actions(const Document& doc, const nlohmann::json& diagnostics, Encoding e);

}  // namespace sc::lsp
