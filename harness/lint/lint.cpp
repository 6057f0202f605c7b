#include "lint/lint.h"

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "cases/case_loader.h"
#include "core/file_walk.h"
#include "core/rule_ids.h"
#include "lint/binding_context.h"
#include "lint/compiler.h"
#include "lint/config.h"
#include "lint/finding_list.h"
#include "lint/frontend/parser.h"
#include "lint/interface.h"
#include "lint/mesa_check.h"
#include "lint/rule_registry.h"
#include "lint/suppress.h"

namespace sc::lint {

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

// The shaders under `dir` (core/file_walk: dotfiles skipped, folder links not
// followed), and the .glsl files whose names do not tell their stage (`unstaged`). A file that is a link to somewhere outside `dir` is refused by path:
// a committed `x.frag -> /proc/self/environ` or `-> ~/.ssh/id_rsa` must not be read.
void list_shaders(const std::string& dir, std::vector<std::string>& out, std::vector<std::string>& unstaged,
                  Diagnostics& refused) {
  std::error_code ec;
  const std::filesystem::path root = std::filesystem::weakly_canonical(std::filesystem::absolute(dir, ec), ec);
  const std::string prefix = root.string() + (root.string().back() == '/' ? "" : "/");
  for (const std::string& p : walk_files(dir, [](const std::string& f) {
         Stage s;
         return stage_from_path(f, s) || looks_like_shader(f);
       })) {
    const std::string real = std::filesystem::weakly_canonical(std::filesystem::absolute(p, ec), ec).string();
    if (ec || real.compare(0, prefix.size(), prefix) != 0) {
      refused.push_back(make_error(p, 0, 0, rule_id::kIo, "a link to a file outside " + dir + ": not read"));
      continue;
    }
    Stage s;
    (stage_from_path(p, s) ? out : unstaged).push_back(p);
  }
}

// What linting produced before it becomes a LintResult: findings keep their symbols
// (for removing duplicates) until the very end.
struct Report {
  FindingList findings;
  int suppressed = 0;
  int files = 0;
  std::vector<std::string> paths;
  bool setup_error = false;

  void merge(Report&& o) {
    for (Finding& f : o.findings) findings.push_back(std::move(f));
    suppressed += o.suppressed;
    files += o.files;
    paths.insert(paths.end(), o.paths.begin(), o.paths.end());
    setup_error = setup_error || o.setup_error;
  }

  LintResult result() && {
    LintResult r;
    flatten_into(std::move(findings), r);
    r.suppressed = suppressed;
    r.files = files;
    r.paths = std::move(paths);
    r.setup_error = setup_error;
    return r;
  }
};

// A compiled program (or single stage) kept alive while rules look at it.
struct Analysis {
  std::vector<std::unique_ptr<StageUnit>> units;  // in pipeline order; one for a single file
  LinkResult link;
  Report report;

