#include "run/result_codec.h"

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace sc {
namespace {

constexpr uint32_t kMagic = 0x53435231;  // "SCR1"

class Writer {
 public:
  template <typename T>
  void pod(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof(v));
  }
  void str(const std::string& s) {
    pod<uint64_t>(s.size());
    out_ += s;
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  template <typename T>
  bool pod(T& v) {
    if (in_.size() - at_ < sizeof(T)) return false;
    std::memcpy(&v, in_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  bool str(std::string& s) {
    uint64_t n = 0;
    if (!pod(n) || n > in_.size() - at_) return false;
    s.assign(in_.data() + at_, n);
    at_ += n;
    return true;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  const std::string& in_;
  size_t at_ = 0;
};

}  // namespace

std::string encode_result(const CaseResult& r) {
  Writer w;
  w.pod(kMagic);
  w.str(r.name);
  w.str(r.file);
  w.pod<int32_t>(static_cast<int32_t>(r.verdict));
  w.str(r.message);
  w.pod<uint64_t>(r.diagnostics.size());
  for (const Diagnostic& d : r.diagnostics) {
    w.str(d.file);
    w.pod<int32_t>(d.line);
    w.pod<int32_t>(d.column);
    w.pod<int32_t>(static_cast<int32_t>(d.severity));
    w.str(d.rule);
    w.str(d.message);
  }
  w.pod(r.metrics);  // plain numbers
  w.pod(r.phases);
  w.pod(r.time_ms);
  w.pod<uint64_t>(r.written.size());
  for (const std::string& f : r.written) w.str(f);
  w.str(r.renderer);
  w.str(r.backend);
  return w.take();
}

bool decode_result(const std::string& bytes, CaseResult& out, std::string& error) {
  Reader rd(bytes);
  CaseResult r;
  uint32_t magic = 0;
  int32_t verdict = 0;
  uint64_t n = 0;
  auto bad = [&](const char* what) {
    error = std::string("truncated or corrupt result (") + what + ")";
    return false;
  };
  if (!rd.pod(magic) || magic != kMagic) return bad("header");
  if (!rd.str(r.name) || !rd.str(r.file) || !rd.pod(verdict) || !rd.str(r.message)) return bad("case");
  if (verdict < 0 || static_cast<size_t>(verdict) >= kVerdictCount) return bad("verdict");
  r.verdict = static_cast<Verdict>(verdict);
  if (!rd.pod(n) || n > bytes.size()) return bad("diagnostics");
  for (uint64_t i = 0; i < n; ++i) {
    Diagnostic d;
    int32_t line = 0, column = 0, severity = 0;
    if (!rd.str(d.file) || !rd.pod(line) || !rd.pod(column) || !rd.pod(severity) || !rd.str(d.rule) ||
        !rd.str(d.message) || severity < 0 || severity > static_cast<int32_t>(Severity::error))
      return bad("diagnostic");
    d.line = line;
    d.column = column;
    d.severity = static_cast<Severity>(severity);
    r.diagnostics.push_back(std::move(d));
  }
  if (!rd.pod(r.metrics) || !rd.pod(r.phases) || !rd.pod(r.time_ms)) return bad("metrics");
  unsigned char present = 0;  // a bool copied as bytes: keep it 0 or 1
  std::memcpy(&present, &r.metrics.present, 1);
  r.metrics.present = present != 0;
  if (!rd.pod(n) || n > bytes.size()) return bad("files");
  for (uint64_t i = 0; i < n; ++i) {
    std::string f;
    if (!rd.str(f)) return bad("files");
    r.written.push_back(std::move(f));
  }
  if (!rd.str(r.renderer) || !rd.str(r.backend) || !rd.done()) return bad("trailer");
  out = std::move(r);
  return true;
}

}  // namespace sc
