#include "engine/task_pool.h"

#include <algorithm>

namespace abrods {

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
    queue_.push_back({task, int(int64_t(count) * k / ranges), int(int64_t(count) * (k + 1) / ranges)});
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
    if (!run_one(lock, 0)) done_.wait(lock, [&] { return task->pending == 0 || !queue_.empty(); });
  }
  --unfinished_;
}

void TaskPool::work(uint32_t worker) {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    queued_.wait(lock, [&] { return stop_ || !queue_.empty(); });
    if (stop_) return;
    run_one(lock, worker);
  }
}

}  // namespace abrods
