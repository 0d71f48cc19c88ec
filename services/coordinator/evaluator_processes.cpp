#include "evaluator_processes.hpp"

#include <spdlog/spdlog.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>
#include <thread>

#include "bus.hpp"

namespace srlv::coordinator {

using Clock = std::chrono::steady_clock;

EvaluatorProcesses::EvaluatorProcesses(const std::string& executable, int count, int domain,
                                       const std::vector<std::string>& campaigns,
                                       const std::vector<std::string>& extra) {
  const pid_t parent = getpid();
  const std::string d = std::to_string(domain);
  // The command line, made before fork (the child only execs).
  std::vector<std::string> words{executable};
  for (const auto& c : campaigns) words.insert(words.end(), {"--campaign", c});
  words.insert(words.end(), {"--domain", d, "--threads", "1"});
  if (!wire::security_dir().empty())
    words.insert(words.end(), {"--security", wire::security_dir()});  // with the evaluator's identity
  words.insert(words.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  // SIGTERM/SIGINT blocked across fork: the child resets the parent's handlers to the default, then
  // unblocks, so a signal sent before its exec still ends it.
  sigset_t block, previous;
  sigemptyset(&block);
  sigaddset(&block, SIGTERM);
  sigaddset(&block, SIGINT);
  pthread_sigmask(SIG_BLOCK, &block, &previous);
  for (int k = 0; k < count; ++k) {
    const pid_t pid = fork();
    if (pid < 0) {
      pthread_sigmask(SIG_SETMASK, &previous, nullptr);
      stop();
      throw std::runtime_error("cannot start an evaluator process");
    }
    if (pid == 0) {
      signal(SIGTERM, SIG_DFL);
      signal(SIGINT, SIG_DFL);
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) _exit(1);  // the parent died before the prctl
      pthread_sigmask(SIG_SETMASK, &previous, nullptr);
      dup2(STDERR_FILENO, STDOUT_FILENO);  // the evaluator's log on stderr: stdout is the command's (its --json)
      execv(executable.c_str(), argv.data());
      _exit(127);
    }
    pids_.push_back(pid);
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
}

void EvaluatorProcesses::stop(std::chrono::milliseconds grace) {
  for (pid_t pid : pids_) kill(pid, SIGTERM);
  const auto until = Clock::now() + grace;
  std::vector<pid_t> left = pids_;
  while (!left.empty()) {
    std::erase_if(left, [](pid_t pid) { return waitpid(pid, nullptr, WNOHANG) != 0; });  // reaped, or not ours
    if (left.empty()) break;
    if (Clock::now() >= until) {
      for (pid_t pid : left) {
        spdlog::warn("evaluator process {} did not stop within {} ms: killed", pid, grace.count());
        kill(pid, SIGKILL);  // also ends a stopped (SIGSTOP) process
      }
      for (pid_t pid : left) waitpid(pid, nullptr, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  pids_.clear();
}

EvaluatorProcesses::~EvaluatorProcesses() { stop(); }

}  // namespace srlv::coordinator
