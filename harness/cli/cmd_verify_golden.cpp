// `shadercheck verify-golden`: checks golden images against the CPU reference
// (harness/accuracy/reference_render.h), so a golden never just confirms itself.
// Runs in this process: the reference needs no GL, so no worker is forked.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "accuracy/golden_check.h"
#include "accuracy/reference_render.h"
#include "cli/batch_cli.h"
#include "cli/commands.h"
#include "core/exit_status.h"
#include "image/image_io.h"
#include "run/batch.h"

namespace fs = std::filesystem;

namespace sc {
namespace {

// The main golden and every alternate (whatever renderer it is for): every
// accepted golden of a case must agree with the reference.
std::vector<std::string> accepted_goldens(const CaseSpec& spec) {
  std::vector<std::string> out;
  if (!spec.golden.empty()) out.push_back(spec.golden);
  for (const AlternateGolden& a : spec.alternates)
    if (!a.path.empty()) out.push_back(a.path);
  return out;
}

}  // namespace

int cmd_verify_golden(int argc, char** argv) {
  CLI::App app{"Check golden images against an independent CPU reference: each pixel centre ray-cast "
               "through the case's camera and shaded in double precision with the lighting model of the "
               "case's reference shaders.",
               "verify-golden"};
  std::vector<std::string> paths;
  std::string out_dir;
  bool quiet = false;
  app.add_option("paths", paths, "case files or folders (default: cases)");
  app.add_option("--out", out_dir, "write each reference (NAME.ref.png) and its difference with the golden "
                                   "(NAME.refdiff.png, x8) into DIR");
  app.add_flag("-q,--quiet", quiet, "print only goldens that do not pass, and the summary");
  app.footer("Interior pixels must be within 0.5/255 + 2e-5 of the reference; pixels within 1 px of a\n"
             "silhouette or cube edge may differ, at most max(4, 1 % of them). Cases whose shaders have no\n"
             "reference model are reported as UNSUPPORTED and do not fail.\n"
             "Exit status: 0 every golden agrees; 1 some golden disagrees or is missing; 2 usage or case-file error.");
  int status = 0;
  if (parse_or_exit(app, argc, argv, status)) return status;
  if (paths.empty()) paths.push_back("cases");

  std::vector<CaseResult> failed;
  Diagnostics problems;
  std::vector<CaseSpec> specs = load_cases(paths, failed, problems);
  for (const auto& d : problems) std::cerr << format(d) << "\n";
  for (const auto& f : failed) {
    std::cerr << "ERROR: " << f.file << ": " << f.message << "\n";
    for (const auto& d : f.diagnostics) std::cerr << "  " << format(d) << "\n";
  }
  if (has_errors(problems) || !failed.empty()) return to_int(ExitStatus::usage);
  if (specs.empty()) {
    std::cerr << "shadercheck verify-golden: error: no cases found\n";
    return to_int(ExitStatus::usage);
  }
  int pass = 0, fail = 0, unsupported = 0;
  for (const CaseSpec& spec : specs) {
    ReferenceImage ref = render_reference(spec);
    if (!ref.ok) {
      ++unsupported;
      std::cout << "UNSUPPORTED: " << spec.name << ": " << ref.error << "\n";
      continue;
    }
    std::vector<std::string> goldens = accepted_goldens(spec);
    if (goldens.empty()) {
      ++fail;
      std::cout << "FAIL: " << spec.name << ": the case names no golden\n";
      continue;
    }
    if (!out_dir.empty()) {
      std::error_code ec;
      fs::create_directories(out_dir, ec);
      std::string why;
      if (!write_image((fs::path(out_dir) / (spec.name + ".ref.png")).string(), reference_as_image(ref), why))
        std::cerr << out_dir << ": error: " << why << "\n";
    }
    for (const std::string& g : goldens) {
      Image golden;
      std::string why;
      if (!read_image(g, golden, why)) {
        ++fail;
        std::cout << "FAIL: " << spec.name << " (" << g << "): " << why << "\n";
        continue;
      }
      const bool is8 = image_format_of(g) == ImageFormat::png;
      GoldenCheck c = check_golden(ref, golden, is8);
      const bool ok = c.outcome == GoldenCheck::Outcome::pass;
      ok ? ++pass : ++fail;
      if (!ok || !quiet) std::cout << (ok ? "PASS: " : "FAIL: ") << spec.name << " (" << g << "): " << c.message << "\n";
      if (!ok && !out_dir.empty() && golden.width == ref.width && golden.height == ref.height) {
        Image want = reference_as_image(ref);
        write_image((fs::path(out_dir) / (spec.name + ".refdiff.png")).string(),
                    amplified_difference(want, is8 ? golden : golden, 8.0f), why);
      }
    }
  }
  std::cout << "\n" << pass << " goldens agree with the reference, " << fail << " disagree, " << unsupported
            << " cases have no reference model\n";
  return to_int(fail ? ExitStatus::failed : ExitStatus::ok);
}

}  // namespace sc
