#include "lint/lint.h"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <map>
#include <set>

#include "cases/case_loader.h"
#include "lint/compiler.h"
#include "lint/config.h"
#include "lint/mesa_check.h"
#include "lint/rule_registry.h"
#include "lint/suppress.h"

namespace sc::lint {

void LintResult::merge(LintResult&& o) {
  for (auto& d : o.diagnostics) diagnostics.push_back(std::move(d));
  suppressed += o.suppressed;
  files += o.files;
  paths.insert(paths.end(), o.paths.begin(), o.paths.end());
  setup_error = setup_error || o.setup_error;
}

bool fails(const Diagnostics& ds, Severity threshold) {
  for (const auto& d : ds)
    if (static_cast<int>(d.severity) >= static_cast<int>(threshold)) return true;
  return false;
}

namespace {

bool is_dir(const std::string& p) {
  struct stat st;
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

void list_shaders(const std::string& dir, std::vector<std::string>& out) {
  DIR* d = ::opendir(dir.c_str());
  if (!d) return;
  std::vector<std::string> names;
  while (dirent* e = ::readdir(d)) {
    std::string n = e->d_name;
    if (n == "." || n == ".." || n[0] == '.') continue;
    names.push_back(n);
  }
  ::closedir(d);
  std::sort(names.begin(), names.end());
  std::string base = dir.back() == '/' ? dir : dir + "/";
  for (const auto& n : names) {
    std::string p = base + n;
    Stage s;
    if (is_dir(p)) list_shaders(p, out);
    else if (stage_from_path(p, s)) out.push_back(p);
  }
}

void sort_unique(Diagnostics& ds, const std::vector<std::string>& file_order) {
  auto rank = [&](const std::string& f) {
    auto it = std::find(file_order.begin(), file_order.end(), f);
    return it == file_order.end() ? file_order.size() : static_cast<size_t>(it - file_order.begin());
  };
  std::stable_sort(ds.begin(), ds.end(), [&](const Diagnostic& a, const Diagnostic& b) {
    size_t ra = rank(a.file), rb = rank(b.file);
    if (ra != rb) return ra < rb;
    if (a.file != b.file) return a.file < b.file;
    if (a.line != b.line) return a.line < b.line;
    return a.column < b.column;
  });
  Diagnostics out;
  for (auto& d : ds) {
    bool dup = std::any_of(out.begin(), out.end(), [&](const Diagnostic& o) {
      return o.file == d.file && o.line == d.line && o.column == d.column && o.rule == d.rule && o.message == d.message;
    });
    if (!dup) out.push_back(std::move(d));
  }
  ds = std::move(out);
}

// glslang warns about `attribute`/`varying` ("deprecated"); deprecated-builtin says the
// same with the fix, so the compiler's line goes. Likewise a glslang "Types must match"
// link error next to interface-mismatch's located finding.
// "fragment shader varying fragPos not written" -> "fragPos" for word "varying ".
std::string mesa_word_after(const std::string& msg, const std::string& word) {
  size_t p = msg.find(word);
  if (p == std::string::npos) return "";
  p += word.size();
  size_t e = msg.find(' ', p);
  return msg.substr(p, e == std::string::npos ? std::string::npos : e - p);
}

// Mesa names variables as `name'.
std::string mesa_quoted_name(const std::string& msg) {
  size_t open = msg.find('`');
  size_t close = open == std::string::npos ? open : msg.find('\'', open + 1);
  return close == std::string::npos ? "" : msg.substr(open + 1, close - open - 1);
}

// --mesa: Mesa's "`x' used uninitialized" and its interface link messages say what
// read-before-write and the interface rules already said (with a fix); keep the rules'.
void drop_duplicates_of_rules(Diagnostics& ds) {
  std::set<std::pair<std::string, int>> deprecated, mismatch;
  std::set<std::string> interface_names, uninitialised;
  for (const auto& d : ds) {
    if (d.rule == "deprecated-builtin") deprecated.insert({d.file, d.line});
    if (d.rule == "interface-mismatch") mismatch.insert({d.file, d.line});
    size_t q = d.message.find('\'');
    size_t q2 = q == std::string::npos ? q : d.message.find('\'', q + 1);
    std::string name = q2 == std::string::npos ? "" : d.message.substr(q + 1, q2 - q - 1);
    if (d.rule.compare(0, 10, "interface-") == 0) interface_names.insert(name);
    if (d.rule == "read-before-write") uninitialised.insert(d.file + ":" + std::to_string(d.line) + ":" + name);
  }
  ds.erase(std::remove_if(ds.begin(), ds.end(),
                          [&](const Diagnostic& d) {
                            if (d.rule == "compile" && d.severity == Severity::warning &&
                                d.message.find("deprecated") != std::string::npos)
                              return deprecated.count({d.file, d.line}) > 0;
                            if (d.rule == "link" && mismatch.count({d.file, d.line})) return true;
                            if (d.rule == "mesa-link") return interface_names.count(mesa_quoted_name(d.message)) > 0 ||
                                                              interface_names.count(mesa_word_after(d.message, "varying ")) > 0;
                            if (d.rule == "mesa-compile" && d.message.find("used uninitialized") != std::string::npos)
                              return uninitialised.count(d.file + ":" + std::to_string(d.line) + ":" +
                                                         mesa_quoted_name(d.message)) > 0;
                            return false;
                          }),
           ds.end());
}

// A compiled pair (or single stage) kept alive while rules look at it.
struct Analysis {
  std::unique_ptr<StageUnit> vertex, fragment;  // either may be null for a single file
  LinkResult link;
  LintResult result;
  ~Analysis() { link.program.reset(); }  // the program refers to the shaders: destroy it first
};

}  // namespace

struct Linter::Impl {
  LintOptions options;
  std::vector<std::unique_ptr<Rule>> rules = make_all_rules();
  std::map<std::string, LintConfig> configs;  // by config path
  std::set<std::string> bad_configs;
  std::unique_ptr<MesaChecker> mesa;
  bool mesa_failed = false;

