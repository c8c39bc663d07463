#include "campaign/evaluation_pool.hpp"

#include "common/errors.hpp"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

namespace mfal::campaign {
namespace {

// One worker: the evaluation runs inside wait_any, as the sequential loop did.
class InlinePool final : public EvaluationPool {
 public:
  explicit InlinePool(std::unique_ptr<System> system) : system_(std::move(system)) {}
  size_t free_slots() const override { return queued_.empty() ? 1 : 0; }
  void submit(const Request &request) override { queued_.push_back(request); }
  std::pair<Request, EvalResult> wait_any() override {
    if (queued_.empty()) throw RuntimeError("evaluation pool: nothing in flight");
    Request r = std::move(queued_.front());
    queued_.pop_front();
    EvalResult result = system_->evaluate(r.x, r.level, r.seed);
    return {std::move(r), std::move(result)};
  }

 private:
  std::unique_ptr<System> system_;
  std::deque<Request> queued_;
};

class ThreadPool final : public EvaluationPool {
 public:
  explicit ThreadPool(std::vector<std::unique_ptr<System>> systems) : systems_(std::move(systems)) {
    for (auto &s : systems_) threads_.emplace_back([this, sys = s.get()] { work(*sys); });
  }
  ~ThreadPool() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_workers_.notify_all();
    for (auto &t : threads_) t.join();
  }
  size_t free_slots() const override {
    std::lock_guard<std::mutex> lock(mutex_);
    return systems_.size() - in_flight_;
  }
  void submit(const Request &request) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (in_flight_ >= systems_.size()) throw RuntimeError("evaluation pool: no free worker");
      ++in_flight_;
      queued_.push_back(request);
    }
    wake_workers_.notify_one();
  }
  std::pair<Request, EvalResult> wait_any() override {
    std::unique_lock<std::mutex> lock(mutex_);
    if (in_flight_ == 0) throw RuntimeError("evaluation pool: nothing in flight");
    wake_driver_.wait(lock, [&] { return !done_.empty(); });
    Done d = std::move(done_.front());
    done_.pop_front();
    --in_flight_;
    if (d.failure) std::rethrow_exception(d.failure);
    return {std::move(d.request), std::move(d.result)};
  }

 private:
  struct Done {
    Request request;
    EvalResult result;
    std::exception_ptr failure;
  };

  void work(System &system) {
    for (;;) {
      Request r;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_workers_.wait(lock, [&] { return stop_ || !queued_.empty(); });
        if (stop_) return;
        r = std::move(queued_.front());
        queued_.pop_front();
      }
      Done d{r, {}, nullptr};
      try {
        d.result = system.evaluate(r.x, r.level, r.seed);
      } catch (...) {
        d.failure = std::current_exception();
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        done_.push_back(std::move(d));
      }
      wake_driver_.notify_one();
    }
  }

  std::vector<std::unique_ptr<System>> systems_;
  std::vector<std::thread> threads_;
  mutable std::mutex mutex_;
  std::condition_variable wake_workers_, wake_driver_;
  std::deque<Request> queued_;
  std::deque<Done> done_;
  size_t in_flight_ = 0;
  bool stop_ = false;
};

}  // namespace

std::unique_ptr<EvaluationPool> make_thread_pool(size_t workers,
                                                 const std::function<std::unique_ptr<System>()> &make_system) {
  if (workers <= 1) return std::make_unique<InlinePool>(make_system());
  std::vector<std::unique_ptr<System>> systems;
  for (size_t i = 0; i < workers; ++i) systems.push_back(make_system());
  return std::make_unique<ThreadPool>(std::move(systems));
}

}  // namespace mfal::campaign
