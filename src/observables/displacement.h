// Speeds from unwrapped displacements between two samples: robust to the
// periodic wrap and to the one-step velocity spikes of contact resolution.
#pragma once

#include <cmath>
#include <vector>

#include "checkpoint_io.h"
#include "sim.h"

namespace abrods {

class DisplacementTracker {
 public:
  void remember(const Sim& sim) {
    last_.resize(sim.rods().size());
    for (size_t i = 0; i < last_.size(); ++i) last_[i] = sim.unwrapped_position(int(i));
  }
  // Rod i's mean speed since the last remember() (internal units/s).
  double speed(const Sim& sim, size_t i, double interval) const {
    const Vec2d p = sim.unwrapped_position(int(i));
    return std::hypot(p.x - last_[i].x, p.y - last_[i].y) / interval;
  }
  void save(CheckpointOut& out) const { out.put(last_); }
  void load(CheckpointIn& in) { in.get(last_); }

 private:
  std::vector<Vec2d> last_;
};

}  // namespace abrods
