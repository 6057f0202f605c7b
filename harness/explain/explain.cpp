#include "explain/explain.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <memory>

#include "core/rule_ids.h"
#include "core/text_util.h"
#include "explain/cause_names.h"
#include "explain/mutant_match.h"
#include "explain/repairs.h"
#include "explain/other_views.h"
#include "explain/shader_view.h"
#include "run/draw_case.h"
#include "run/golden_match.h"

namespace sc {
namespace {

// The edits that came nearest, paired with each other when no single one passes.
constexpr size_t kPairedEdits = 9;

std::string percent(double f) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f %%", 100 * f);
  return b;
}

// One stage of the submission: the student's text (when they wrote it) and the reference's.
struct Stage {
  bool vertex = false;
  const StudentStage* student = nullptr;
  std::unique_ptr<ShaderView> view;       // the student's
  std::unique_ptr<ShaderView> reference;  // the reference's; null when unknown
};

struct Tried {
  size_t stage = 0;
  Repair repair;
  long failing = -1;  // against the expected image; 0: passes; -1: did not draw
  double rmse = 0;    // against the expected image: how much nearer it came, for pairing
};

class Search {
 public:
  Search(Renderer& renderer, const ExplainRequest& in) : renderer_(renderer), in_(in) {}

  Explanation run();

 private:
  // Draws `spec` with the student's stages, the texts given replacing theirs.
  bool draw(const CaseSpec& spec, const std::string* vertex_text, const std::string* fragment_text, Image& out);
  // The student's texts with edit a (and b) made: null for a stage no edit changes.
  bool edited_texts(const Tried* a, const Tried* b, std::string (&texts)[2], const std::string*& vt,
                    const std::string*& ft) const;
  // Failing pixels against the expected image (0: it passes; -1: not comparable), and the RMSE.
  long failing(const Image& img, double& rmse) const;
  bool render_edits(const Tried* a, const Tried* b, long& fails, double& rmse);
  // An edit that passes in the case's view passes seen from elsewhere too (other_views.h),
  // against the reference's renders there.
  bool holds_elsewhere(const Tried* a, const Tried* b);

  Cause cause_of(const Tried& t) const;
  bool explain_by_mutants(Explanation& e, std::string& closest);

