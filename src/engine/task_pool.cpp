#include "engine/task_pool.h"

#include <algorithm>

namespace abrods {
namespace {
// About 20-50 microseconds of polling before a thread goes to sleep.
constexpr int kSpins = 20000;
}  // namespace

TaskPool::TaskPool(int workers) : workers_(std::max(1, workers)) {
  for (int w = 1; w < workers_; ++w) threads_.emplace_back([this, w] { work(uint32_t(w)); });
}

TaskPool::~TaskPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  queued_.notify_all();
  for (auto& t : threads_) t.join();
}

void* TaskPool::enqueue(Fn* fn, int count, int min_range, void* context) {
  const int ranges = std::max(1, std::min(workers_, count / std::max(1, min_range)));
  std::unique_lock<std::mutex> lock(mutex_);
  if (unfinished_ == 0) tasks_.clear();  // every earlier handle has been finished
  ++unfinished_;
  tasks_.push_back({fn, context, ranges});
  Task* task = &tasks_.back();
  for (int k = 0; k < ranges; ++k)
    queue_.push_back(
        {task, int(int64_t(count) * k / ranges), int(int64_t(count) * (k + 1) / ranges)});
  queued_ranges_.fetch_add(ranges, std::memory_order_release);
  lock.unlock();
  if (ranges == 1)
    queued_.notify_one();
  else
    queued_.notify_all();
  return task;
}

bool TaskPool::run_one(std::unique_lock<std::mutex>& lock, uint32_t worker) {
  if (queue_.empty()) return false;
  const Range r = queue_.front();
  queue_.pop_front();
  queued_ranges_.fetch_sub(1, std::memory_order_relaxed);
  lock.unlock();
  r.task->fn(r.start, r.end, worker, r.task->context);
  lock.lock();
  if (--r.task->pending == 0) done_.notify_all();
  return true;
}

void TaskPool::finish(void* handle) {
  auto* task = static_cast<Task*>(handle);
  std::unique_lock<std::mutex> lock(mutex_);
  while (task->pending > 0) {
    if (run_one(lock, 0)) continue;
    // Nothing left to take: the task's last ranges run elsewhere. Spin, then sleep.
    lock.unlock();
    for (int k = 0; k < kSpins; ++k) {
      if (queued_ranges_.load(std::memory_order_acquire) > 0) break;
      if (k % 64 == 0) {
        std::lock_guard<std::mutex> peek(mutex_);
        if (task->pending == 0) break;
      }
    }
    lock.lock();
    done_.wait(lock, [&] { return task->pending == 0 || !queue_.empty(); });
  }
  --unfinished_;
}

void TaskPool::work(uint32_t worker) {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    if (queue_.empty() && !stop_) {
      lock.unlock();
      for (int k = 0; k < kSpins && queued_ranges_.load(std::memory_order_acquire) == 0; ++k) {
      }
      lock.lock();
      queued_.wait(lock, [&] { return stop_ || !queue_.empty(); });
    }
    if (stop_) return;
    run_one(lock, worker);
  }
}

}  // namespace abrods
