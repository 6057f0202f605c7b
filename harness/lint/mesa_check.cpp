#include "lint/mesa_check.h"

#include <cstdlib>

#include "core/mesa_log.h"
#include "core/rule_ids.h"
#include "lint/compiler.h"
#include "render/driver_compiler.h"

namespace sc::lint {

namespace {

// Maps diagnostics whose file is unit.path and whose line is an expanded line back
// to the user's file and line (through #include).
void remap(Diagnostics& ds, const StageUnit& unit) {
  for (auto& d : ds) {
    while (d.message.size() > 2 && (d.message.back() == '.' || d.message.back() == ' ') &&
           d.message.compare(d.message.size() - 2, 2, "..") != 0)
      d.message.pop_back();
    if (d.file != unit.path || d.line <= 0) continue;
    Origin o = unit.source.origin(d.line);
    d.file = unit.source.files[o.file];
    d.line = o.line;
  }
}

// The driver's messages on the expanded text, mapped back to the user's files.
class DriverChecker : public MesaChecker {
 public:
  explicit DriverChecker(std::unique_ptr<DriverCompiler> driver) : driver_(std::move(driver)) {}

  Diagnostics check(const StageUnit* vs, const StageUnit* fs) override {
    ShaderSource v, f;
    if (vs) v = {vs->path, vs->source.text};
    if (fs) f = {fs->path, fs->source.text};
    Diagnostics out = driver_->check(vs ? &v : nullptr, fs ? &f : nullptr, rule_id::kMesaCompile, rule_id::kMesaLink);
    // A link is only reported when both stages compiled; the "does not link" fallback
    // message is the renderer's wording, kept.
    for (const StageUnit* u : {vs, fs})
      if (u) {
        remap(out, *u);
        drop_bom_errors(*u, out);  // glslang's pass names the mark (compiler.cpp)
      }
    return out;
  }

 private:
  std::unique_ptr<DriverCompiler> driver_;
};

}  // namespace

std::unique_ptr<MesaChecker> MesaChecker::open(std::string& error) {
  std::unique_ptr<DriverCompiler> driver = DriverCompiler::open(error);
  if (!driver) return nullptr;
  return std::make_unique<DriverChecker>(std::move(driver));
}

void merge_mesa(Diagnostics& g, Diagnostics&& mesa) {
  for (auto& m : mesa) {
    bool merged = false;
    for (auto& d : g) {
      if (d.file != m.file || d.line != m.line || d.line == 0) continue;
      bool same_kind = (m.rule == rule_id::kMesaCompile && d.rule == rule_id::kCompile) || (m.rule == rule_id::kMesaLink && d.rule == rule_id::kLink);
      if (!same_kind || d.severity != Severity::error || m.severity != Severity::error) continue;
      if (d.column == 0) d.column = m.column;
      merged = true;
      break;
    }
    if (!merged) g.push_back(std::move(m));
  }
}

}  // namespace sc::lint
