#include "srlv/optimization/thread_evaluator.hpp"

#include <algorithm>

namespace srlv::optim {

ThreadPool::ThreadPool(unsigned threads) {
  for (unsigned t = 1; t < std::max(1u, threads); ++t) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::work() {
  long seen = 0;
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stopping_ || round_ != seen; });
    if (stopping_) return;
    seen = round_;
    ++running_;
    while (next_ < n_) {
      const std::size_t i = next_++;
      lock.unlock();
      try {
        (*body_)(i);
      } catch (...) {
        lock.lock();
        if (!failure_) failure_ = std::current_exception();
        continue;
      }
      lock.lock();
    }
    if (--running_ == 0) finished_.notify_all();
  }
}

void ThreadPool::parallel_for(std::size_t n, const std::function<void(std::size_t)>& body) {
  std::unique_lock lock(mutex_);
  body_ = &body;
  n_ = n;
  next_ = 0;
  failure_ = nullptr;
  ++round_;
  ++running_;  // the caller works as well
  wake_.notify_all();
  while (next_ < n_) {
    const std::size_t i = next_++;
    lock.unlock();
    try {
      body(i);
    } catch (...) {
      lock.lock();
      if (!failure_) failure_ = std::current_exception();
      continue;
    }
    lock.lock();
  }
  --running_;
  finished_.wait(lock, [&] { return running_ == 0; });
  body_ = nullptr;
  n_ = 0;
  if (failure_) std::rethrow_exception(failure_);  // a bug, not a physics failure: physics failures are results
}

ThreadEvaluator::ThreadEvaluator(Function function, unsigned threads)
    : function_(std::move(function)), pool_(threads) {}

std::vector<Fitness> ThreadEvaluator::evaluate(std::span<const Vector> batch) {
  std::vector<Fitness> out(batch.size());
  pool_.parallel_for(batch.size(), [&](std::size_t i) { out[i] = function_(batch[i]); });
  return out;
}

}  // namespace srlv::optim