  std::unique_ptr<StageUnit> load(const std::string& path, Stage stage, LintResult& r) {
    auto u = std::make_unique<StageUnit>();
    u->stage = stage;
    u->path = path;
    ++r.files;
    r.paths.push_back(path);
    if (!load_source(path, options.include_dirs, u->source)) {
      r.setup_error = true;
      for (auto& d : u->source.diagnostics) r.diagnostics.push_back(d);
      return nullptr;
    }
    u->scan = scan_source(u->source.text);
    compile_stage(*u);
    return u;
  }

  // Finds, loads and caches the config that applies to `shader_path`.
  const LintConfig* config_for(const std::string& shader_path, LintResult& r) {
    std::string path = options.config_path;
    if (path.empty() && options.find_config) path = find_config_upward(shader_path);
    if (path.empty()) return nullptr;
    auto it = configs.find(path);
    if (it != configs.end()) {
      if (bad_configs.count(path)) r.setup_error = true;  // reported once, but every result says so
      return &it->second;
    }
    LintConfig c;
    Diagnostics ds;
    if (!load_config(path, c, ds)) {
      if (bad_configs.insert(path).second)
        for (auto& d : ds) r.diagnostics.push_back(d);
      r.setup_error = true;
    }
    return &configs.emplace(path, c).first->second;
  }

