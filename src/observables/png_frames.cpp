// PNG frames rendered by abrods itself (render/png_render.h): one every
// output.png-every seconds, numbered through the printf pattern in
// output.png (e.g. frames/f%05d.png), and always one of the final state.
//
// Frames are written as they come, each one atomically, so that a movie can
// be assembled while a long run goes on. A run that does not finish (an
// error, an interrupt) keeps the frames it wrote: each is whole, and one may
// have replaced a frame of an earlier run, which removing it would lose.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <vector>

#include "keys/catalog.h"
#include "observables/frame_schedule.h"
#include "observables/observer.h"
#include "render/png_render.h"
#include "sim.h"
#include "style.h"

namespace abrods {
namespace {

class PngFrames : public Observer {
 public:
  explicit PngFrames(const OutputDef& o) : def_(o) {
    style_.width = o.png_size;
    style_.color_by_orientation = o.png_color == PngColor::kOrientation;
  }
  const char* name() const override { return "png-frames"; }
  const Trigger& trigger() const override { return schedule_.trigger(); }
  void outputs(const Scene&, std::vector<OutputTarget>& out) const override {
    out.push_back({"output.png", frame_path(0)});
  }
  std::vector<std::string> interrupted(const Sim&) override { return written_; }

  void start(const Sim& sim) override {
    schedule_.start(def_.png_every, sim.dt());
    if (schedule_.periodic()) write_frame(sim);
  }
  void observe(const Sim& sim) override { write_frame(sim); }
  void finish(const Sim& sim) override {
    if (!schedule_.wrote_at(sim.steps())) write_frame(sim);
  }

 private:
  std::string frame_path(int frame) const {
    std::vector<char> buf(def_.png.size() + 32);
    std::snprintf(buf.data(), buf.size(), def_.png.c_str(), frame);
    return buf.data();
  }
  void write_frame(const Sim& sim) {
    written_.push_back(frame_path(frame_++));
    render_png(sim, style_, written_.back());
    schedule_.wrote(sim.steps());
  }

  OutputDef def_;
  PngStyle style_;
  FrameSchedule schedule_;
  int frame_ = 0;
  std::vector<std::string> written_;
};

}  // namespace

namespace {

// The frame pattern goes to snprintf: allow exactly one %d (with an optional
// zero-padded width) and no other conversion, or none when there is one frame.
bool valid_frame_pattern(const std::string& p, bool many) {
  int conversions = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p[i] != '%') continue;
    size_t j = i + 1;
    while (j < p.size() && std::isdigit(static_cast<unsigned char>(p[j]))) ++j;
    if (j >= p.size() || p[j] != 'd' || j - i > 4) return false;
    ++conversions;
    i = j;
  }
  return conversions == 1 || (conversions == 0 && !many);
}

}  // namespace

KeyGroup png_keys() {
  KeyGroup g("Output: PNG frames", "observables/png_frames.cpp");
  g.keys = {
      Key::text("output.png", "",
                "PNG frames: path with one %d or %05d for the frame number (empty = none)")
          .to(&Scene::output, &OutputDef::png),
      frame_interval_key("output.png-every", "PNG frame interval", &OutputDef::png_every),
      Key::choice("output.png-color", {"species", "orientation"}, "species", "colour rods by")
          .to(&Scene::output, &OutputDef::png_color),
      Key::integer("output.png-size", "px", "800", "PNG width")
          .range(100, 8000)
          .to(&Scene::output, &OutputDef::png_size),
  };
  g.check = [](const Scene& sc) {
    const OutputDef& o = sc.output;
    check_frame_interval(sc, "output.png-every", o.png_every);
    if (!o.png.empty() && !valid_frame_pattern(o.png, o.png_every > 0))
      scene_fail("--output.png = '" + o.png +
                 "' is not a frame pattern: give one %d or %05d (up to 3 digits of width) for "
                 "the frame number, and no other %");
  };
  return g;
}

std::unique_ptr<Observer> make_png_frames(const Scene& sc) {
  if (sc.output.png.empty()) return nullptr;
  return std::make_unique<PngFrames>(sc.output);
}

ABRODS_STYLE(png_frames,
             Style{Style::Kind::kObserver, "png_frames", 11, png_keys, {}, {}, make_png_frames})

}  // namespace abrods
