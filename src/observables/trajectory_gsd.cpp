// Trajectories in GSD, HOOMD-blue's format (schema "hoomd" 1.4), which OVITO,
// freud and gsd.hoomd read: one frame every output.gsd-every seconds and
// always the last one. Units are cm and s. Per frame: the box (centred on the
// origin, as HOOMD's is: a periodic or square box's positions are shifted by
// half a side), positions, orientations as quaternions (w, x, y, z) about z,
// velocities, image counters; in the first frame only (GSD's default for the
// frames after it) the species names as types, each rod's type id, and each
// species' outline as particles/type_shapes, a JSON "Polygon" with its
// rounding radius, so that OVITO draws the real rods. The simulated time is
// log/abrods/time. The file is written under a temporary name and renamed
// when the run ends; an interrupted run leaves none.
#include <gsd/gsd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "keys/catalog.h"
#include "observables/frame_schedule.h"
#include "observables/observer.h"
#include "sim.h"
#include "style.h"
#include "units.h"

namespace abrods {
namespace {

// The outer outline of a rod, counter-clockwise, in cm: its one convex piece,
// or, for a rod of two pieces one behind the other (the stepped rods), the
// outline around both.
std::vector<Vec2d> outline_cm(const RodShape& s) {
  std::vector<Vec2d> out;
  if (s.pieces.size() == 1) {
    out = s.pieces[0];
  } else {
    // Both pieces are boxes symmetric about the axis: walk the lower edge
    // from the rear, up the front, back along the upper edge.
    struct Span {
      double x0, x1, half;
    };
    std::vector<Span> spans;
    for (const auto& p : s.pieces) {
      Span sp{INFINITY, -INFINITY, 0.0};
      for (const Vec2d& v : p) {
        sp.x0 = std::min(sp.x0, v.x);
        sp.x1 = std::max(sp.x1, v.x);
        sp.half = std::max(sp.half, std::fabs(v.y));
      }
      spans.push_back(sp);
    }
    std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.x0 < b.x0; });
    for (const Span& sp : spans) {
      out.push_back({sp.x0, -sp.half});
      out.push_back({sp.x1, -sp.half});
    }
    for (auto it = spans.rbegin(); it != spans.rend(); ++it) {
      out.push_back({it->x1, it->half});
      out.push_back({it->x0, it->half});
    }
  }
  for (Vec2d& v : out) v = {units::to_cm(v.x), units::to_cm(v.y)};
  return out;
}

std::string shape_json(const RodShape& s) {
  std::ostringstream js;
  js.precision(9);
  js << "{\"type\": \"Polygon\", \"rounding_radius\": " << units::to_cm(s.rounding)
     << ", \"vertices\": [";
  const auto v = outline_cm(s);
  for (size_t k = 0; k < v.size(); ++k)
    js << (k ? ", " : "") << "[" << v[k].x << ", " << v[k].y << "]";
  js << "]}";
  return js.str();
}

// Strings as GSD stores them: one row of fixed width per string, zero-padded.
std::vector<int8_t> string_table(const std::vector<std::string>& s, uint32_t* width) {
  size_t w = 1;
  for (const auto& x : s) w = std::max(w, x.size() + 1);
  std::vector<int8_t> t(s.size() * w, 0);
  for (size_t i = 0; i < s.size(); ++i)
    for (size_t k = 0; k < s[i].size(); ++k) t[i * w + k] = int8_t(s[i][k]);
  *width = uint32_t(w);
  return t;
}

class GsdTrajectory : public Observer {
 public:
  explicit GsdTrajectory(const OutputDef& o) : def_(o) {}
  ~GsdTrajectory() override {
    if (open_) gsd_close(&handle_);
    if (!committed_ && !tmp_.empty()) std::remove(tmp_.c_str());
  }
  const char* name() const override { return "gsd-trajectory"; }
  const Trigger& trigger() const override { return schedule_.trigger(); }
  void outputs(const Scene&, std::vector<OutputTarget>& out) const override {
    out.push_back({"output.gsd", def_.gsd, true});
  }

  void start(const Sim& sim) override {
    target_ = output_target(def_.gsd);
    tmp_ = target_ + ".partial-" + std::to_string(getpid());
    const int rc = gsd_create_and_open(&handle_, tmp_.c_str(), "abrods", "hoomd",
                                       gsd_make_version(1, 4), GSD_OPEN_APPEND, 0);
    if (rc != GSD_SUCCESS)
      throw std::runtime_error(def_.gsd + ": cannot write the GSD trajectory " + tmp_ + " (" +
                               (rc == GSD_ERROR_IO ? std::strerror(errno) : "gsd error") + ", " +
                               std::to_string(rc) + ")");
    open_ = true;
    schedule_.start(def_.gsd_every, sim.dt());
    if (schedule_.periodic()) write_frame(sim);
  }
  void observe(const Sim& sim) override { write_frame(sim); }
  void finish(const Sim& sim) override {
    if (!schedule_.wrote_at(sim.steps())) write_frame(sim);
    check(gsd_close(&handle_), "close");
    open_ = false;
    if (std::rename(tmp_.c_str(), target_.c_str()) != 0)
      throw std::runtime_error(def_.gsd + ": cannot rename the finished GSD trajectory into place");
    committed_ = true;
  }