  Renderer& renderer_;
  const ExplainRequest& in_;
  std::vector<Stage> stages_;
  Image ref_;
  bool have_ref_ = false;
  const Image* expected_ = nullptr;
  int rendered_ = 0;
  int max_candidates_ = 0;  // for these shaders (explain_candidates)
  // The other views (other_views.h) and the reference's render in each, drawn when the
  // first edit passes.
  struct Elsewhere {
    CaseSpec spec;
    Image reference;
    bool drawn = false;
  };
  std::vector<Elsewhere> others_;
};

bool Search::draw(const CaseSpec& spec, const std::string* vtext, const std::string* ftext, Image& out) {
  ShaderSource vs, fs;
  MainSources ms;
  for (const Stage& st : stages_) {
    ShaderSource& src = st.vertex ? vs : fs;
    const std::string* text = st.vertex ? vtext : ftext;
    src = {st.student->file, text ? *text : st.student->text};
    (st.vertex ? ms.vertex : ms.fragment) = &src;
  }
  CaseResult r;
  return draw_case(renderer_, spec, ms, out, r);
}

long Search::failing(const Image& img, double& rmse) const {
  GoldenMatch m = match_images({ExpectedImage{expected_, in_.expected_is8}}, img, in_.reference->tolerance);
  rmse = m.comparison.metrics.rmse;
  if (m.verdict == Verdict::pass) return 0;
  if (m.verdict != Verdict::fail) return -1;
  return std::max(1L, m.comparison.metrics.failing_pixels);
}

bool Search::edited_texts(const Tried* a, const Tried* b, std::string (&texts)[2], const std::string*& vt,
                          const std::string*& ft) const {
  for (size_t s = 0; s < stages_.size(); ++s) {
    texts[s] = stages_[s].student->text;
    const Tried* mine[2] = {a && a->stage == s ? a : nullptr, b && b->stage == s ? b : nullptr};
    if (mine[0] && mine[1]) {
      if (!combine_repairs(texts[s], mine[0]->repair, mine[1]->repair, texts[s])) return false;
    } else if (mine[0] || mine[1]) {
      texts[s] = (mine[0] ? mine[0] : mine[1])->repair.text;
    }
  }
  vt = ft = nullptr;
  for (size_t s = 0; s < stages_.size(); ++s) (stages_[s].vertex ? vt : ft) = &texts[s];
  return true;
}

bool Search::render_edits(const Tried* a, const Tried* b, long& fails, double& rmse) {
  std::string texts[2];
  const std::string *vt = nullptr, *ft = nullptr;
  if (!edited_texts(a, b, texts, vt, ft)) return false;
  Image img;
  ++rendered_;
  if (!draw(*in_.reference, vt, ft, img)) return fails = -1, true;
  fails = failing(img, rmse);
  return true;
}

bool Search::holds_elsewhere(const Tried* a, const Tried* b) {
  if (!have_ref_) return true;  // nothing to look from elsewhere with
  if (others_.empty())
    for (size_t k = 0; k <= std::size(kOtherViews); ++k) {
      others_.push_back({k < std::size(kOtherViews) ? other_view(*in_.reference, kOtherViews[k])
                                                    : highlight_view(*in_.reference),
                         Image(), false});
      CaseResult scratch;
      others_.back().drawn = draw_case(renderer_, others_.back().spec, MainSources{}, others_.back().reference, scratch);
    }
  std::string texts[2];
  const std::string *vt = nullptr, *ft = nullptr;
  if (!edited_texts(a, b, texts, vt, ft)) return true;
  for (const Elsewhere& o : others_) {
    Image img;
    if (!o.drawn || !draw(o.spec, vt, ft, img)) continue;
    const GoldenMatch m = match_images({ExpectedImage{&o.reference, false}}, img, in_.reference->tolerance);
    if (std::getenv("SHADERCHECK_EXPLAIN_DEBUG"))
      std::fprintf(stderr, "seen from elsewhere: failing %ld\n", m.comparison.metrics.failing_pixels);
    if (m.verdict != Verdict::pass) return false;
  }
  return true;
}

Cause Search::cause_of(const Tried& t) const {
  const Stage& st = stages_[t.stage];
  const Repair& r = t.repair;
  Cause c;
  c.term = repair_term(r, st.vertex);
  c.file = st.student->file;
  const size_t quoted = as_quoted(st.student->text, r).begin;  // where the phrase's quote starts
  c.line = st.view->line_of(quoted);
  c.column = st.view->column_of(quoted);
  c.phrase = edit_phrase(st.student->text, r, "here");
  return c;
}

Explanation Search::run() {
  Explanation e;
  const ExplainRequest& in = in_;
  if (!in.reference || !in.theirs || in.reference->objects.empty() || (!in.vertex && !in.fragment)) return e;
  const ShaderPaths& own = in.reference->objects[0].shaders;
  for (const StudentStage* s : {in.fragment, in.vertex}) {
    if (!s) continue;
    Stage st;
    st.vertex = s == in.vertex;
    st.student = s;
    st.view = std::make_unique<ShaderView>(s->text);
    std::string ref_text;
    if (!in.reference_is_student && read_text_file(st.vertex ? own.vertex : own.fragment, ref_text))
      st.reference = std::make_unique<ShaderView>(ref_text);
    stages_.push_back(std::move(st));
  }
  if (!in.reference_is_student) {
    CaseResult scratch;
    have_ref_ = draw_case(renderer_, *in.reference, MainSources{}, ref_, scratch);
  }
  expected_ = in.expected ? in.expected : have_ref_ ? &ref_ : nullptr;
  if (!expected_) return e;
  size_t tokens = 0;  // of the largest stage the student wrote: what each candidate compiles
  for (const Stage& st : stages_) tokens = std::max(tokens, st.view->tokens().size());
  max_candidates_ = explain_candidates(in.max_candidates, tokens);
  double base_rmse = 0;
  const long base = failing(*in.theirs, base_rmse);
  if (base <= 0) return e;

  // 1. One edit of the student's file, every stage in turn.
  const int repair_limit = max_candidates_ / 2;
  std::vector<std::vector<Repair>> per_stage;
  for (const Stage& st : stages_)
    per_stage.push_back(make_repairs(*st.view, st.reference.get(), static_cast<size_t>(repair_limit)));
  // Both stages in one order: nearer to the reference first, then smaller edits.
  std::vector<Tried> tried;
  for (size_t s = 0; s < per_stage.size(); ++s)
    for (Repair& r : per_stage[s]) tried.push_back({s, std::move(r), -1, 0});
  std::stable_sort(tried.begin(), tried.end(), [](const Tried& x, const Tried& y) { return likelier(x.repair, y.repair); });
  if (static_cast<int>(tried.size()) > repair_limit) tried.resize(static_cast<size_t>(repair_limit));
  // The first edit that passes here and seen from elsewhere. One that passes here alone is
  // a second mistake hiding the first from this view, or one of two mistakes, the other
  // unseen here: pairs come first then, and it is named only when no pair does better.
  const Tried* passing = nullptr;
  const Tried* here_only = nullptr;
  for (Tried& t : tried) {
    render_edits(&t, nullptr, t.failing, t.rmse);
    if (std::getenv("SHADERCHECK_EXPLAIN_DEBUG"))
      std::fprintf(stderr, "repair %s `%s` -> `%s`: failing %ld of %ld\n", t.repair.op.c_str(),
                   stages_[t.stage].student->text.substr(t.repair.begin, t.repair.end - t.repair.begin).c_str(),
                   t.repair.replacement.c_str(), t.failing, base);
    if (t.failing != 0) continue;
    if (holds_elsewhere(&t, nullptr)) {
      passing = &t;
      break;
    }
    if (!here_only) here_only = &t;
  }
  auto name_single = [&](const Tried* t) {
    e.ran = e.found = e.verified = true;
    e.causes.push_back(cause_of(*t));
    // One edit that puts back the names of two terms: both named ("a; or b").
    const std::vector<std::string> terms = repair_terms(t->repair, stages_[t->stage].vertex);
    e.causes.back().term = terms.front();
    for (size_t k = 1; k < terms.size(); ++k) {
      e.also.push_back(e.causes.back());
      e.also.back().term = terms[k];
    }
    e.evidence = "your render matches the expected image (verified by rendering)";
    e.candidates = rendered_;
    return e;
  };
  if (passing) return name_single(passing);
  // 2. Two edits: pairs of those that came nearest (by RMSE: fixing one of two
  // mistakes may leave every pixel failing, but nearer).
  // Two mistakes can also hide each other (a brighter and a narrower highlight), so
  // the first edits that bring the code nearer to the reference are paired too.
  // Paired: first the edits that bring the code nearer the reference and the render
  // nearer the expected image, nearest first; then the first reference-ward edits
  // whatever their render; then those whose render came nearest.
  std::vector<const Tried*> closer, both, pool;
  for (const Tried& t : tried)
    if (t.failing > 0 && t.rmse < 0.95 * base_rmse) closer.push_back(&t);
  std::stable_sort(closer.begin(), closer.end(), [](const Tried* a, const Tried* b) { return a->rmse < b->rmse; });
  for (const Tried* t : closer)
    if (t->repair.closer < 0) both.push_back(t);
  auto add = [&](const Tried* t, size_t upto) {
    if (pool.size() < upto && std::find(pool.begin(), pool.end(), t) == pool.end()) pool.push_back(t);
  };
  if (here_only) pool.push_back(here_only);  // with the mistake this view does not show
  for (const Tried* t : both) add(t, kPairedEdits - 4);
  for (const Tried& t : tried)
    if (t.failing > 0 && t.repair.closer < 0) add(&t, kPairedEdits - 2);
  for (const Tried* t : closer) add(t, kPairedEdits);
  for (size_t i = 0; i < pool.size(); ++i)
    for (size_t j = i + 1; j < pool.size(); ++j) {
      long fails = -1;
      double rmse = 0;
      if (!render_edits(pool[i], pool[j], fails, rmse)) continue;
      if (std::getenv("SHADERCHECK_EXPLAIN_DEBUG"))
        std::fprintf(stderr, "pair %s `%s` + %s `%s`: failing %ld of %ld\n", pool[i]->repair.op.c_str(),
                     pool[i]->repair.replacement.c_str(), pool[j]->repair.op.c_str(),
                     pool[j]->repair.replacement.c_str(), fails, base);
      if (fails != 0 || !holds_elsewhere(pool[i], pool[j])) continue;
      e.ran = e.found = e.verified = true;
      e.causes = {cause_of(*pool[i]), cause_of(*pool[j])};
      Cause& d = e.causes[1];
      d.phrase = edit_phrase(stages_[pool[j]->stage].student->text, pool[j]->repair,
                             "at " + (d.file != e.causes[0].file ? d.file + ":" : std::string()) +
                                 std::to_string(d.line) + ":" + std::to_string(d.column));
      e.evidence = "your render matches the expected image (verified by rendering)";
      e.candidates = rendered_;
      return e;
    }
  if (here_only) return name_single(here_only);
  // 3. A mistake of the reference's that gives the student's image.
  std::string closest;
  if (explain_by_mutants(e, closest)) return e;
  e.candidates = rendered_;
  e.ran = e.candidates > 0;
  // 4. One edit that fixes most of the difference and brings the code nearer the
  // reference (not a trick that happens to brighten the right pixels): a real
  // mistake, with more besides.
  if (!both.empty() && both[0]->rmse <= 0.5 * base_rmse) {
    e.found = true;
    e.causes.push_back(cause_of(*both[0]));
    char share[32];
    std::snprintf(share, sizeof share, "%.0f %%", 100 * (1 - both[0]->rmse / base_rmse));
    e.evidence = "your render comes nearer the expected image (" + std::string(share) +
                 " of the RMS difference goes, verified by rendering), so something else differs too";
    return e;
  }
  e.evidence = "none of the " + std::to_string(e.candidates) + " single edits and mistakes tried reproduces your render" +
               (closest.empty() ? "" : " (the closest, " + closest + ")");
  return e;
}

// The student's statement that does the job of the reference's statement holding `offset`.
const Statement* student_statement(const Stage& st, size_t offset, Alignment& a) {
  if (!st.reference) return nullptr;
  a = align(*st.view, *st.reference);
  const auto& rs = st.reference->statements();
  for (size_t k = 0; k < rs.size(); ++k) {
    const auto& t = st.reference->tokens();
    if (t[rs[k].first].begin <= offset && offset < t[rs[k].last].end)
      return a.student_statement[k] >= 0 ? &st.view->statements()[static_cast<size_t>(a.student_statement[k])]
                                         : nullptr;
  }
  return nullptr;
}

// Names a mutant of the reference for the student: at their statement that does the
// same job, quoting it. True when that statement reads like the mistake (it is nearer
// to the mutated reference statement than to the reference's own): the student's code
// can contain this mistake.
bool locate(const Stage& st, Mutant m, Cause& cause) {
  bool in_their_code = false;
  Alignment a;
  if (const Statement* s = student_statement(st, m.begin, a)) {
    const size_t at = st.view->tokens()[s->first].begin;
    cause.file = st.student->file;
    cause.line = st.view->line_of(at);
    cause.column = st.view->column_of(at);
    // Token bags, the student's names written as the reference's.
    auto bag = [](const ShaderView& v, size_t first, size_t last, const std::map<std::string, std::string>* names) {
      std::vector<std::string> out;
      for (size_t k = first; k <= last && k < v.tokens().size(); ++k) {
        std::string w = v.tokens()[k].text;
        if (names && names->count(w)) w = names->at(w);
        out.push_back(w);
      }
      std::sort(out.begin(), out.end());
      return out;
    };
    auto likeness = [](const std::vector<std::string>& x, const std::vector<std::string>& y) {
      std::vector<std::string> c;
      std::set_intersection(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(c));
      return static_cast<double>(c.size()) / static_cast<double>(std::max<size_t>(1, x.size() + y.size() - c.size()));
    };
    const ShaderView mutated(m.text);
    const auto& rs = st.reference->statements();
    for (size_t k = 0; k < rs.size() && k < mutated.statements().size(); ++k) {
      const auto& rt = st.reference->tokens();
      if (!(rt[rs[k].first].begin <= m.begin && m.begin < rt[rs[k].last].end)) continue;
      const auto theirs = bag(*st.view, s->first, s->last, &a.to_reference);
      const Statement& ms = mutated.statements()[k];
      in_their_code = likeness(theirs, bag(mutated, ms.first, ms.last, nullptr)) >
                      likeness(theirs, bag(*st.reference, rs[k].first, rs[k].last, nullptr));
    }
    if (in_their_code) {
      m.context = st.view->source(s->first, s->last);  // quote their line, not the reference's
    } else {
      // Their statement does not read like the mistake: the image fits it, their line
      // does not show it, so the note names no line of theirs (and quotes none of ours).
      cause.line = cause.column = 0;
    }
  }
  CauseName cn = name_cause(m, in_their_code);
  cause.term = cn.term;
  cause.phrase = cn.phrase;
  return in_their_code;
}

bool Search::explain_by_mutants(Explanation& e, std::string& closest) {
  if (!have_ref_ || in_.reference_is_student) return false;
  MutantSearch ms;
  ms.reference = in_.reference;
  ms.reference_render = &ref_;
  ms.theirs = in_.theirs;
  for (const Stage& st : stages_) (st.vertex ? ms.vertex : ms.fragment) = true;
  ms.limit = max_candidates_ - rendered_;
  int n = 0;
  std::vector<MutantFit> fits = fit_reference_mutants(renderer_, ms, n);
  rendered_ += n;
  e.candidates = rendered_;
  e.ran = rendered_ > 0;
  if (fits.empty()) return false;
  // Whether the student's own line reads like the mistake: the mutant's statement
  // is nearer to theirs than the reference's is.
  struct Named {
    const MutantFit* fit;
    Cause cause;
    bool in_their_code = false;
  };
  auto name = [&](const MutantFit& f) {
    Named out{&f, {}, false};
    for (const Stage& st : stages_)
      if (st.vertex == f.vertex) out.in_their_code = locate(st, f.mutant, out.cause);
    return out;
  };
  const MutantFit* best = nullptr;
  for (const MutantFit& f : fits)
    if (!best || f.score > best->score) best = &f;
  if (!best->close()) {
    closest = name(*best).cause.phrase + ", matches " + percent(best->match) + " of the pixels that differ";
    return false;
  }
  // Mistakes the image cannot tell apart: the one the student's code can contain first.
  std::vector<Named> equal;
  for (const MutantFit& f : fits)
    if (&f == best || (f.score >= best->score - 0.005 && f.match >= 0.9)) equal.push_back(name(f));
  std::stable_sort(equal.begin(), equal.end(), [](const Named& a, const Named& b) {
    return a.in_their_code != b.in_their_code ? a.in_their_code : a.fit->score > b.fit->score;
  });
  const Named& top = equal.front();
  e.found = true;
  e.causes.push_back(top.cause);
  for (const Named& n : equal) {
    bool seen = n.cause.term == top.cause.term;
    for (const Cause& c : e.also) seen = seen || c.term == n.cause.term;
    if (!seen && e.also.size() < 2) e.also.push_back(n.cause);
  }
  char lim[32];
  const double limit = in_.reference->tolerance.threshold > 0 ? in_.reference->tolerance.threshold : 2.5 / 255;
  std::snprintf(lim, sizeof lim, "%.1f/255", limit * 255);
  const MutantFit& f = *top.fit;
  if (f.match >= 0.9) {
    e.evidence = "your render matches the reference with this mistake within " + std::string(lim) + " on " +
                 percent(f.match) + " of the " + std::to_string(f.pixels) + " pixels that differ";
  } else {
    const std::string v = implied_value(f.mutant, f.scale);
    e.evidence = "your render differs from the reference the way changing " + f.mutant.before + " does" +
                 (v.empty() ? "" : " (to about " + v + ")") + ": that change accounts for " +
                 percent(1.0 - f.residual) + " of the difference";
  }
  return true;
}

}  // namespace

