// When an output acts, as HOOMD-blue's triggers say it: every N seconds of
// simulated time (rounded to whole steps, counted from time 0), at a list of
// times (each rounded to its nearest step), at the end of the run, on a
// signal. Every observer, the time series and Sim's own checkpoints hold
// one; the step loop asks it whether a step is due and knows no output by name.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace abrods {

class Trigger {
 public:
  // Every `seconds` (0: never during the run). With at_least_every_step, an
  // interval below one step is one step (the time series samples every step).
  static Trigger every(double seconds, bool at_least_every_step = false) {
    Trigger t;
    t.seconds_ = seconds;
    t.at_least_every_step_ = at_least_every_step;
    return t;
  }
  static Trigger at(std::vector<double> times) {
    Trigger t;
    t.times_ = std::move(times);
    return t;
  }
  static Trigger never() { return Trigger(); }
  Trigger& and_at_end() {
    end_ = true;
    return *this;
  }
  Trigger& and_on_signal() {
    signal_ = true;
    return *this;
  }

  // Resolves the times to steps of dt: before the first due().
  void start(double dt) {
    every_ = seconds_ > 0.0 ? std::max(1L, std::lround(seconds_ / dt)) : 0;
    if (at_least_every_step_) every_ = std::max(1L, every_);
    steps_.clear();
    for (double t : times_) steps_.push_back(std::lround(t / dt));
    std::sort(steps_.begin(), steps_.end());
  }
  bool due(long step) const {
    return (every_ > 0 && step % every_ == 0) ||
           std::binary_search(steps_.begin(), steps_.end(), step);
  }
  // Whether it fires during the run at all (not only at the end).
  bool during_run() const { return every_ > 0 || !steps_.empty(); }
  bool at_end() const { return end_; }
  bool on_signal() const { return signal_; }
  long period() const { return every_; }  // steps; 0 = not periodic

 private:
  double seconds_ = 0.0;
  bool at_least_every_step_ = false;
  std::vector<double> times_;
  std::vector<long> steps_;
  long every_ = 0;
  bool end_ = false, signal_ = false;
};

}  // namespace abrods
