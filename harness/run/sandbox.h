// The worker sandbox (docs/SECURITY.md). A worker runs code that came from a
// student or a pull request: the shaders, compiled and executed by the GL
// driver. After the worker's renderer is set up (the driver has loaded its
// libraries and made its context), the worker gives up what no job needs:
//  - new privileges (PR_SET_NO_NEW_PRIVS), core files;
//  - files: Landlock (Linux 5.13+) limits reads to the jobs' inputs and the
//    system's libraries and data, writes to the jobs' outputs and caches;
//  - system calls: a seccomp filter refuses sockets (no network), exec, ptrace,
//    process_vm_*, mount/namespace/module/keyring/bpf calls and new processes
//    (threads stay allowed: llvmpipe draws with them), with EPERM rather than a
//    kill, so a library that tries gets an error it can report.
// Where the kernel lacks Landlock the rest still applies and status() says so.
#pragma once
#include <string>
#include <vector>

namespace sc {

struct SandboxPolicy {
  bool enabled = false;
  std::vector<std::string> read_paths;   // files or folders the jobs read (beside the system's)
  std::vector<std::string> write_paths;  // folders the jobs write into (outputs, caches)
};

struct SandboxStatus {
  bool applied = false;
  bool landlock = false;   // file rules in force
  bool seccomp = false;    // system-call filter in force
  std::string note;        // why a part is missing
};

// Applies `policy` to this process and every thread it starts from now on.
// Only call it in a worker: there is no way back.
SandboxStatus apply_sandbox(const SandboxPolicy& policy);

// The Mesa shader cache folder this process would write (MESA_SHADER_CACHE_DIR,
// XDG_CACHE_HOME/mesa_shader_cache or the passwd home's .cache/mesa_shader_cache).
std::string mesa_shader_cache_dir();

}  // namespace sc