  StageUnit* find(Stage s) const {
    for (const auto& u : units)
      if (u->stage == s) return u.get();
    return nullptr;
  }
  // The stage whose outputs the fragment shader reads: the last one before it.
  StageUnit* producer() const {
    StageUnit* p = nullptr;
    for (const auto& u : units)
      if (u->stage != Stage::fragment && u->stage != Stage::compute) p = u.get();
    return p;
  }
};

// The names of the rules that read more than one stage (for the notes that say they did not run).
std::string program_rule_names(const std::vector<std::unique_ptr<Rule>>& rules) {
  std::string names;
  for (const auto& r : rules)
    if (r->is_pair_rule() || r->needs_partner()) names += std::string(names.empty() ? "" : ", ") + r->id();
  return names;
}

// The rules a stage's incomplete syntax tree keeps from running: the rules of the
// stage, and in a program the rules that read several stages. The note says so, where
// the text went missing (an #include) or the front end's parser stopped, rather than
// leaving the user to wonder why a rule was quiet.
Diagnostic skipped_rules_note(const StageUnit& u, bool program, const std::vector<std::unique_ptr<Rule>>& rules) {
  const SyntaxTree& t = *u.syntax;
  Diagnostic d{u.path, 0, 0, Severity::note, rule_id::kSyntax, ""};
  std::string why;
  if (!u.source.diagnostics.empty()) {
    const Diagnostic& inc = u.source.diagnostics.front();
    d.file = inc.file;
    d.line = inc.line;
    d.column = inc.column;
    why = "part of this shader is missing (an #include could not be expanded)";
  } else {
    why = "the linter's GLSL parser could not read all of this shader";
    if (!t.diagnostics.empty()) {
      const Diagnostic& first = t.diagnostics.front();
      Origin o = u.source.origin(first.line);
      d.file = u.source.files[o.file];
      d.line = o.line;
      d.column = first.column;
      why += " (" + first.message + ")";
    }
  }
  d.message = why + ", so the rules that need its syntax tree did not run on it";
  if (program) d.message += "; nor did the rules that check several stages of the program (" + program_rule_names(rules) + ")";
  return d;
}

// A file without main() is one of several shader objects GL links into one stage (a library of
// functions): what the other objects use, and so which uniforms and inputs the program reads, is
// not in it.
Diagnostic no_main_note(const StageUnit& u, const std::vector<std::unique_ptr<Rule>>& rules) {
  return Diagnostic{u.path, 0, 0, Severity::note, rule_id::kProgram,
                    "no main() in this file: it is part of a stage linked from several shader objects, which the "
                    "linter was not given, so the rules that need the whole program did not run (" +
                        program_rule_names(rules) + ")"};
}

}  // namespace

struct Linter::Impl {
  LintOptions options;
  std::vector<std::unique_ptr<Rule>> rules = make_all_rules();
  std::map<std::string, LintConfig> configs;  // by config path
  std::set<std::string> bad_configs;
  std::unique_ptr<MesaChecker> mesa;
  bool mesa_failed = false;

  // What a file without #version is checked as, and the target: the command line, else the
  // config that applies to the file, else what desktop drivers do (1.10).
  Language language_for(const std::string& path, Report& r) {
    Language l;
    l.vulkan = options.vulkan;
    if (options.default_version) {
      l.default_version = options.default_version;
      l.default_profile = options.default_profile;
      l.default_from = "--default-version";
    } else if (const LintConfig* c = config_for(path, r); c && c->default_version) {
      l.default_version = c->default_version;
      l.default_profile = c->default_profile;
      l.default_from = c->path;
    }
    return l;
  }

  std::unique_ptr<StageUnit> load(const std::string& path, Stage stage, Report& r) {
    auto u = std::make_unique<StageUnit>();
    u->stage = stage;
    u->path = path;
    ++r.files;
    r.paths.push_back(path);
    if (!load_source(path, options.include_dirs, u->source, options.unsaved)) {
      r.setup_error = true;
      append_diagnostics(r.findings, std::move(u->source.diagnostics));
      return nullptr;
    }
    u->language = language_for(path, r);
    u->scan = scan_source(u->source.text);
    ParseOptions po;
    po.stage = stage;
    po.default_version = u->language.default_version;
    po.default_profile = u->language.default_profile;
    u->syntax = parse_glsl(u->scan.lexed, po);
    // Without an #include's text the tree is not the whole stage: rules judging the whole
    // stage (an unused uniform, a pair's interface) could be wrong.
    if (!u->source.diagnostics.empty()) u->syntax->complete = false;
    if (u->syntax->beyond_limits) {
      // 100 000 chained terms overflow glslang's traversal stack, a macro-doubling
      // bomb takes its preprocessor to gigabytes: the syntax error above says where.
      u->compiled = false;
      u->beyond_limits = true;
      u->compiler.push_back(Diagnostic{path, 0, 0, Severity::error, rule_id::kCompile,
                                       "not checked: the shader is beyond the linter's limits (see the note below); glslang did not compile it"});
    }
    return u;
  }

