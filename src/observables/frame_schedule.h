// When a frame output (snapshots, GSD, PNG) writes: every `interval` seconds
// from the start, rounded to whole steps, and always at the end of the run;
// an interval of 0 promises the last frame only.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "keys/key.h"
#include "scene.h"
#include "trigger.h"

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

// A frame output's trigger (every `interval` s, and at the end) and the
// step it last wrote, so that the last frame is not written twice.
class FrameSchedule {
 public:
  void start(double interval, double dt) {
    trigger_ = Trigger::every(interval).and_at_end();
    trigger_.start(dt);
  }
  const Trigger& trigger() const { return trigger_; }
  bool periodic() const { return trigger_.during_run(); }  // frames during the run too
  bool wrote_at(long step) const { return step == last_; }
  void wrote(long step) { last_ = step; }

 private:
  Trigger trigger_;
  long last_ = -1;
};

}  // namespace abrods
