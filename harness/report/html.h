// `run --html DIR` / `bless --html DIR`: one page per batch, DIR/index.html.
// Self-contained as a folder: the images are PNG files the workers wrote beside
// the page (DIR/images/, CaseResult::images) and the page links them relatively,
// so DIR can be zipped, uploaded as a CI artifact or opened from disk; the page
// itself has no external resource (styles and the swap script are inline).
//
// Layout: the summary counts (from kVerdicts), then every case that did not pass
// (failures first) with reference | render | difference | failing-pixel mask
// (hovering the reference shows the render in its place; a click pins it), the
// metrics, diagnostics with their source lines, the shader files, the renderer's
// fingerprint and the `shadercheck bless` command that accepts the render; then
// the passing cases, one collapsed row each with a thumbnail. The shaders' text is
// embedded once at the end.
#pragma once
#include <string>
#include <vector>

#include "run/case_result.h"

namespace sc {

struct HtmlContext {
  std::string command = "run";  // "run" or "bless": the page's title
  // Options that made the renders, repeated in each case's bless command
  // ("--fragment my.frag"), already shell-quoted; "" = none.
  std::string bless_options;
  std::string program = "shadercheck";
  std::string timestamp;  // "" = now (local time)
};

std::string run_report_html(const std::vector<CaseResult>& results, const Summary& summary,
                            const HtmlContext& context = {});

// `s` quoted for a POSIX shell when it needs it ('it'\''s'), as is otherwise.
std::string shell_quote(const std::string& s);

}  // namespace sc
