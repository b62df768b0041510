// PNG frames rendered by abrods itself (render/png_render.h): one every
// output.png-every seconds, numbered through the printf pattern in
// output.png (e.g. frames/f%05d.png), and always one of the final state.
//
// Frames are written as they come, each one atomically, so that a movie can
// be assembled while a long run goes on. A run that does not finish (an
// error, an interrupt) removes the frames it wrote, like its other outputs.
#include <cmath>
#include <cstdio>
#include <vector>

#include "effect.h"
#include "effects/registry.h"
#include "observables/frame_schedule.h"
#include "render/png_render.h"
#include "sim.h"

namespace abrods {
namespace {

class PngFrames : public Effect {
 public:
  explicit PngFrames(const OutputDef& o) : def_(o) {
    style_.width = o.png_size;
    style_.color_by_orientation = o.png_color == "orientation";
  }
  ~PngFrames() override {
    if (!finished_)
      for (const auto& p : written_) std::remove(p.c_str());
  }
  const char* name() const override { return "png-frames"; }
  int stage() const override { return kObserve; }
  bool acts_after_step() const override { return schedule_.periodic(); }

  void rods_created(Sim& sim) override {
    schedule_.start(def_.png_every, sim.dt());
    if (schedule_.periodic()) write_frame(sim);
  }
  void after_step(Sim& sim) override {
    if (schedule_.due(sim.steps())) write_frame(sim);
  }
  void finish(Sim& sim) override {
    if (!schedule_.wrote_at(sim.steps())) write_frame(sim);
    finished_ = true;
  }

 private:
  void write_frame(const Sim& sim) {
    std::vector<char> buf(def_.png.size() + 32);
    std::snprintf(buf.data(), buf.size(), def_.png.c_str(), frame_++);
    written_.emplace_back(buf.data());
    render_png(sim, style_, written_.back());
    schedule_.wrote(sim.steps());
  }

  OutputDef def_;
  PngStyle style_;
  FrameSchedule schedule_;
  int frame_ = 0;
  bool finished_ = false;
  std::vector<std::string> written_;
};

}  // namespace

std::unique_ptr<Effect> make_png_frames(const Scene& sc) {
  if (sc.output.png.empty()) return nullptr;
  return std::make_unique<PngFrames>(sc.output);
}

}  // namespace abrods
