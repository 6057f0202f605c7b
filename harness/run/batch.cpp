#include "run/batch.h"

#include <algorithm>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>

#include "cases/case_loader.h"
#include "core/text_util.h"
#include "lint/lint.h"

namespace fs = std::filesystem;

namespace sc {
namespace {

// Lint findings for each spec, one lint per distinct pair. The compiler's own
// messages are left out: the renderer's compiler reports those for the case.
std::vector<Diagnostics> lint_specs(const std::vector<CaseSpec>& specs) {
  lint::Linter linter;
  std::map<std::pair<std::string, std::string>, Diagnostics> by_pair;
  std::vector<Diagnostics> out(specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    for (const ObjectSpec& o : specs[i].objects) {
      auto key = std::make_pair(o.shaders.vertex, o.shaders.fragment);
      auto it = by_pair.find(key);
      if (it == by_pair.end()) {
        Diagnostics keep;
        for (Diagnostic& d : linter.lint_pair(o.shaders.vertex, o.shaders.fragment).diagnostics)
          if (d.rule != "compile" && d.rule != "link" && d.rule != "io" && d.rule != "stage" && d.rule != "include")
            keep.push_back(std::move(d));
        it = by_pair.emplace(key, std::move(keep)).first;
      }
      out[i].insert(out[i].end(), it->second.begin(), it->second.end());
    }
  }
  return out;
}

}  // namespace

std::vector<CaseSpec> load_cases(const std::vector<std::string>& paths, std::vector<CaseResult>& failed,
                                 Diagnostics& problems, std::vector<size_t>* order) {
  std::vector<CaseSpec> specs;
  std::vector<size_t> spec_pos, failed_pos;
  std::vector<std::string> files = find_case_files(paths, problems);
  for (size_t k = 0; k < files.size(); ++k) {
    const std::string& file = files[k];
    CaseLoad load = load_case_file(file);
    if (load.spec) {
      specs.push_back(std::move(*load.spec));
      spec_pos.push_back(k);
      continue;
    }
    failed_pos.push_back(k);
    CaseResult r;
    r.name = fs::path(file).stem().string();
    r.file = file;
    r.verdict = Verdict::error;
    r.message = "invalid case file";
    r.diagnostics = std::move(load.diagnostics);
    failed.push_back(std::move(r));
  }
  if (order) {
    *order = spec_pos;
    order->insert(order->end(), failed_pos.begin(), failed_pos.end());
  }
  return specs;
}

BatchResult run_batch(const BatchOptions& options, const ProgressFn& on_done) {
  auto t0 = std::chrono::steady_clock::now();
  BatchResult out;
  std::vector<CaseResult> failed;
  std::vector<size_t> order;
  std::vector<CaseSpec> specs = load_cases(options.paths, failed, out.problems, &order);

  for (const std::string* p : {&options.vertex_override, &options.fragment_override}) {
    std::error_code ec;
    if (!p->empty() && !fs::is_regular_file(*p, ec))
      out.problems.push_back(make_error(*p, 0, 0, "usage", "shader file not found"));
  }
  if (has_errors(out.problems)) return out;
  for (CaseSpec& s : specs) {
    if (!options.vertex_override.empty() || !options.fragment_override.empty()) s.objects[0].own = s.objects[0].shaders;
    if (!options.vertex_override.empty()) s.objects[0].shaders.vertex = options.vertex_override;
    if (!options.fragment_override.empty()) s.objects[0].shaders.fragment = options.fragment_override;
  }

  for (const CaseSpec& s : specs) {
    if (!s.golden.empty()) out.goldens.push_back(s.golden);
    for (const auto& a : s.alternates) out.goldens.push_back(a.path);
  }
  const int total = static_cast<int>(specs.size() + failed.size());
  int finished = 0;
  for (const CaseResult& r : failed) on_done(r, ++finished, total);

  WorkerSetup setup = options.setup;
  if (setup.renderer.threads < 0) {
    long largest = 0;
    for (const CaseSpec& s : specs) largest = std::max(largest, static_cast<long>(s.width) * s.height);
    setup.renderer.threads = llvmpipe_threads(options.pool.jobs, largest);
  }
  // What the jobs may touch once sandboxed: the cases' inputs, --out, the folders
  // bless writes goldens into, render's output, and the caches.
  setup.sandbox = worker_sandbox_base(options.sandbox);
  for (const CaseSpec& s : specs) allow_case_inputs(s, setup.sandbox);
  auto writes = [&](const std::string& dir) {
    if (!dir.empty()) setup.sandbox.write_paths.push_back(dir);
  };
  writes(options.run.out_dir);
  writes(options.run.report_dir);
  writes(options.run.cache_dir);
  if (!options.run.render_output.empty()) writes(fs::absolute(options.run.render_output).parent_path().string());
  if (options.run.mode == RunMode::bless)
    for (const std::string& g : out.goldens) writes(fs::absolute(g).parent_path().string());
  PoolOptions pool = options.pool;
  pool.worker_setup = worker_setup_hook(setup);
  const std::vector<std::string> stems = output_stems(specs);
  // Each worker builds its renderer on its first job, after the fork: GL drivers
  // start threads, and threads do not survive fork.
  struct WorkerState {
    explicit WorkerState(const WorkerSetup& s) : renderer(s) {}
    WorkerRenderer renderer;
    std::unique_ptr<CaseRunner> runner;
  };
  auto state = std::make_shared<WorkerState>(setup);
  JobFn job = [&, state](size_t i) -> CaseResult {
    if (!state->runner) {
      std::string why;
      Renderer* gl = state->renderer.get(why);
      if (!gl) {
        CaseResult r;
        r.name = specs[i].name;
        r.file = specs[i].file;
        r.verdict = Verdict::error;
        r.message = "cannot render: " + why;
        return r;
      }
      state->runner = std::make_unique<CaseRunner>(*gl, options.run);
    }
    return state->runner->run(specs[i], stems[i]);
  };
  SkeletonFn skeleton = [&](size_t i) {
    CaseResult r;
    r.name = specs[i].name;
    r.file = specs[i].file;
    return r;
  };
  std::vector<Diagnostics> lint_findings =
      options.lint ? lint_specs(specs) : std::vector<Diagnostics>(specs.size());
  std::vector<CaseResult> results(specs.size());
  PoolRun ran = run_pool(specs.size(), pool, job, skeleton, [&](size_t i, CaseResult&& r) {
    results[i] = std::move(r);
    for (const ObjectSpec& o : specs[i].objects)
      for (const std::string* f : {&o.shaders.vertex, &o.shaders.fragment})
        if (std::find(results[i].shaders.begin(), results[i].shaders.end(), *f) == results[i].shaders.end())
          results[i].shaders.push_back(*f);
    results[i].diagnostics.insert(results[i].diagnostics.end(), lint_findings[i].begin(), lint_findings[i].end());
    on_done(results[i], ++finished, total);
  });

  out.interrupted = ran.interrupted;
  // Back to input order, load failures where their files were found.
  results.insert(results.end(), failed.begin(), failed.end());
  out.results.resize(results.size());
  for (size_t k = 0; k < results.size(); ++k) out.results[order[k]] = std::move(results[k]);
  out.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<std::string> output_stems(const std::vector<CaseSpec>& specs) {
  auto safe = [](const std::string& text) { return safe_file_stem(text, "case", 160); };
  std::map<std::string, int> uses;
  for (const CaseSpec& s : specs) ++uses[safe(s.name)];
  std::vector<std::string> out;
  std::map<std::string, int> taken;
  for (const CaseSpec& s : specs) {
    std::string stem = safe(s.name);
    if (uses[stem] > 1) {
      // Alike names: the case file's folder tells them apart.
      std::string folder = fs::path(s.file).lexically_normal().parent_path().string();
      stem = safe(folder + "__" + s.name);
    }
    if (int n = taken[stem]++) stem += "-" + std::to_string(n + 1);  // same folder and name: number them
    out.push_back(stem);
  }
  return out;
}

}  // namespace sc