  // Finds, loads and caches the config that applies to `shader_path`.
  const LintConfig* config_for(const std::string& shader_path, Report& r) {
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
      if (bad_configs.insert(path).second) append_diagnostics(r.findings, std::move(ds));
      r.setup_error = true;
    }
    return &configs.emplace(path, c).first->second;
  }

  // Configured severities, disabled rules and NOLINT, for rule findings.
  void configure_and_suppress(FindingList& findings, const std::string& config_from, Report& r,
                              std::map<std::string, std::string>& sources) {
    if (const LintConfig* c = config_for(config_from, r)) {
      FindingList kept;
      for (Finding& f : findings)
        if (configure(*c, f.diagnostic)) kept.push_back(std::move(f));
      findings = std::move(kept);
    }
    r.suppressed += apply_suppressions(findings, sources);
  }

  void run_rules(Analysis& a, bool lab, FindingList& findings, Diagnostics& notes) {
    std::vector<StageUnit*> units;
    for (auto& u : a.units) units.push_back(u.get());
    const bool program = units.size() > 1;
    // Vulkan GLSL checked as OpenGL GLSL is not checked at all (its `target` warning says so).
    bool checked = true;
    for (StageUnit* u : units) checked = checked && !u->vulkan_only;
    if (!checked) return;
    // The rules that read other stages need every stage whole and with its main().
    bool whole = true, every_main = true;
    for (StageUnit* u : units) {
      whole = whole && u->ast();
      every_main = every_main && (!u->ast() || u->has_main());
    }
    StageUnit* fragment = a.find(Stage::fragment);
    StageUnit* producer = a.producer();
    for (const auto& rule : rules) {
      if (rule->is_lab_rule() && !lab) continue;
      Findings out(*rule, findings);
      for (StageUnit* u : units)
        if (!(rule->needs_partner() && (!every_main || (program && !whole)))) rule->check_stage(*u, out);
      if (program && whole && every_main && fragment && producer) rule->check_pair(*producer, *fragment, out);
    }
    for (StageUnit* u : units) {
      if (u->syntax && !u->syntax->complete) notes.push_back(skipped_rules_note(*u, program, rules));
      else if (u->syntax && !u->has_main()) notes.push_back(no_main_note(*u, rules));
    }
  }

  void analyse(Analysis& a, bool lab) {
    Report& r = a.report;
    std::vector<StageUnit*> units;
    for (auto& u : a.units) units.push_back(u.get());
    Diagnostics compiler;
    FindingList findings;
    const bool program = units.size() > 1;
    if (program) {
      std::vector<const StageUnit*> all(units.begin(), units.end());
      for (StageUnit* u : units) u->program = all;
    }
    // glslang compiles (and links) what is within the linter's limits, in a child process.
    std::vector<StageUnit*> checkable;
    for (StageUnit* u : units)
      if (!u->beyond_limits) checkable.push_back(u);
    if (!checkable.empty()) {
      a.link = compile_and_link(checkable, program && checkable.size() == units.size());
      for (auto& d : a.link.diagnostics) compiler.push_back(d);
    }
    for (StageUnit* u : units) {
      for (auto& d : u->source.diagnostics) compiler.push_back(d);
      for (auto& d : u->compiler) compiler.push_back(d);
    }
    // The rules read the front end's trees, whatever glslang thought of the stages: a
    // stage glslang rejects (Mesa may not) still gets its findings when the tree is whole.
    run_rules(a, lab, findings, compiler);
    if (options.mesa) mesa_check(a, compiler, r);
    std::map<std::string, std::string> sources;
    for (StageUnit* u : units)
      for (size_t i = 0; i < u->source.files.size(); ++i) sources[u->source.files[i]] = u->source.contents[i];
    configure_and_suppress(findings, units.back()->path, r, sources);
    FindingList all;
    append_diagnostics(all, std::move(compiler));
    for (Finding& f : findings) all.push_back(std::move(f));
    drop_repeats_of_rules(all);
    std::vector<std::string> order;
    for (StageUnit* u : units) order.push_back(u->path);
    sort_unique(all, order);
    for (Finding& f : all) r.findings.push_back(std::move(f));
  }

  // --mesa: Mesa compiles the vertex and fragment stages, and links them when they are the
  // whole program (a geometry or tessellation stage in between is glslang's alone).
  void mesa_check(Analysis& a, Diagnostics& compiler, Report& r) {
    if (!mesa && !mesa_failed) {
      std::string err;
      mesa = MesaChecker::open(err);
      if (!mesa) {
        mesa_failed = true;
        r.setup_error = true;
        compiler.push_back(make_error("", 0, 0, rule_id::kMesaCompile, "--mesa: " + err));
      }
    }
    if (!mesa) return;
    StageUnit* vs = a.find(Stage::vertex);
    StageUnit* fs = a.find(Stage::fragment);
    size_t others = a.units.size() - (vs ? 1 : 0) - (fs ? 1 : 0);
    if (others == 0) {
      merge_mesa(compiler, mesa->check(vs, fs));
    } else {
      if (vs) merge_mesa(compiler, mesa->check(vs, nullptr));
      if (fs) merge_mesa(compiler, mesa->check(nullptr, fs));
    }
  }

  bool stage_of(const std::string& path, Stage& s, Report& r) {
    if (options.stage_override) {
      s = options.stage;
      return true;
    }
    if (stage_from_path(path, s)) return true;
    r.setup_error = true;
    append_diagnostics(r.findings,
                       {make_error(path, 0, 0, rule_id::kStage,
                                   "cannot tell the shader stage from the file name: name it .vert/.frag/.geom/"
                                   ".tesc/.tese/.comp (or .vs/.fs/.gs, name_vs.glsl, .vertexshader ...), or give "
                                   "--stage")});
    return false;
  }

  // The outputs of a geometry or tessellation shader of another stem in the folder
  // (file scope `out`s with their locations), for the pair rules to ask whether it may be
  // the stage a fragment input comes from.
  std::vector<std::pair<std::string, int>> outputs_of(const std::string& path, Stage stage) {
    std::vector<std::pair<std::string, int>> outs;
    Report scratch;
    auto u = load(path, stage, scratch);
    if (!u || !u->ast()) return outs;
    for (const Symbol* o : u->ast()->globals)
      if (is_interface_output(*o)) outs.push_back({o->is_block() ? o->type.name : o->name, o->qualifiers.location()});
    return outs;
  }

  std::unique_ptr<Analysis> program(const std::vector<std::pair<Stage, std::string>>& stages, bool lab,
                                    bool by_stem = false, const std::string& middle_elsewhere = "",
                                    const std::vector<std::pair<std::string, int>>& middle_outputs = {}) {
    auto a = std::make_unique<Analysis>();
    std::vector<std::pair<Stage, std::string>> ordered = stages;
    std::stable_sort(ordered.begin(), ordered.end(),
                     [](const auto& x, const auto& y) { return static_cast<int>(x.first) < static_cast<int>(y.first); });
    for (const auto& [stage, path] : ordered)
      if (auto u = load(path, stage, a->report)) {
        u->program_by_stem = by_stem;
        u->middle_stage_elsewhere = middle_elsewhere;
        u->middle_outputs = middle_outputs;
        a->units.push_back(std::move(u));
      }
    if (!a->units.empty()) analyse(*a, lab);  // what could be read is linted on its own
    return a;
  }

  std::unique_ptr<Analysis> pair(const std::string& vs, const std::string& fs, bool lab) {
    return program({{Stage::vertex, vs}, {Stage::fragment, fs}}, lab);
  }

  Report file(const std::string& path, Stage s) {
    Analysis a;
    auto u = load(path, s, a.report);
    if (u) {
      a.units.push_back(std::move(u));
      analyse(a, options.lab_rules);
    }
    return std::move(a.report);
  }
};

