#include "run/sandbox.h"

#include <fcntl.h>
#include <linux/landlock.h>
#include <pwd.h>
#include <sched.h>
#include <seccomp.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace fs = std::filesystem;

namespace sc {
namespace {

// What the system's libraries may read after the context exists: lazily loaded
// libraries and their data (LLVM, Mesa's drirc), locale and time zone files,
// and this process's own /proc entries (glibc and LLVM read them).
std::vector<std::string> system_read_paths() {
  // /etc only in part: the worker may run as root, and /etc/shadow is no input.
  std::vector<std::string> p = {"/usr", "/lib", "/lib64", "/etc/ld.so.cache", "/etc/ld.so.conf",
                                "/etc/ld.so.conf.d", "/etc/localtime", "/etc/drirc", "/etc/nsswitch.conf",
                                "/etc/passwd", "/etc/group", "/dev/null", "/dev/urandom", "/dev/zero",
                                "/sys/devices/system/cpu", "/dev/dri"};
  p.push_back("/proc/" + std::to_string(::getpid()));
  return p;
}

int landlock_abi() {
  long abi = ::syscall(SYS_landlock_create_ruleset, nullptr, 0, LANDLOCK_CREATE_RULESET_VERSION);
  return abi < 0 ? 0 : static_cast<int>(abi);
}

uint64_t read_access() {
  return LANDLOCK_ACCESS_FS_EXECUTE | LANDLOCK_ACCESS_FS_READ_FILE | LANDLOCK_ACCESS_FS_READ_DIR;
}

uint64_t write_access(int abi) {
  uint64_t w = LANDLOCK_ACCESS_FS_WRITE_FILE | LANDLOCK_ACCESS_FS_REMOVE_DIR | LANDLOCK_ACCESS_FS_REMOVE_FILE |
               LANDLOCK_ACCESS_FS_MAKE_DIR | LANDLOCK_ACCESS_FS_MAKE_REG | LANDLOCK_ACCESS_FS_MAKE_SYM;
#ifdef LANDLOCK_ACCESS_FS_REFER
  if (abi >= 2) w |= LANDLOCK_ACCESS_FS_REFER;  // rename of a temporary file into place
#endif
#ifdef LANDLOCK_ACCESS_FS_TRUNCATE
  if (abi >= 3) w |= LANDLOCK_ACCESS_FS_TRUNCATE;
#endif
  return w;
}

// Everything the ruleset handles; what no rule grants is denied.
uint64_t handled_access(int abi) {
  return read_access() | write_access(abi) | LANDLOCK_ACCESS_FS_MAKE_CHAR | LANDLOCK_ACCESS_FS_MAKE_SOCK |
         LANDLOCK_ACCESS_FS_MAKE_FIFO | LANDLOCK_ACCESS_FS_MAKE_BLOCK;
}

bool add_rule(int ruleset, const std::string& path, uint64_t access) {
  int fd = ::open(path.c_str(), O_PATH | O_CLOEXEC);
  if (fd < 0) return false;  // a path that does not exist needs no rule
  struct stat st {};
  if (::fstat(fd, &st) == 0 && !S_ISDIR(st.st_mode))
    access &= LANDLOCK_ACCESS_FS_EXECUTE | LANDLOCK_ACCESS_FS_READ_FILE | LANDLOCK_ACCESS_FS_WRITE_FILE
#ifdef LANDLOCK_ACCESS_FS_TRUNCATE
              | LANDLOCK_ACCESS_FS_TRUNCATE
#endif
        ;
  landlock_path_beneath_attr attr{};
  attr.allowed_access = access;
  attr.parent_fd = fd;
  long rc = ::syscall(SYS_landlock_add_rule, ruleset, LANDLOCK_RULE_PATH_BENEATH, &attr, 0);
  ::close(fd);
  return rc == 0;
}

bool apply_landlock(const SandboxPolicy& policy, std::string& note) {
  const int abi = landlock_abi();
  if (abi <= 0) {
    note = "Landlock is not available in this kernel: file access is not restricted";
    return false;
  }
  landlock_ruleset_attr attr{};
  attr.handled_access_fs = handled_access(abi);
  int ruleset = static_cast<int>(::syscall(SYS_landlock_create_ruleset, &attr, sizeof(attr), 0));
  if (ruleset < 0) {
    note = std::string("cannot create a Landlock ruleset: ") + std::strerror(errno);
    return false;
  }
  for (const std::string& p : system_read_paths()) add_rule(ruleset, p, read_access());
  for (const std::string& p : policy.read_paths) add_rule(ruleset, p, read_access());
  for (const std::string& p : policy.write_paths) {
    std::error_code ec;
    fs::create_directories(p, ec);  // before the rules: a folder made later could not be granted
    add_rule(ruleset, p, read_access() | write_access(abi));
  }
  long rc = ::syscall(SYS_landlock_restrict_self, ruleset, 0);
  ::close(ruleset);
  if (rc != 0) {
    note = std::string("cannot apply the Landlock ruleset: ") + std::strerror(errno);
    return false;
  }
  return true;
}

bool apply_seccomp(std::string& note) {
  scmp_filter_ctx ctx = seccomp_init(SCMP_ACT_ALLOW);
  if (!ctx) {
    note = "cannot create a seccomp filter";
    return false;
  }
  const int deny = SCMP_ACT_ERRNO(EPERM);
  const int denied[] = {
      SCMP_SYS(socket),        SCMP_SYS(connect),       SCMP_SYS(bind),          SCMP_SYS(listen),
      SCMP_SYS(accept),        SCMP_SYS(accept4),       SCMP_SYS(execve),        SCMP_SYS(execveat),
      SCMP_SYS(ptrace),        SCMP_SYS(process_vm_readv), SCMP_SYS(process_vm_writev), SCMP_SYS(mount),
      SCMP_SYS(umount2),       SCMP_SYS(pivot_root),    SCMP_SYS(chroot),        SCMP_SYS(setns),
      SCMP_SYS(unshare),       SCMP_SYS(keyctl),        SCMP_SYS(add_key),       SCMP_SYS(request_key),
      SCMP_SYS(bpf),           SCMP_SYS(perf_event_open), SCMP_SYS(init_module), SCMP_SYS(finit_module),
      SCMP_SYS(delete_module), SCMP_SYS(kexec_load),    SCMP_SYS(reboot),        SCMP_SYS(swapon),
      SCMP_SYS(swapoff),       SCMP_SYS(fork),          SCMP_SYS(vfork),
  };
  bool ok = true;
  for (int sc : denied) ok = ok && seccomp_rule_add(ctx, deny, sc, 0) == 0;
  // clone: threads (CLONE_THREAD) yes, new processes no. clone3 passes its
  // flags in memory a filter cannot read: ENOSYS makes glibc fall back to clone.
  ok = ok && seccomp_rule_add(ctx, deny, SCMP_SYS(clone), 1, SCMP_A0(SCMP_CMP_MASKED_EQ, CLONE_THREAD, 0)) == 0;
  ok = ok && seccomp_rule_add(ctx, SCMP_ACT_ERRNO(ENOSYS), SCMP_SYS(clone3), 0) == 0;
  ok = ok && seccomp_load(ctx) == 0;
  seccomp_release(ctx);
  if (!ok) note = "cannot load the seccomp filter";
  return ok;
}

}  // namespace

std::string mesa_shader_cache_dir() {
  if (const char* d = std::getenv("MESA_SHADER_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/mesa_shader_cache";
  const passwd* pw = ::getpwuid(::getuid());  // Mesa ignores $HOME (platform.md)
  return pw && pw->pw_dir ? std::string(pw->pw_dir) + "/.cache/mesa_shader_cache" : "";
}

SandboxStatus apply_sandbox(const SandboxPolicy& policy) {
  SandboxStatus s;
  if (!policy.enabled) return s;
  ::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0);  // required for Landlock and seccomp without CAP_SYS_ADMIN
  rlimit none{0, 0};
  ::setrlimit(RLIMIT_CORE, &none);
  std::string note;
  s.landlock = apply_landlock(policy, note);
  s.seccomp = apply_seccomp(note);
  s.applied = true;
  s.note = note;
  return s;
}

}  // namespace sc
