// interface-mismatch: a vertex output and the fragment input of the same name differ in
// type or interpolation (flat / noperspective / smooth). glslang 12 catches type
// differences at link time without a location, and misses interpolation entirely;
// Mesa rejects both. Reported at the fragment declaration, naming the vertex one.
#include "lint/ast_util.h"
#include "lint/rules/rules.h"

namespace sc::lint {
namespace {

using namespace glslang;

std::string type_text(const TType& t) {
  std::string prefix;
  switch (t.getBasicType()) {
    case EbtDouble: prefix = "d"; break;
    case EbtInt: prefix = "i"; break;
    case EbtUint: prefix = "u"; break;
    case EbtBool: prefix = "b"; break;
    default: break;
  }
  std::string s;
  if (t.isStruct()) s = t.getTypeName().c_str();
  else if (t.isMatrix())
    s = prefix + "mat" + std::to_string(t.getMatrixCols()) +
        (t.getMatrixCols() == t.getMatrixRows() ? "" : "x" + std::to_string(t.getMatrixRows()));
  else if (t.isVector()) s = prefix + "vec" + std::to_string(t.getVectorSize());
  else s = TType::getBasicString(t.getBasicType());
  if (t.isArray()) s += "[" + (t.isSizedArray() ? std::to_string(t.getOuterArraySize()) : std::string()) + "]";
  return s;
}

std::string interpolation(const TQualifier& q) {
  if (q.flat) return "flat";
  if (q.nopersp) return "noperspective";
  return "smooth";
}

class InterfaceMismatch : public Rule {
 public:
  const char* id() const override { return "interface-mismatch"; }
  Severity default_severity() const override { return Severity::error; }
  const char* doc() const override { return "a vertex output and fragment input of the same name with different types or interpolation qualifiers"; }
  const char* help() const override {
    return "Vertex outputs and fragment inputs are matched by name and must agree in type, array size and "
           "interpolation qualifier (flat/noperspective/smooth). Mesa refuses to link such a pair; other "
           "drivers may accept it and interpolate garbage. Declare both sides identically.";
  }
  void check_pair(const StageUnit& vs, const StageUnit& fs, Findings& out) const override {
    for (TIntermSymbol* fin : linker_objects(fs.root())) {
      if (fin->getQualifier().storage != EvqVaryingIn) continue;
      std::string name = symbol_name(fin);
      if (fin->getType().getBasicType() == EbtBlock) {
        check_block(vs, fs, fin, out);
        continue;
      }
      if (name.compare(0, 3, "gl_") == 0) continue;
      const TIntermSymbol* vout = find_linker_object(vs.root(), name);
      if (!vout || vout->getQualifier().storage != EvqVaryingOut) continue;
      const Declaration* fd = find_declaration(fs.scan, name, {"in", "varying"});
      const Declaration* vd = find_declaration(vs.scan, name, {"out", "varying"});
      std::string where;
      if (vd) {
        Origin o = vs.source.origin(vd->line);
        where = " (" + vs.source.files[o.file] + ":" + std::to_string(o.line) + ")";
      }
      std::string ft = type_text(fin->getType()), vt = type_text(vout->getType());
      if (ft != vt) {
        out.add(fs, fd ? fd->line : 0, fd ? fd->column : 0,
                "fragment input '" + name + "' is " + ft + " but the vertex output" + where + " is " + vt);
        continue;
      }
      std::string fi = interpolation(fin->getQualifier()), vi = interpolation(vout->getQualifier());
      if (fi != vi)
        out.add(fs, fd ? fd->line : 0, fd ? fd->column : 0,
                "fragment input '" + name + "' is " + fi + " but the vertex output" + where + " is " + vi +
                    ": interpolation qualifiers must match");
    }
  }

 private:
  // Interface blocks match by block name, member by member, in order.
  void check_block(const StageUnit& vs, const StageUnit& fs, TIntermSymbol* fin, Findings& out) const {
    std::string block = fin->getType().getTypeName().c_str();
    if (block.compare(0, 3, "gl_") == 0) return;
    const TIntermSymbol* vout = nullptr;
    for (TIntermSymbol* v : linker_objects(vs.root()))
      if (v->getQualifier().storage == EvqVaryingOut && v->getType().getBasicType() == EbtBlock &&
          block == v->getType().getTypeName().c_str())
        vout = v;
    if (!vout) return;  // a missing block is interface-input-not-written's
    const Declaration* fd = nullptr;
    for (const auto& d : fs.scan.declarations)
      if (d.is_block && d.type == block && (d.storage == "in" || d.storage == "varying")) fd = &d;
    const TTypeList* fm = fin->getType().getStruct();
    const TTypeList* vm = vout->getType().getStruct();
    if (!fm || !vm) return;
    std::string problem;
    if (fm->size() != vm->size()) {
      problem = "has " + std::to_string(fm->size()) + " members but the vertex block has " + std::to_string(vm->size());
    } else {
      for (size_t i = 0; i < fm->size() && problem.empty(); ++i) {
        const TType& f = *(*fm)[i].type;
        const TType& v = *(*vm)[i].type;
        std::string fname = f.getFieldName().c_str(), vname = v.getFieldName().c_str();
        if (fname != vname)
          problem = "member " + std::to_string(i + 1) + " is '" + fname + "' but the vertex block's is '" + vname + "'";
        else if (type_text(f) != type_text(v))
          problem = "member '" + fname + "' is " + type_text(f) + " but the vertex block's is " + type_text(v);
        else if (interpolation(f.getQualifier()) != interpolation(v.getQualifier()) ||
                 interpolation(fin->getQualifier()) != interpolation(vout->getQualifier()))
          problem = "member '" + fname + "' has a different interpolation qualifier than in the vertex block";
      }
    }
    if (!problem.empty())
      out.add(fs, fd ? fd->line : 0, fd ? fd->column : 0, "fragment input block '" + block + "' " + problem);
  }
};

}  // namespace
std::unique_ptr<Rule> make_interface_mismatch_rule() { return std::make_unique<InterfaceMismatch>(); }
}  // namespace sc::lint