Linter::Linter(LintOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  ensure_glslang_initialized();
}
Linter::~Linter() = default;

LintResult Linter::lint_pair(const std::string& vs, const std::string& fs) {
  return std::move(impl_->pair(vs, fs, impl_->options.lab_rules)->report).result();
}

LintResult Linter::lint_program(const std::vector<std::pair<Stage, std::string>>& stages) {
  return std::move(impl_->program(stages, impl_->options.lab_rules)->report).result();
}

LintResult Linter::lint_file(const std::string& path) {
  Report r;
  Stage s;
  if (!impl_->stage_of(path, s, r)) return std::move(r).result();
  return impl_->file(path, s).result();
}

namespace {

// True when the stages of one stem form a program GL can link: one vertex and one fragment
// shader, and at most one of each stage between them (no compute shader).
bool forms_program(const std::vector<std::pair<std::string, Stage>>& group) {
  int count[kStageCount] = {};
  for (const auto& f : group) ++count[static_cast<int>(f.second)];
  if (count[static_cast<int>(Stage::vertex)] != 1 || count[static_cast<int>(Stage::fragment)] != 1) return false;
  if (count[static_cast<int>(Stage::compute)]) return false;
  for (int c : count)
    if (c > 1) return false;
  return true;
}

}  // namespace