Explanation explain_submission(Renderer& renderer, const ExplainRequest& request) {
  return Search(renderer, request).run();
}

Diagnostic explanation_note(const Explanation& e, const std::string& file) {
  if (!e.found || e.causes.empty())
    return Diagnostic{file, 0, 0, Severity::note, rule_id::kCauseNone,
                      "no single likely cause: " + e.evidence};
  const Cause& c = e.causes[0];
  const std::string where = c.file.empty() ? file : c.file;
  std::string terms = c.term, message;
  if (e.causes.size() > 1) {
    const Cause& d = e.causes[1];
    if (d.term != c.term) terms += "; and " + d.term;
    message = std::string("likely causes (") + terms + "): two mistakes: " + c.phrase + ", and " + d.phrase +
              ", " + e.evidence;
  } else if (e.verified) {
    for (const Cause& a : e.also) terms += "; or " + a.term;  // the terms of one edit
    message = "likely cause (" + terms + "): " + c.phrase + " " + e.evidence;
  } else {
    std::string phrases = c.phrase;
    for (const Cause& a : e.also) terms += "; or " + a.term, phrases += "; or " + a.phrase;
    message = "likely cause (" + terms + "): " + phrases + "; " + e.evidence +
              (e.also.empty() ? "" : " (these mistakes give the same image)");
  }
  return Diagnostic{where, c.line, c.column, Severity::note, std::string(rule_id::kCausePrefix) + c.term, message};
}

}  // namespace sc