  void analyse(Analysis& a) {
    LintResult& r = a.result;
    std::vector<StageUnit*> units;
    for (StageUnit* u : {a.vertex.get(), a.fragment.get()})
      if (u) units.push_back(u);
    Diagnostics compiler, findings;
    for (StageUnit* u : units) {
      for (auto& d : u->source.diagnostics) compiler.push_back(d);
      for (auto& d : u->compiler) compiler.push_back(d);
    }
    if (a.vertex && a.fragment) {
      a.vertex->partner = a.fragment.get();
      a.fragment->partner = a.vertex.get();
      if (a.vertex->parsed && a.fragment->parsed) {
        a.link = link_stages(*a.vertex, *a.fragment);
        for (auto& d : a.link.diagnostics) compiler.push_back(d);
      }
    }
    for (const auto& rule : rules) {
      Findings out(*rule, findings);
      for (StageUnit* u : units) rule->check_stage(*u, out);
      if (a.vertex && a.fragment && a.vertex->parsed && a.fragment->parsed)
        rule->check_pair(*a.vertex, *a.fragment, out);
    }
    if (options.mesa) {
      if (!mesa && !mesa_failed) {
        std::string err;
        mesa = MesaChecker::open(err);
        if (!mesa) {
          mesa_failed = true;
          r.setup_error = true;
          r.diagnostics.push_back(make_error("", 0, 0, "mesa-compile", "--mesa: " + err));
        }
      }
      if (mesa) merge_mesa(compiler, mesa->check(a.vertex.get(), a.fragment.get()));
    }
    if (const LintConfig* c = config_for(units.back()->path, r)) apply_config(*c, findings);
    std::map<std::string, std::string> sources;
    for (StageUnit* u : units)
      for (size_t i = 0; i < u->source.files.size(); ++i) sources[u->source.files[i]] = u->source.contents[i];
    r.suppressed += apply_suppressions(findings, sources);
    for (auto& d : compiler) r.diagnostics.push_back(std::move(d));
    for (auto& d : findings) r.diagnostics.push_back(std::move(d));
    drop_duplicates_of_rules(r.diagnostics);
    std::vector<std::string> order;
    for (StageUnit* u : units) order.push_back(u->path);
    sort_unique(r.diagnostics, order);
  }

  bool stage_of(const std::string& path, Stage& s, LintResult& r) {
    if (options.stage_override) { s = options.stage; return true; }
    if (stage_from_path(path, s)) return true;
    r.setup_error = true;
    r.diagnostics.push_back(make_error(path, 0, 0, "stage",
                                       "cannot tell the shader stage from the file name: use .vert/.vs/.vsh or "
                                       ".frag/.fs/.fsh (or .vert.glsl/.frag.glsl), or give --stage"));
    return false;
  }