LintResult Linter::lint_paths(const std::vector<std::string>& paths) {
  Report r;
  std::vector<std::string> files;
  for (const auto& p : paths) {
    if (is_dir(p)) {
      size_t before = files.size();
      Diagnostics refused;
      std::vector<std::string> unstaged;
      list_shaders(p, files, unstaged, refused);
      if (!refused.empty()) r.setup_error = true;
      append_diagnostics(r.findings, std::move(refused));
      if (files.size() == before && !impl_->options.stage_override) {
        // Never "0 files, clean": a folder of shaders whose names do not say their stage (or
        // of none at all) is a mistake in the command, not a clean result.
        r.setup_error = true;
        std::string msg = unstaged.empty()
                              ? "no shader files in this folder (.vert, .frag, .geom, .vs, .fs, name_vs.glsl, ...)"
                              : std::to_string(unstaged.size()) + " .glsl file" + (unstaged.size() == 1 ? "" : "s") +
                                    " (" + unstaged.front() + (unstaged.size() > 1 ? ", ..." : "") +
                                    ") but none whose name tells its stage: name them .vert/.frag (or name_vs.glsl, "
                                    "name_fs.glsl ...), or give --stage";
        append_diagnostics(r.findings, {make_error(p, 0, 0, unstaged.empty() ? rule_id::kIo : rule_id::kStage, msg)});
      }
      if (impl_->options.stage_override) files.insert(files.end(), unstaged.begin(), unstaged.end());
      continue;
    }
    struct stat st;
    if (::stat(p.c_str(), &st) != 0 && !(impl_->options.unsaved && impl_->options.unsaved->find(p))) {
      r.setup_error = true;
      append_diagnostics(r.findings, {make_error(p, 0, 0, rule_id::kIo, "no such file or folder")});
      continue;
    }
    files.push_back(p);
  }
  // Group by stem: the stages of one stem form a program.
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
  // A vertex/fragment pair of one stem in a folder that holds a geometry or tessellation
  // shader of another name may not be the whole program. The folder is looked at whether the
  // files were given or not: `lint base.vert base.frag` beside a terrain.tese is `lint FOLDER`.
  std::map<std::string, std::vector<StagedFile>> middles;  // folder -> middle_stages_in(folder)
  auto middles_of = [&](const std::string& folder) -> const std::vector<StagedFile>& {
    auto it = middles.find(folder);
    return it != middles.end() ? it->second : middles.emplace(folder, middle_stages_in(folder)).first->second;
  };
  std::map<std::string, std::vector<std::pair<std::string, int>>> middle_outputs;
  for (const auto& stem : stems) {
    const auto& group = by_stem[stem];
    if (forms_program(group)) {
      std::vector<std::pair<Stage, std::string>> stages;
      for (const auto& [f, s] : group) stages.push_back({s, f});
      std::string elsewhere;
      std::vector<std::pair<std::string, int>> outputs;
      bool has_middle = false;
      for (const auto& [f, s] : group)
        has_middle = has_middle || s == Stage::geometry || s == Stage::tess_control || s == Stage::tess_evaluation;
      if (!has_middle)
        for (const StagedFile& m : middles_of(std::filesystem::path(group.front().first).parent_path().string()))
          if (m.stem != stem) {
            auto known = middle_outputs.find(m.file);  // parsed once per file, not once per pair
            if (known == middle_outputs.end())
              known = middle_outputs.emplace(m.file, impl_->outputs_of(m.file, m.stage)).first;
            const std::vector<std::pair<std::string, int>>& o = known->second;
            if (elsewhere.empty() && !o.empty()) elsewhere = std::filesystem::path(m.file).filename().string();
            outputs.insert(outputs.end(), o.begin(), o.end());
          }
      r.merge(std::move(impl_->program(stages, impl_->options.lab_rules, true, elsewhere, outputs)->report));
      continue;
    }
    for (const auto& [f, s] : group) r.merge(impl_->file(f, s));
  }
  return std::move(r).result();
}

