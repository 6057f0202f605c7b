#include "lint/glslang_child.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/build_info.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <memory>

namespace sc::lint {

namespace {

constexpr int kTimeLimitMs = 20000;  // glslang compiles a shader in milliseconds; a hang is a bug

// The name glslang prints in its log (parse_glslang_log maps it back to the files).
const char* const kLogName = "shader";

EShLanguage to_glslang(Stage s) {
  switch (s) {
    case Stage::vertex: return EShLangVertex;
    case Stage::tess_control: return EShLangTessControl;
    case Stage::tess_evaluation: return EShLangTessEvaluation;
    case Stage::geometry: return EShLangGeometry;
    case Stage::fragment: return EShLangFragment;
    case Stage::compute: return EShLangCompute;
  }
  return EShLangFragment;
}

EProfile to_profile(const std::string& p) {
  if (p == "core") return ECoreProfile;
  if (p == "compatibility") return ECompatibilityProfile;
  if (p == "es") return EEsProfile;
  return ENoProfile;
}

// All errors rather than the first; columns where glslang can give them.
int message_flags(bool vulkan) {
  int flags = EShMsgDefault | EShMsgCascadingErrors;
#if defined(GLSLANG_VERSION_MAJOR) && GLSLANG_VERSION_MAJOR >= 15
  flags |= EShMsgDisplayErrorColumn;
#endif
  if (vulkan) flags |= EShMsgSpvRules | EShMsgVulkanRules;
  return flags;
}

// One glslang compile of the unit's text, as OpenGL GLSL or Vulkan GLSL (glslang's SPIR-V
// rules); a file without #version is the language's default.
std::unique_ptr<glslang::TShader> parse(const StageUnit& unit, bool vulkan, bool& ok) {
  auto shader = std::make_unique<glslang::TShader>(to_glslang(unit.stage));
  const char* text = unit.source.text.c_str();
  int length = static_cast<int>(unit.source.text.size());
  const char* name = kLogName;
  shader->setStringsWithLengthsAndNames(&text, &length, &name, 1);
  if (vulkan) {
    shader->setEnvInput(glslang::EShSourceGlsl, to_glslang(unit.stage), glslang::EShClientVulkan, 100);
    shader->setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_2);
    shader->setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_5);
  }
  ok = shader->parse(GetDefaultResources(), unit.language.default_version, to_profile(unit.language.default_profile),
                     false, false, static_cast<EShMessages>(message_flags(vulkan)));
  return shader;
}

// --- what the child writes: records of length-prefixed fields -------------------------------
class Writer {
 public:
  explicit Writer(int fd) : fd_(fd) {}
  explicit Writer(std::string* into) : into_(into) {}  // in this process (no child)
  void number(long v) { bytes(reinterpret_cast<const char*>(&v), sizeof v); }
  void text(const std::string& s) {
    number(static_cast<long>(s.size()));
    bytes(s.data(), s.size());
  }

 private:
  void bytes(const char* p, size_t n) {
    if (into_) {
      into_->append(p, n);
      return;
    }
    while (n > 0) {
      ssize_t w = ::write(fd_, p, n);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) ::_exit(3);
      p += w;
      n -= static_cast<size_t>(w);
    }
  }
  int fd_ = -1;
  std::string* into_ = nullptr;
};

class Reader {
 public:
  explicit Reader(const std::string& s) : s_(s) {}
  bool number(long& v) {
    if (s_.size() - at_ < sizeof v) return false;
    std::memcpy(&v, s_.data() + at_, sizeof v);
    at_ += sizeof v;
    return true;
  }
  bool text(std::string& out) {
    long n;
    if (!number(n) || n < 0 || static_cast<size_t>(n) > s_.size() - at_) return false;
    out = s_.substr(at_, static_cast<size_t>(n));
    at_ += static_cast<size_t>(n);
    return true;
  }

 private:
  const std::string& s_;
  size_t at_ = 0;
};

enum Record : long { kStage = 1, kLink = 2, kUniform = 3 };

