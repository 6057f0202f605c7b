// Runs one case through a Renderer: read sources, build each object's program,
// bind uniforms, draw, then check against the golden, write the golden (bless)
// or write the render (render command). Runs inside a worker process; the
// renderer and the golden cache live as long as the worker.
#pragma once
#include <map>
#include <string>

#include "cases/case_spec.h"
#include "core/image.h"
#include "render/renderer.h"
#include "run/golden_digests.h"
#include "report/case_result.h"

namespace sc {

struct Comparison;

enum class RunMode {
  check,   // compare with the golden; never writes goldens
  bless,   // write the golden where it is missing or the render no longer passes
  render,  // write the render to RunOptions::render_output
};

struct RunOptions {
  RunMode mode = RunMode::check;
  std::string out_dir;        // check: write NAME.png (render) and, on failure, NAME.diff.png here
  std::string render_output;  // render: the file to write (.png or .exr)
  std::string cache_dir;      // golden digests across runs (GoldenDigests); "" = this worker only
};

class CaseRunner {
 public:
  CaseRunner(Renderer& renderer, RunOptions options)
      : renderer_(renderer), options_(std::move(options)), digests_(options_.cache_dir) {}

  CaseResult run(const CaseSpec& spec);

 private:
  bool golden(const std::string& path, Image& out, std::string& error);
  bool identical_to_known_golden(const std::string& golden_path, const Image& render, bool is8, Digest& key,
                                 bool& have_key);
  struct Candidate {
    std::string path;
    SourcePos pos;
  };
  // The goldens that apply on this renderer, most specific first.
  std::vector<Candidate> candidates(const CaseSpec& spec) const;
  void check(const CaseSpec& spec, const Image& render, CaseResult& r);
  void bless(const CaseSpec& spec, const Image& render, CaseResult& r);
  // --out: the render always; the amplified difference when `failed` is given.
  void write_outputs(const CaseSpec& spec, const Image& render, const Comparison* failed,
                     const std::string& golden_path, CaseResult& r);

  struct CachedGolden {
    long long mtime = 0;
    long long size = 0;
    Image image;
  };

  Renderer& renderer_;
  RunOptions options_;
  std::map<std::string, CachedGolden> goldens_;
  GoldenDigests digests_;
  std::map<std::string, std::string> sources_;  // path -> text, for this worker's lifetime
};

}  // namespace sc