  std::unique_ptr<Analysis> pair(const std::string& vs, const std::string& fs) {
    auto a = std::make_unique<Analysis>();
    a->vertex = load(vs, Stage::vertex, a->result);
    a->fragment = load(fs, Stage::fragment, a->result);
    if (!a->vertex || !a->fragment) {
      // Lint what could be read on its own.
      if (a->vertex || a->fragment) {
        LintResult keep = std::move(a->result);
        a->result = LintResult{};
        analyse(*a);
        keep.merge(std::move(a->result));
        a->result = std::move(keep);
      }
      return a;
    }
    analyse(*a);
    return a;
  }
};

Linter::Linter(LintOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  ensure_glslang_initialized();
}
Linter::~Linter() = default;

LintResult Linter::lint_pair(const std::string& vs, const std::string& fs) {
  return std::move(impl_->pair(vs, fs)->result);
}

LintResult Linter::lint_file(const std::string& path) {
  LintResult r;
  Stage s;
  if (!impl_->stage_of(path, s, r)) return r;
  Analysis a;
  auto u = impl_->load(path, s, a.result);
  if (!u) return std::move(a.result);
  (s == Stage::vertex ? a.vertex : a.fragment) = std::move(u);
  impl_->analyse(a);
  return std::move(a.result);
}

LintResult Linter::lint_paths(const std::vector<std::string>& paths) {
  LintResult r;
  std::vector<std::string> files;
  for (const auto& p : paths) {
    if (is_dir(p)) {
      size_t before = files.size();
      list_shaders(p, files);
      if (files.size() == before)
        r.diagnostics.push_back(make_warning(p, 0, 0, "io", "no shader files (.vert, .frag, ...) in this folder"));
      continue;
    }
    struct stat st;
    if (::stat(p.c_str(), &st) != 0) {
      r.setup_error = true;
      r.diagnostics.push_back(make_error(p, 0, 0, "io", "no such file or folder"));
      continue;
    }
    files.push_back(p);
  }
  // Group by stem: one vertex and one fragment shader with the same stem form a pair.
  std::map<std::string, std::vector<std::pair<std::string, Stage>>> by_stem;
  std::vector<std::string> stems;
  std::set<std::string> seen;
  for (const auto& f : files) {
    if (!seen.insert(f).second) continue;
    Stage s;
    if (!impl_->stage_of(f, s, r)) continue;
    std::string stem = impl_->options.stage_override ? f : stage_stem(f);
    if (!by_stem.count(stem)) stems.push_back(stem);
    by_stem[stem].push_back({f, s});
  }
  for (const auto& stem : stems) {
    const auto& group = by_stem[stem];
    const std::string *vs = nullptr, *fs = nullptr;
    int nv = 0, nf = 0;
    for (const auto& [f, s] : group) {
      if (s == Stage::vertex) { vs = &f; ++nv; }
      else { fs = &f; ++nf; }
    }
    if (nv == 1 && nf == 1) {
      r.merge(lint_pair(*vs, *fs));
      continue;
    }
    for (const auto& [f, s] : group) {
      Analysis a;
      auto u = impl_->load(f, s, a.result);
      if (u) {
        (s == Stage::vertex ? a.vertex : a.fragment) = std::move(u);
        impl_->analyse(a);
      }
      r.merge(std::move(a.result));
    }
  }
  return r;
}

LintResult Linter::lint_cases(const std::vector<std::string>& case_paths) {
  LintResult r;
  std::vector<std::string> files = find_case_files(case_paths, r.diagnostics);
  if (!r.diagnostics.empty()) r.setup_error = true;
  std::map<std::pair<std::string, std::string>, std::unique_ptr<Analysis>> pairs;
  std::vector<std::pair<std::string, std::string>> order;
  struct Job {
    std::string case_file;
    std::pair<std::string, std::string> key;
    const std::vector<UniformValue>* values;
  };
  std::vector<CaseLoad> loads;
  loads.reserve(files.size());
  std::vector<Job> jobs;
  for (const auto& f : files) {
    ++r.files;
    r.paths.push_back(f);
    loads.push_back(load_case_file(f));
    CaseLoad& load = loads.back();
    for (auto& d : load.diagnostics) r.diagnostics.push_back(d);
    if (!load.spec) {
      r.setup_error = true;
      continue;
    }
    for (const ObjectSpec& obj : load.spec->objects) {
      auto key = std::make_pair(obj.shaders.vertex, obj.shaders.fragment);
      if (!pairs.count(key)) {
        pairs[key] = impl_->pair(key.first, key.second);
        order.push_back(key);
      }
      jobs.push_back(Job{f, key, &obj.uniforms});
    }
  }
  for (const auto& key : order) r.merge(LintResult(pairs[key]->result));
  for (const Job& job : jobs) {
    Analysis& a = *pairs[job.key];
    if (!a.vertex || !a.fragment || !a.link.linked) continue;  // the pair's own errors are reported already
    BindingContext ctx;
    ctx.vertex = a.vertex.get();
    ctx.fragment = a.fragment.get();
    ctx.uniforms = a.link.uniforms;
    ctx.case_file = job.case_file;
    ctx.values = job.values;
    ctx.builtin_names = {"model", "view", "projection", "viewPos"};
    Diagnostics findings;
    for (const auto& rule : impl_->rules) {
      Findings out(*rule, findings);
      rule->check_bindings(ctx, out);
    }
    if (const LintConfig* c = impl_->config_for(job.case_file, r)) apply_config(*c, findings);
    std::map<std::string, std::string> sources;
    r.suppressed += apply_suppressions(findings, sources);
    for (auto& d : findings) r.diagnostics.push_back(std::move(d));
  }
  sort_unique(r.diagnostics, files);
  return r;
}

LintResult lint_pair(const std::string& vs, const std::string& fs, const LintOptions& options) {
  Linter l(options);
  return l.lint_pair(vs, fs);
}

LintResult lint_paths(const std::vector<std::string>& paths, const LintOptions& options) {
  Linter l(options);
  return l.lint_paths(paths);
}

}  // namespace sc::lint