LintResult Linter::lint_cases(const std::vector<std::string>& case_paths) {
  Report r;
  Diagnostics found;
  // A case file with an unsaved buffer is taken as named, even before it is first saved.
  const UnsavedFiles* unsaved = impl_->options.unsaved;
  std::vector<std::string> on_disk, files;
  for (const std::string& p : case_paths) (unsaved && unsaved->find(p) ? files : on_disk).push_back(p);
  if (!on_disk.empty() || case_paths.empty())
    for (std::string& f : find_case_files(on_disk, found)) files.push_back(std::move(f));
  if (!found.empty()) r.setup_error = true;
  append_diagnostics(r.findings, std::move(found));
  std::map<std::pair<std::string, std::string>, std::unique_ptr<Analysis>> pairs;
  std::vector<std::pair<std::string, std::string>> order;
  struct Job {
    std::string case_file;
    std::pair<std::string, std::string> key;
    const ObjectSpec* object;
    bool main;  // the case's top-level draw (objects[0])
  };
  std::vector<CaseLoad> loads;
  loads.reserve(files.size());
  std::vector<Job> jobs;
  for (const auto& f : files) {
    ++r.files;
    r.paths.push_back(f);
    const std::string* text = unsaved ? unsaved->find(f) : nullptr;
    loads.push_back(text ? load_case_text(*text, f) : load_case_file(f));
    CaseLoad& load = loads.back();
    append_diagnostics(r.findings, Diagnostics(load.diagnostics));
    if (!load.spec) {
      r.setup_error = true;
      continue;
    }
    for (const ObjectSpec& obj : load.spec->objects) {
      const bool main = &obj == &load.spec->objects.front();
      auto key = std::make_pair(obj.shaders.vertex, obj.shaders.fragment);
      if (!pairs.count(key)) {
        // Drawn on the lab's cube: the rules that judge a shader against it run too.
        pairs[key] = impl_->pair(key.first, key.second, true);
        order.push_back(key);
      }
      jobs.push_back(Job{f, key, &obj, main});
    }
  }
  for (const auto& key : order) r.merge(Report(pairs[key]->report));
  for (const Job& job : jobs) {
    Analysis& a = *pairs[job.key];
    StageUnit* vs = a.find(Stage::vertex);
    StageUnit* fs = a.find(Stage::fragment);
    if (!vs || !fs || !a.link.linked) continue;  // the pair's own errors are reported already
    BindingContext ctx = binding_context(*vs, *fs, a.link.uniforms, job.case_file, *job.object, job.main);
    FindingList findings;
    for (const auto& rule : impl_->rules) {
      Findings out(*rule, findings);
      rule->check_bindings(ctx, out);
    }
    std::map<std::string, std::string> sources;
    impl_->configure_and_suppress(findings, job.case_file, r, sources);
    for (Finding& f : findings) r.findings.push_back(std::move(f));
  }
  sort_unique(r.findings, files);
  return std::move(r).result();
}

}  // namespace sc::lint
