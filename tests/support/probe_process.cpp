#include "tests/support/probe_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <fstream>

namespace snell::test {
namespace fs = std::filesystem;
namespace {
#if defined(__SANITIZE_ADDRESS__)
#define SNELL_SANITIZED 1
// Resident set of a process from /proc/<pid>/statm (pages), in bytes; 0 if unreadable.
double resident_bytes(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/statm");
  double size = 0, resident = 0;
  if (!(f >> size >> resident)) return 0;
  return resident * double(sysconf(_SC_PAGESIZE));
}
#endif

} // namespace

ProbeResult run_probe(const std::string& probe, const fs::path& file, double timeout_s, rlim_t mem_bytes) {
  ProbeResult r;
  int fds[2];
  if (pipe(fds) != 0) {
    r.output = "pipe failed";
    return r;
  }
  const std::string arg = file.string();
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
#ifndef SNELL_SANITIZED
    const rlimit lim{mem_bytes, mem_bytes};
    setrlimit(RLIMIT_AS, &lim);
#endif
    const rlimit core{0, 0};
    setrlimit(RLIMIT_CORE, &core);
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    execl(probe.c_str(), probe.c_str(), arg.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  fcntl(fds[0], F_SETFL, O_NONBLOCK);
  int status = 0;
  rusage ru{};
  char buf[4096];
  for (;;) {
    ssize_t n;
    while ((n = read(fds[0], buf, sizeof buf)) > 0) r.output.append(buf, size_t(n));
    const pid_t w = wait4(pid, &status, WNOHANG, &ru);
    if (w == pid) break;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
#ifdef SNELL_SANITIZED
    if (resident_bytes(pid) > double(mem_bytes)) {
      r.over_memory = true;
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &ru);
      break;
    }
#endif
    if (el > timeout_s) {
      r.timed_out = true;
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &ru);
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    poll(&p, 1, 5);
  }
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof buf)) > 0) r.output.append(buf, size_t(n));
  close(fds[0]);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.max_rss_kb = ru.ru_maxrss;
  if (!r.timed_out && WIFEXITED(status)) {
    r.exited = true;
    r.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
  }
  while (!r.output.empty() && (r.output.back() == '\n' || r.output.back() == '\r')) r.output.pop_back();
  return r;
}


std::vector<ProbeResult> run_probes(const std::string& probe, const std::vector<fs::path>& files, double timeout_s,
                                    rlim_t mem_bytes, unsigned parallel) {
  std::vector<ProbeResult> results(files.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i; (i = next++) < files.size();) results[i] = run_probe(probe, files[i], timeout_s, mem_bytes);
  };
  std::vector<std::thread> threads;
  for (unsigned k = 0; k < std::max(parallel, 1u); ++k) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  return results;
}

} // namespace snell::test