 private:
  void check(int rc, const char* what) const {
    if (rc != GSD_SUCCESS)
      throw std::runtime_error(def_.gsd + ": GSD " + what + " failed (gsd error " +
                               std::to_string(rc) + ")");
  }
  template <class T>
  void chunk(const char* name, gsd_type type, uint64_t n, uint32_t m, const std::vector<T>& data) {
    check(gsd_write_chunk(&handle_, name, type, n, m, 0, data.data()), name);
  }

  void write_frame(const Sim& sim) {
    const Box& box = sim.box();
    const Rods& rods = sim.rods();
    const size_t n = rods.size();
    const double lx = units::to_cm(box.size().x), ly = units::to_cm(box.size().y);
    // HOOMD's box is centred on the origin.
    const Vec2d shift{-units::to_cm(box.center().x), -units::to_cm(box.center().y)};

    chunk("configuration/step", GSD_TYPE_UINT64, 1, 1,
          std::vector<uint64_t>{uint64_t(sim.steps())});
    if (frames_ == 0) {
      chunk("configuration/dimensions", GSD_TYPE_UINT8, 1, 1, std::vector<uint8_t>{2});
      std::vector<std::string> names, shapes;
      for (const auto& s : sim.species()) {
        names.push_back(s.def.name);
        shapes.push_back(shape_json(s.shape));
      }
      uint32_t w = 0;
      const auto nt = string_table(names, &w);
      chunk("particles/types", GSD_TYPE_INT8, names.size(), w, nt);
      const auto st = string_table(shapes, &w);
      chunk("particles/type_shapes", GSD_TYPE_INT8, shapes.size(), w, st);
      std::vector<uint32_t> typeid_(n);
      for (size_t i = 0; i < n; ++i) typeid_[i] = uint32_t(rods.species[i]);
      if (n > 0) chunk("particles/typeid", GSD_TYPE_UINT32, n, 1, typeid_);
    }
    chunk("configuration/box", GSD_TYPE_FLOAT, 6, 1,
          std::vector<float>{float(lx), float(ly), 0.0f, 0.0f, 0.0f, 0.0f});
    chunk("particles/N", GSD_TYPE_UINT32, 1, 1, std::vector<uint32_t>{uint32_t(n)});
    if (n > 0) {
      std::vector<float> pos(3 * n), quat(4 * n), vel(3 * n);
      std::vector<int32_t> image(3 * n, 0);
      for (size_t i = 0; i < n; ++i) {
        const Vec2d p = rods.position[i], v = rods.velocity[i];
        const double a = rods.angle[i];
        pos[3 * i] = float(units::to_cm(p.x) + shift.x);
        pos[3 * i + 1] = float(units::to_cm(p.y) + shift.y);
        quat[4 * i] = float(std::cos(0.5 * a));
        quat[4 * i + 3] = float(std::sin(0.5 * a));
        vel[3 * i] = float(units::to_cm(v.x));
        vel[3 * i + 1] = float(units::to_cm(v.y));
        image[3 * i] = rods.image[i][0];
        image[3 * i + 1] = rods.image[i][1];
      }
      chunk("particles/position", GSD_TYPE_FLOAT, n, 3, pos);
      chunk("particles/orientation", GSD_TYPE_FLOAT, n, 4, quat);
      chunk("particles/velocity", GSD_TYPE_FLOAT, n, 3, vel);
      chunk("particles/image", GSD_TYPE_INT32, n, 3, image);
    }
    chunk("log/abrods/time", GSD_TYPE_DOUBLE, 1, 1, std::vector<double>{sim.time()});
    check(gsd_end_frame(&handle_), "end of frame");
    ++frames_;
    schedule_.wrote(sim.steps());
  }

  OutputDef def_;
  gsd_handle handle_{};
  bool open_ = false, committed_ = false;
  std::string target_, tmp_;  // where it goes (a symlink's target), and its temporary
  FrameSchedule schedule_;
  long frames_ = 0;
};

}  // namespace

KeyGroup gsd_keys() {
  KeyGroup g("Output: GSD trajectory", "observables/trajectory_gsd.cpp");
  g.keys = {
      Key::text("output.gsd", "",
                "GSD trajectory path, HOOMD schema, for OVITO / freud / gsd.hoomd (empty = none)")
          .to(&Scene::output, &OutputDef::gsd),
      frame_interval_key("output.gsd-every", "GSD frame interval", &OutputDef::gsd_every),
  };
  g.check = [](const Scene& sc) {
    check_frame_interval(sc, "output.gsd-every", sc.output.gsd_every);
  };
  return g;
}

std::unique_ptr<Observer> make_gsd_trajectory(const Scene& sc) {
  if (sc.output.gsd.empty()) return nullptr;
  return std::make_unique<GsdTrajectory>(sc.output);
}

ABRODS_STYLE(
    gsd_trajectory,
    Style{Style::Kind::kObserver, "gsd_trajectory", 10, gsd_keys, {}, {}, make_gsd_trajectory})

}  // namespace abrods
