#pragma once
// Not API: the persistent thread pool of NavWorld's decision phase (NavWorldDef::decisionWorkers).
//
// run(job, context) calls job(context) once on every worker, the calling thread
// included, and returns when all calls have returned. The threads sleep on a condition
// variable between runs (an idle world burns no core) and are joined by the destructor.
// The job shares out its own work (NavWorld: an atomic counter over slot chunks); what
// each call computes must not depend on which thread ran it, so that results are the same
// for any worker count.
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "sgrl/result.h"

namespace sgrl::detail {

class DecisionWorkers {
 public:
  using Job = void (*)(void* context);

  /// A pool of `workers` (>= 1) threads counting the caller: workers - 1 are started.
  /// Error if the system refuses a thread (those already started are joined).
  static Result<std::unique_ptr<DecisionWorkers>> start(int workers);
  ~DecisionWorkers();
  DecisionWorkers(const DecisionWorkers&) = delete;
  DecisionWorkers& operator=(const DecisionWorkers&) = delete;

  /// Threads taking part in run(), the caller included.
  int workerCount() const { return static_cast<int>(threads_.size()) + 1; }
  /// job(context) on every worker at once; returns when all have returned.
  void run(Job job, void* context);

 private:
  DecisionWorkers() = default;
  void loop();
  void stopAll();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable finished_;
  std::vector<std::thread> threads_;
  Job job_ = nullptr;
  void* context_ = nullptr;
  std::uint64_t round_ = 0;  ///< bumped by each run(): a thread runs each round once
  int running_ = 0;          ///< threads still in the current round's job
  bool stopping_ = false;
};

}  // namespace sgrl::detail
