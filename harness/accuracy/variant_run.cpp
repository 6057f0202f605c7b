#include "accuracy/variant_run.h"

#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>

#include "accuracy/case_render.h"
#include "accuracy/comparators.h"
#include "core/elapsed.h"
#include "image/compare.h"
#include "image/image_io.h"
#include "image/image_module.h"
#include "run/golden_match.h"

namespace fs = std::filesystem;

namespace sc {
namespace {


struct Reference {
  CaseRender render;
  Image quantised;
  std::vector<Image> goldens;  // what the job compares with: the case passes if any passes
  std::vector<bool> golden_is_8bit;
  Tolerance tolerance;
  double golden_ms = 0;  // decoding that golden from a PNG file
  std::string error;
};

bool same_pixels(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels &&
         std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

struct WorkerState {
  explicit WorkerState(const WorkerSetup& s) : renderer(s) {}
  WorkerRenderer renderer;
  std::unique_ptr<CaseRenderer> cases;
  std::string error;
  std::map<std::pair<size_t, int>, Reference> references;
  int last_size = -1;
  std::set<std::pair<int, int>> warmed;  // (variant, size) drawn once already in this worker
};

Reference make_reference(CaseRenderer& cr, const Renderer& renderer, const CaseSpec& spec, bool from_reference,
                         size_t case_index) {
  Reference ref;
  ref.render = cr.render(spec);
  if (ref.render.verdict != Verdict::pass) {
    ref.error = "the reference shaders do not render: " + ref.render.message;
    return ref;
  }
  ref.quantised = quantize_8bit(ref.render.image);
  ref.tolerance = spec.tolerance;
  std::string why;
  if (from_reference) {
    // Time a PNG golden's decode at this size, as `run` pays it per case.
    std::string tmp = (fs::temp_directory_path() /
                       ("sc-sweep-" + std::to_string(::getpid()) + "-" + std::to_string(case_index) + ".png"))
                          .string();
    if (!write_image(tmp, ref.render.image, why)) {
      ref.error = why;
      return ref;
    }
    auto t0 = Clock::now();
    ref.goldens.emplace_back();
    ref.golden_is_8bit.push_back(true);
    bool ok = read_image(tmp, ref.goldens.back(), why);
    ref.golden_ms = ms_since(t0);
    std::error_code ec;
    fs::remove(tmp, ec);
    if (!ok) ref.error = why;
    return ref;
  }
  // The goldens `run` accepts on this renderer, in its order.
  for (const GoldenCandidate& g : golden_candidates(spec, renderer.describe())) {
    ref.goldens.emplace_back();
    ref.golden_is_8bit.push_back(g.is8);
    if (!read_image(g.path, ref.goldens.back(), why)) {
      ref.error = why;
      return ref;
    }
  }
  return ref;
}

}  // namespace

CaseSpec apply_variant(const CaseSpec& spec, const Variant& v) {
  CaseSpec s = spec;
  for (ObjectSpec& o : s.objects) {
    for (std::string* p : {&o.shaders.vertex, &o.shaders.fragment}) {
      auto it = v.replace.find(*p);
      if (it != v.replace.end()) *p = it->second;
    }
  }
  if (!v.vertex_override.empty()) s.objects[0].shaders.vertex = v.vertex_override;
  if (!v.fragment_override.empty()) s.objects[0].shaders.fragment = v.fragment_override;
  return s;
}

std::vector<JobOutcome> run_variant_jobs(const std::vector<CaseSpec>& specs, const std::vector<Variant>& variants,
                                         const std::vector<VariantJob>& jobs, const VariantRunOptions& options,
                                         const VariantProgress& progress) {
  // Built lazily in each worker, after the fork (GL threads do not survive fork).
  // The sandbox admits the cases' inputs and every variant's shaders; the sweep
  // times golden decoding through a temporary PNG, so it may write the temp folder.
  WorkerSetup setup = options.setup;
  for (const CaseSpec& s : specs) allow_case_inputs(s, setup.sandbox);
  for (const Variant& v : variants) {
    CaseSpec files;
    auto object_of = [](const std::string& vertex, const std::string& fragment) {
      ObjectSpec o;
      o.shaders = {vertex, fragment, {}, {}};
      return o;
    };
    for (const auto& [from, to] : v.replace) files.objects.push_back(object_of(to, ""));
    files.objects.push_back(object_of(v.vertex_override, v.fragment_override));
    allow_case_inputs(files, setup.sandbox);
  }
  if (options.golden_from_reference) setup.sandbox.write_paths.push_back(fs::temp_directory_path().string());
  auto state = std::make_shared<WorkerState>(setup);
  PoolOptions pool = options.pool;
  pool.worker_setup = worker_setup_hook(setup);
  JobFn job = [&, state](size_t i) -> CaseResult {
    const VariantJob& j = jobs[i];
    JobOutcome o;
    std::string why;
    Renderer* gl = state->renderer.get(why);
    if (!gl) {
      o.message = "cannot render: " + why;
      return to_case_result(o);
    }
    if (!state->cases) state->cases = std::make_unique<CaseRenderer>(*gl);
    CaseSpec spec = specs[j.case_index];
    if (j.size > 0) spec.width = spec.height = j.size;
    // Jobs come size by size: drop the previous size's references (48 MB a case at 1024).
    if (j.size != state->last_size) state->references.clear(), state->last_size = j.size;
    auto key = std::make_pair(j.case_index, j.size);
    auto it = state->references.find(key);
    if (it == state->references.end())
      it = state->references.emplace(key, make_reference(*state->cases, *gl, spec, options.golden_from_reference, j.case_index)).first;
    const Reference& ref = it->second;
    if (!ref.error.empty()) {
      o.message = ref.error;
      return to_case_result(o);
    }
    CaseRender mine = j.variant < 0 ? ref.render : state->cases->render(apply_variant(spec, variants[j.variant]));
    if (options.steady_timing && j.variant >= 0 && mine.verdict == Verdict::pass &&
        state->warmed.insert({j.variant, j.size}).second)
      mine = state->cases->render(apply_variant(spec, variants[j.variant]));
    o.render_ms = mine.render_ms;
    o.golden_ms = ref.golden_ms;
    if (mine.verdict != Verdict::pass) {
      o.verdict = mine.verdict;
      o.message = mine.message;
      return to_case_result(o);
    }
    o.identical = same_pixels(mine.image, ref.render.image);
    o.identical_8bit = o.identical || same_pixels(quantize_8bit(mine.image), ref.quantised);
    std::vector<ExpectedImage> expected;
    for (size_t k = 0; k < ref.goldens.size(); ++k) expected.push_back({&ref.goldens[k], ref.golden_is_8bit[k]});
    GoldenMatch m = match_images(expected, mine.image, ref.tolerance);
    o.message = m.message;
    o.verdict = m.verdict;
    if (options.golden_from_reference) {
      for (ComparatorKind k : all_comparators()) {
        ComparatorVerdict v = run_comparator(k, mine.image, ref.goldens.front());
        o.passes.push_back(v.pass);
        o.compare_ms.push_back(v.ms);
      }
    }
    return to_case_result(o);
  };
  SkeletonFn skeleton = [&](size_t i) {
    CaseResult r;
    r.name = specs[jobs[i].case_index].name;
    r.file = specs[jobs[i].case_index].file;
    return r;
  };
  std::vector<JobOutcome> out(jobs.size());
  size_t done = 0;
  preload_image_module();  // workers decode goldens and write images: once here, not in each worker
  run_pool(jobs.size(), pool, job, skeleton, [&](size_t i, CaseResult&& r) {
    out[i] = from_case_result(r);
    if (out[i].message.empty()) out[i].message = r.message;
    if (progress) progress(++done, jobs.size());
  });
  return out;
}

}  // namespace sc
