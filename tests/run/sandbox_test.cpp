// The worker sandbox really takes away what it says (docs/SECURITY.md): each
// check runs in a forked child, which applies the policy and reports back.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "run/sandbox.h"

namespace fs = std::filesystem;

namespace sc {
namespace {

// Runs `check` in a child under `policy`; returns its exit status (0 = as expected).
int in_sandbox(const SandboxPolicy& policy, int (*check)(const std::string&), const std::string& arg,
               SandboxStatus* status_out = nullptr) {
  int pipefd[2];
  if (::pipe(pipefd) != 0) return -1;
  pid_t pid = ::fork();
  if (pid == 0) {
    ::close(pipefd[0]);
    SandboxStatus s = apply_sandbox(policy);
    char flags[2] = {static_cast<char>(s.landlock), static_cast<char>(s.seccomp)};
    (void)!::write(pipefd[1], flags, 2);
    ::_exit(check(arg));
  }
  ::close(pipefd[1]);
  char flags[2] = {0, 0};
  (void)!::read(pipefd[0], flags, 2);
  ::close(pipefd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (status_out) {
    status_out->landlock = flags[0];
    status_out->seccomp = flags[1];
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

class SandboxTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root = fs::temp_directory_path() / ("sc_sandbox_" + std::to_string(::getpid()));
    fs::create_directories(root / "in");
    fs::create_directories(root / "out");
    fs::create_directories(root / "secret");
    std::ofstream(root / "in" / "shader.frag") << "void main() {}\n";
    std::ofstream(root / "secret" / "key") << "hunter2\n";
    policy.enabled = true;
    policy.read_paths = {(root / "in").string()};
    policy.write_paths = {(root / "out").string()};
  }
  void TearDown() override { fs::remove_all(root); }
  fs::path root;
  SandboxPolicy policy;
};

int can_read(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  return std::getline(in, line) ? 0 : 1;
}
int cannot_read(const std::string& path) { return can_read(path) == 0 ? 1 : 0; }
int can_write(const std::string& path) {
  std::ofstream out(path);
  out << "x";
  out.close();
  return out ? 0 : 1;
}
int cannot_write(const std::string& path) { return can_write(path) == 0 ? 1 : 0; }
int no_network(const std::string&) {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  return fd < 0 && errno == EPERM ? 0 : 1;
}
int no_new_process(const std::string&) {
  pid_t p = ::fork();
  if (p == 0) ::_exit(0);
  return p < 0 ? 0 : 1;
}
int no_exec(const std::string&) {
  char* argv[] = {const_cast<char*>("/bin/true"), nullptr};
  ::execv("/bin/true", argv);
  return errno == EPERM ? 0 : 1;
}
int threads_still_work(const std::string&) {
  int value = 0;
  std::thread t([&] { value = 42; });
  t.join();
  return value == 42 ? 0 : 1;
}

TEST_F(SandboxTest, NoNetworkNoExecNoNewProcessesButThreads) {
  SandboxStatus s;
  EXPECT_EQ(in_sandbox(policy, no_network, "", &s), 0);
  EXPECT_TRUE(s.seccomp);
  EXPECT_EQ(in_sandbox(policy, no_exec, ""), 0);
  EXPECT_EQ(in_sandbox(policy, no_new_process, ""), 0);
  EXPECT_EQ(in_sandbox(policy, threads_still_work, ""), 0) << "llvmpipe draws with threads";
}

TEST_F(SandboxTest, FilesOnlyWhereThePolicySays) {
  SandboxStatus s;
  EXPECT_EQ(in_sandbox(policy, can_read, (root / "in" / "shader.frag").string(), &s), 0);
  if (!s.landlock) GTEST_SKIP() << "Landlock is not available in this kernel: file rules not checked";
  EXPECT_EQ(in_sandbox(policy, cannot_read, (root / "secret" / "key").string()), 0);
  EXPECT_EQ(in_sandbox(policy, can_write, (root / "out" / "render.png").string()), 0);
  EXPECT_EQ(in_sandbox(policy, cannot_write, (root / "in" / "planted.frag").string()), 0);
  EXPECT_EQ(in_sandbox(policy, cannot_read, "/etc/shadow"), 0);
  EXPECT_EQ(in_sandbox(policy, can_read, "/proc/self/status"), 0) << "libraries read their own /proc entries";
  EXPECT_EQ(in_sandbox(policy, can_read, "/usr/share/drirc.d/00-mesa-defaults.conf"), 0);
}

TEST_F(SandboxTest, DisabledPolicyChangesNothing) {
  policy.enabled = false;
  EXPECT_EQ(in_sandbox(policy, can_read, (root / "secret" / "key").string()), 0);
  EXPECT_EQ(in_sandbox(policy, no_network, ""), 1);
}

}  // namespace
}  // namespace sc
