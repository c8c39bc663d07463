#include "evaluation/thread_pool.hpp"

#include "common/errors.hpp"
#include "evaluation/in_process.hpp"

namespace mfal::evaluation {

ThreadPoolEvaluator::ThreadPoolEvaluator(std::vector<std::unique_ptr<campaign::System>> systems)
    : systems_(std::move(systems)) {
  if (systems_.empty()) throw RuntimeError("thread pool: no system to evaluate on");
  for (auto &s : systems_) threads_.emplace_back([this, sys = s.get()] { work(*sys); });
}

ThreadPoolEvaluator::~ThreadPoolEvaluator() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_workers_.notify_all();
  for (auto &t : threads_) t.join();
}

size_t ThreadPoolEvaluator::in_flight() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return in_flight_;
}

void ThreadPoolEvaluator::submit(Task task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (in_flight_ >= systems_.size()) throw RuntimeError("thread pool: submit with every thread busy");
    ++in_flight_;
    queued_.push_back(std::move(task));
  }
  wake_workers_.notify_one();
}

std::optional<Outcome> ThreadPoolEvaluator::wait_for(std::chrono::milliseconds limit) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (in_flight_ == 0) throw RuntimeError("thread pool: wait with nothing in flight");
  if (!wake_caller_.wait_for(lock, limit, [&] { return !done_.empty(); })) return std::nullopt;
  Done d = std::move(done_.front());
  done_.pop_front();
  --in_flight_;
  if (d.error) std::rethrow_exception(d.error);
  return std::move(d.outcome);
}

bool ThreadPoolEvaluator::has_ready() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !done_.empty();
}

void ThreadPoolEvaluator::work(campaign::System &system) {
  for (;;) {
    Task task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_workers_.wait(lock, [&] { return stop_ || !queued_.empty(); });
      if (stop_) return;
      task = std::move(queued_.front());
      queued_.pop_front();
    }
    Done d{{task.ticket, {}, nullptr}, nullptr};
    try {
      d.outcome = run_task(system, task);
    } catch (...) {
      d.error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.push_back(std::move(d));
    }
    wake_caller_.notify_one();
  }
}

}  // namespace mfal::evaluation
