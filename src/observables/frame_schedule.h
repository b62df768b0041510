// When a frame output (snapshots, GSD, PNG) writes: every `interval` seconds
// from the start, rounded to whole steps, and always at the end of the run;
// an interval of 0 promises the last frame only.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "keys/key.h"
#include "scene.h"

namespace abrods {

// The key of a frame interval (0 = the last frame only), and its check that
// a nonzero interval is at least one step.
inline Key frame_interval_key(const char* name, const char* what, double OutputDef::*field) {
  return Key::number(name, "s", "0", what)
      .range(0, 1e6)
      .note("0 = last frame only; else >= dt")
      .to(&Scene::output, field);
}
inline void check_frame_interval(const Scene& sc, const char* name, double interval) {
  if (interval != 0.0 && interval < sc.dt)
    scene_fail(std::string("--") + name + " = " + number_text(interval) +
               " is out of range: 0 (last frame only), or dt (" + number_text(sc.dt) +
               " s) to 1e6 s");
}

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
