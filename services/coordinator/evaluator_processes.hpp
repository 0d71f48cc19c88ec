#pragma once
// Evaluator processes started for a local campaign and stopped with it: SIGTERM, at most `grace`
// to exit, then SIGKILL (a stopped or hung child never blocks the coordinator); each dies with this
// process too (PR_SET_PDEATHSIG), so none is left behind, even after kill -9. SIGTERM and SIGINT
// are blocked across fork, so one that reaches a child before its exec is not lost.

#include <chrono>
#include <string>
#include <sys/types.h>
#include <vector>

namespace srlv::coordinator {

class EvaluatorProcesses {
 public:
  EvaluatorProcesses(const std::string& executable, int count, int domain, const std::string& campaign)
      : EvaluatorProcesses(executable, count, domain, std::vector<std::string>{campaign}) {}
  // Each serving every campaign of the list (a study's pool: one partition each), with `extra`
  // arguments after the standard ones (the throughput benchmark's --null).
  EvaluatorProcesses(const std::string& executable, int count, int domain, const std::vector<std::string>& campaigns,
                     const std::vector<std::string>& extra = {});
  ~EvaluatorProcesses();
  const std::vector<pid_t>& pids() const { return pids_; }
  void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(3000));  // idempotent

 private:
  std::vector<pid_t> pids_;
};

}  // namespace srlv::coordinator