// Compile, link, reflect, write each result as soon as it is known (so a crash of the
// child later still leaves the earlier stages' results).
void compile_records(const std::vector<const StageUnit*>& stages, bool link, Writer& w) {
  std::vector<std::unique_ptr<glslang::TShader>> shaders;
  bool all = true;
  for (const StageUnit* u : stages) {
    bool ok = false;
    shaders.push_back(parse(*u, u->language.vulkan, ok));
    bool vulkan_only = false;
    if (!ok && !u->language.vulkan) parse(*u, true, vulkan_only);
    all = all && ok;
    w.number(kStage);
    w.number(ok);
    w.number(vulkan_only);
    w.text(shaders.back()->getInfoLog());
  }
  if (link && all && stages.size() > 1) {
    glslang::TProgram program;
    for (auto& s : shaders) program.addShader(s.get());
    bool linked = program.link(static_cast<EShMessages>(message_flags(stages.front()->language.vulkan)));
    w.number(kLink);
    w.number(linked);
    w.text(program.getInfoLog());
    if (linked) {
      program.buildReflection(EShReflectionBasicArraySuffix);
      for (int i = 0; i < program.getNumUniformVariables(); ++i) {
        const glslang::TObjectReflection& u = program.getUniform(i);
        w.number(kUniform);
        w.text(u.name);
        w.number(u.glDefineType);
        w.number(u.size);
        // Members of uniform blocks come from a buffer, not from glUniform: name the block.
        w.text(u.index >= 0 && u.index < program.getNumUniformBlocks() ? program.getUniformBlock(u.index).name : "");
      }
    }
  }
}

[[noreturn]] void child(const std::vector<const StageUnit*>& stages, bool link, int fd) {
  Writer w(fd);
  compile_records(stages, link, w);
  ::_exit(0);
}

void parse_records(const std::string& data, GlslangOutcome& out) {
  Reader r(data);
  size_t stage = 0;
  long kind;
  while (r.number(kind)) {
    long a = 0, b = 0;
    std::string t, block;
    if (kind == kStage && stage < out.stages.size() && r.number(a) && r.number(b) && r.text(t)) {
      out.stages[stage++] = GlslangStageOutcome{true, a != 0, b != 0, t};
    } else if (kind == kLink && r.number(a) && r.text(t)) {
      out.linked = a != 0;
      out.link_log = t;
    } else if (kind == kUniform && r.text(t) && r.number(a) && r.number(b) && r.text(block)) {
      out.uniforms.push_back(GlslangUniform{t, static_cast<int>(a), static_cast<int>(b), block});
    } else {
      return;  // cut short by a crash: what came before counts
    }
  }
}

}  // namespace

GlslangOutcome run_glslang(const std::vector<const StageUnit*>& stages, bool link) {
  GlslangOutcome out;
  out.stages.resize(stages.size());
  int fds[2];
  if (::pipe(fds) != 0) {
    out.failure = std::string("cannot make a pipe: ") + std::strerror(errno);
    return out;
  }
  pid_t pid = ::fork();
  if (pid < 0) {
    // A sandboxed worker (grade's lint jobs, docs/SECURITY.md) may not fork: compile here
    // then. The job's own worker is the isolation: a glslang crash is that job's crash.
    // Intermittent before: the uninterrupted and resumed grades differed by this error.
    ::close(fds[0]);
    ::close(fds[1]);
    std::string data;
    Writer w(&data);
    compile_records(stages, link, w);
    parse_records(data, out);
    return out;
  }
  if (pid == 0) {
    ::close(fds[0]);
    // glslang prints some internal errors ("Unable to parse built-ins") itself: they must not
    // land in the parent's report on standard output.
    int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::close(null);
    }
    child(stages, link, fds[1]);
  }
  ::close(fds[1]);
  std::string data;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(kTimeLimitMs);
  bool timed_out = false;
  char buf[65536];
  while (true) {
    int left = static_cast<int>(
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count());
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    int n = ::poll(&p, 1, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      timed_out = n == 0;
      break;
    }
    ssize_t got = ::read(fds[0], buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;
    data.append(buf, static_cast<size_t>(got));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  parse_records(data, out);
  if (timed_out) out.failure = "ran past " + std::to_string(kTimeLimitMs / 1000) + " s";
  else if (WIFSIGNALED(status)) out.failure = "crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
  else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    out.failure = "ended with status " + std::to_string(WEXITSTATUS(status));
  return out;
}

}  // namespace sc::lint
