#include "world/decision_workers.h"

#include <memory>
#include <string>
#include <system_error>

namespace sgrl::detail {

Result<std::unique_ptr<DecisionWorkers>> DecisionWorkers::start(int workers) {
  std::unique_ptr<DecisionWorkers> pool(new DecisionWorkers());
  pool->threads_.reserve(static_cast<std::size_t>(workers > 1 ? workers - 1 : 0));
  for (int i = 1; i < workers; ++i) {
    try {
      pool->threads_.emplace_back([p = pool.get()] { p->loop(); });
    } catch (const std::system_error& e) {
      pool->stopAll();
      return Error{"could not start decision worker thread " + std::to_string(i + 1) + " of " +
                   std::to_string(workers) + " (" + e.what() + "); ask for fewer NavWorldDef.decisionWorkers"};
    }
  }
  return pool;
}

DecisionWorkers::~DecisionWorkers() { stopAll(); }

void DecisionWorkers::stopAll() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
  threads_.clear();
}

void DecisionWorkers::run(Job job, void* context) {
  if (threads_.empty()) {
    job(context);
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
    context_ = context;
    running_ = static_cast<int>(threads_.size());
    ++round_;
  }
  wake_.notify_all();
  job(context);
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, [this] { return running_ == 0; });
}

void DecisionWorkers::loop() {
  std::uint64_t done = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stopping_ || round_ != done; });
    if (stopping_) return;
    done = round_;
    const Job job = job_;
    void* const context = context_;
    lock.unlock();
    job(context);
    lock.lock();
    if (--running_ == 0) finished_.notify_one();
  }
}

}  // namespace sgrl::detail
