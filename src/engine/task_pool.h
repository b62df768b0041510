// A small worker pool for Box2D v3's task interface (b2WorldDef::enqueueTask
// and finishTask). Box2D splits its work into ranges and, in its solver,
// starts one task per worker that wait for each other: so every task handed
// out here must be able to run at once. The pool has workers - 1 threads of
// its own; the thread that calls finish() runs queued ranges too, as worker
// 0, so `workers` ranges always run concurrently. Idle threads spin a little
// before they sleep: Box2D hands out many short tasks per step, and waking a
// sleeping thread costs more than most of them. Results do not depend on
// which thread ran a range: Box2D's step is deterministic for any count.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

namespace abrods {

class TaskPool {
 public:
  using Fn = void(int start, int end, uint32_t worker, void* context);
  explicit TaskPool(int workers);
  ~TaskPool();
  TaskPool(const TaskPool&) = delete;
  TaskPool& operator=(const TaskPool&) = delete;

  int workers() const { return workers_; }
  // Splits [0, count) into at most `workers` ranges of at least min_range
  // items and queues them; returns a handle for finish().
  void* enqueue(Fn* fn, int count, int min_range, void* context);
  // Waits for every range of the task, running queued ranges meanwhile.
  void finish(void* handle);

 private:
  struct Task {
    Fn* fn = nullptr;
    void* context = nullptr;
    int pending = 0;  // ranges not yet finished
  };
  struct Range {
    Task* task;
    int start, end;
  };
  void work(uint32_t worker);
  bool run_one(std::unique_lock<std::mutex>& lock, uint32_t worker);

  int workers_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable queued_, done_;
  std::deque<Range> queue_;
  std::deque<Task> tasks_;  // stable addresses; cleared once every handle is finished
  int unfinished_ = 0;      // handles given out and not yet finished
  bool stop_ = false;
  std::atomic<int> queued_ranges_{0};  // read without the lock while spinning
};

}  // namespace abrods
