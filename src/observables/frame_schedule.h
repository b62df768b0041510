// When a frame output (snapshots, GSD, PNG) writes: every `interval` seconds
// from the start, rounded to whole steps, and always at the end of the run;
// an interval of 0 promises the last frame only.
#pragma once

#include <algorithm>
#include <cmath>

namespace abrods {

class FrameSchedule {
 public:
  void start(double interval, double dt) {
    every_ = interval > 0 ? std::max(1L, std::lround(interval / dt)) : 0;
  }
  bool periodic() const { return every_ > 0; }  // frames during the run, not only the last
  bool due(long step) const { return every_ > 0 && step % every_ == 0; }
  bool wrote_at(long step) const { return step == last_; }
  void wrote(long step) { last_ = step; }

 private:
  long every_ = 0;
  long last_ = -1;
};

}  // namespace abrods
