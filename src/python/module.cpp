// The Python module `abrods`: the same simulator as the command line, not a
// second one. A Scene is read through the same key tables (a key's flag name
// with dots and dashes as underscores: trap_theta, contact_rod_trap_friction,
// B_tau for species B's tau) and refuses bad values with the command line's
// message as a ValueError; a Simulation is a Sim; the state comes back as
// numpy arrays in cm, s and radians. docs/python.md shows the API.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>

#include "keys/catalog.h"
#include "observables/contact_overlap.h"
#include "scene.h"
#include "sim.h"
#include "trap.h"
#include "units.h"

namespace py = pybind11;
using namespace abrods;

namespace {

std::string mangled(const std::string& key) {
  std::string out = key;
  for (char& c : out)
    if (c == '.' || c == '-') c = '_';
  return out;
}

// Python keyword -> key name, for every key of the tables.
const std::map<std::string, std::string>& keyword_names(bool species) {
  static const auto make = [](const std::vector<KeyGroup>& groups) {
    std::map<std::string, std::string> m;
    for (const auto& g : groups)
      for (const auto& k : g.keys) m[mangled(k.name())] = k.name();
    return m;
  };
  static const auto scene = make(scene_key_groups());
  static const auto each_species = make(species_key_groups());
  return species ? each_species : scene;
}

std::string key_of_keyword(const std::string& kw) {
  for (bool species : {false, true}) {
    const auto& m = keyword_names(species);
    if (const auto it = m.find(kw); it != m.end()) return it->second;
  }
  // NAME_key: a key of species NAME (build_scene checks that NAME is one).
  for (size_t cut = kw.find('_'); cut != std::string::npos; cut = kw.find('_', cut + 1)) {
    const auto& m = keyword_names(true);
    if (const auto it = m.find(kw.substr(cut + 1)); it != m.end())
      return kw.substr(0, cut) + "." + it->second;
  }
  throw SceneError("abrods.Scene: unknown key '" + kw +
                   "' (abrods.keys() lists them; a species key is NAME_key)");
}

std::string value_text(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v);
  if (py::isinstance<py::float_>(v)) {
    const double x = v.cast<double>();
    return std::isinf(x) && x > 0 ? "inf" : number_text(x);
  }
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {  // species=["A", "B"]
    std::string out;
    for (const auto& x : v) out += (out.empty() ? "" : ",") + value_text(x);
    return out;
  }
  return py::str(v);
}

struct PyScene {
  Scene scene;
  std::vector<KeySetting> settings;
  std::string path;
};

// SceneError carries the command line's message; Python sees a ValueError.
template <class F>
auto refusing(F f) {
  try {
    return f();
  } catch (const SceneError& e) {
    throw py::value_error(e.what());
  }
}

// The keywords as settings. A script reports for itself: the end-of-run
// lines only if asked for (output_report=True).
std::vector<KeySetting> settings_of(const py::kwargs& keys) {
  std::vector<KeySetting> settings{{"output.report", "false"}};
  for (const auto& [k, v] : keys) settings.push_back({key_of_keyword(py::str(k)), value_text(v)});
  return settings;
}

PyScene make_scene(const std::optional<std::string>& path, const py::kwargs& keys) {
  return refusing([&] {
    PyScene s;
    s.settings = settings_of(keys);
    if (path) {
      s.path = *path;
      s.scene = build_scene(read_scene_file(*path), *path, s.settings);
    } else {
      s.scene = build_scene(kDefaultSceneIni, "", s.settings);
    }
    return s;
  });
}

// A Python function called on a trigger of simulated time: after every step
// whose number is a multiple of `every` steps, as the outputs' intervals fire
// (Recorder::due); one with the time series' interval sees the state each
// sample reads.
struct PyCallback {
  py::object fn;
  py::object at_end;  // called by finish(), or None
  long every = 1;     // steps
  double dt = 0.0;
  bool attached = true;
};

// A flag set for a scope (PySimulation's running_ and stepping_).
class ScopedFlag {
 public:
  explicit ScopedFlag(bool& flag) : flag_(flag) { flag_ = true; }
  ~ScopedFlag() { flag_ = false; }
  ScopedFlag(const ScopedFlag&) = delete;
  ScopedFlag& operator=(const ScopedFlag&) = delete;

 private:
  bool& flag_;
};

class PySimulation {
 public:
  explicit PySimulation(const PyScene& s) : scene_(s.scene) {
    refusing([&] {
      sim_ = std::make_unique<Sim>(scene_);
      return 0;
    });
  }

  // Steps for `seconds` with the GIL released, in chunks that end at the
  // callbacks' trigger steps, where it takes the GIL and calls them. Ctrl-C
  // stops it between steps. A callback's exception leaves the run at the
  // step it was raised after.
  void run(const py::object& self, double seconds) {
    check_idle();
    if (finished_)
      throw py::value_error("run: the simulation is finished (finish() wrote its outputs)");
    if (running_)
      throw py::value_error(
          "run: called during run() (from a callback, or another thread); a callback returns "
          "and the run goes on");
    // The command line's checks on --duration: finite, >= 0, at most 1e9 steps;
    // rounded to whole steps with a warning, as the command line notes it.
    std::string note;
    const long n = refusing([&] { return steps_in("run: seconds", seconds, sim_->dt(), note); });
    if (!note.empty() && PyErr_WarnEx(PyExc_UserWarning, note.c_str(), 1) != 0)
      throw py::error_already_set();
    const ScopedFlag running(running_);
    const long end = sim_->steps() + n;
    while (sim_->steps() < end) {
      const long now = sim_->steps();
      long stop = std::min(end, now + 64);  // Ctrl-C is looked for at least every 64 steps
      for (const auto& c : callbacks_) stop = std::min(stop, (now / c->every + 1) * c->every);
      {
        const ScopedFlag stepping(stepping_);  // cleared after the GIL is taken back
        py::gil_scoped_release free;
        while (sim_->steps() < stop) sim_->step();
      }
      call_due(self);
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
  }

  void finish(const py::object& self) {
    check_idle();
    if (running_)
      throw py::value_error(
          "finish: called during run() (from a callback, or another thread); call it after "
          "run()");
    if (finished_) return;
    sim_->finish();
    finished_ = true;
    const auto hooks = callbacks_;
    for (const auto& c : hooks)
      if (c->attached && !c->at_end.is_none()) c->at_end(self);
  }

  std::shared_ptr<PyCallback> add_callback(const py::object& fn, double every,
                                           const py::object& at_end) {
    if (!PyCallable_Check(fn.ptr()))
      throw py::type_error("add_callback: fn must be callable, as fn(sim)");
    if (!at_end.is_none() && !PyCallable_Check(at_end.ptr()))
      throw py::type_error("add_callback: at_end must be None or callable, as at_end(sim)");
    if (finished_)
      throw py::value_error("add_callback: the simulation is finished (finish() was called)");
    const double dt = sim_->dt();
    // The outputs' intervals' range (output.sample-every): at least one step.
    if (!(every >= dt && every <= 1e6))
      throw py::value_error("add_callback: every = " + number_text(every) +
                            " s is out of range: dt (" + number_text(dt) + " s) to 1e6 s");
    std::string note;
    const long steps = refusing([&] { return steps_in("add_callback: every", every, dt, note); });
    if (!note.empty()) {
      const std::string text = "add_callback: every = " + number_text(every) + " s is " +
                               number_text(every / dt) + " steps of dt " + number_text(dt) +
                               " s: calling every " + std::to_string(steps) + " steps, " +
                               number_text(double(steps) * dt) + " s";
      if (PyErr_WarnEx(PyExc_UserWarning, text.c_str(), 1) != 0) throw py::error_already_set();
    }
    auto c = std::make_shared<PyCallback>(PyCallback{fn, at_end, steps, dt});
    callbacks_.push_back(c);
    return c;
  }

  void remove_callback(const std::shared_ptr<PyCallback>& c) {
    const auto it = std::find(callbacks_.begin(), callbacks_.end(), c);
    if (it == callbacks_.end())
      throw py::value_error("remove_callback: that callback is not attached to this simulation");
    c->attached = false;
    callbacks_.erase(it);
  }

  const std::vector<std::shared_ptr<PyCallback>>& callbacks() const { return callbacks_; }

  // Every binding but run() reaches the Sim through these.
  Sim& sim() {
    check_idle();
    return *sim_;
  }
  const Sim& sim() const {
    check_idle();
    return *sim_;
  }
  const Scene& scene() const { return scene_; }

 private:
  // While run() steps with the GIL released, another Python thread may hold
  // the GIL but not touch the Sim (its engine and time series are changing).
  void check_idle() const {
    if (stepping_)
      throw py::value_error(
          "abrods.Simulation: run() is stepping it in another thread; read or change it from "
          "a callback, or after run() returns");
  }

  // In the order they were added; a callback may add or remove callbacks (one
  // added is first due at a later step).
  void call_due(const py::object& self) {
    const long now = sim_->steps();
    const auto due = callbacks_;
    for (const auto& c : due)
      if (c->attached && now % c->every == 0) c->fn(self);
  }

  Scene scene_;
  std::unique_ptr<Sim> sim_;
  std::vector<std::shared_ptr<PyCallback>> callbacks_;
  bool finished_ = false;
  bool running_ = false;   // in run(), stepping or in a callback
  bool stepping_ = false;  // in run(), stepping with the GIL released
};

// An N x 2 array in cm of a per-rod vector quantity.
template <class F>
py::array_t<double> rows2(const Sim& sim, F value) {
  const size_t n = sim.rods().size();
  py::array_t<double> a({n, size_t(2)});
  auto m = a.mutable_unchecked<2>();
  for (size_t i = 0; i < n; ++i) {
    const Vec2d v = value(i);
    m(i, 0) = units::to_cm(v.x);
    m(i, 1) = units::to_cm(v.y);
  }
  return a;
}

// A read-only view of a vector the simulation owns, kept alive by `owner`.
template <class T>
py::array_t<T> view(const std::vector<T>& v, py::handle owner) {
  py::array_t<T> a({py::ssize_t(v.size())}, {py::ssize_t(sizeof(T))}, v.data(), owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::array_t<double> column(const PySimulation& s, int c) {
  const auto& rows = s.sim().recorder().rows();
  py::array_t<double> a(py::ssize_t(rows.size()));
  auto m = a.mutable_unchecked<1>();
  for (size_t k = 0; k < rows.size(); ++k) m(k) = rows[k][size_t(c)];
  return a;
}

std::string base_name(const std::string& column) { return column.substr(0, column.find('[')); }

py::list key_list() {
  py::list out;
  auto add = [&](const std::vector<KeyGroup>& groups, const char* scope) {
    for (const auto& g : groups)
      for (const auto& k : g.keys) {
        py::dict d;
        d["keyword"] = mangled(k.name());
        d["name"] = k.name();
        d["scope"] = scope;
        d["group"] = g.title;
        d["unit"] = k.unit();
        d["default"] =
            k.default_text().empty() ? py::object(py::none()) : py::str(k.default_text());
        d["range"] = k.range_text();
        d["help"] = k.help();
        out.append(d);
      }
  };
  add(scene_key_groups(), "scene");
  add(species_key_groups(), "species");
  return out;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "abrods: self-propelled polar rods and V-shaped traps (cm, s, radians). "
      "docs/python.md shows the API.";
  m.def("keys", &key_list, "Every key: keyword, flag name, unit, default, range, help.");
  python::bind_trap(m);

  py::class_<PyCallback, std::shared_ptr<PyCallback>>(
      m, "Callback", "A function that Simulation.add_callback() attached to a simulation.")
      .def_property_readonly(
          "fn", [](const PyCallback& c) { return c.fn; }, "The function called as fn(sim).")
      .def_property_readonly(
          "at_end", [](const PyCallback& c) { return c.at_end; },
          "The function finish() calls as at_end(sim), or None.")
      .def_property_readonly(
          "every", [](const PyCallback& c) { return double(c.every) * c.dt; },
          "Its interval of simulated time (s), a whole number of steps.")
      .def_property_readonly(
          "every_steps", [](const PyCallback& c) { return c.every; },
          "Its interval in steps: it is called after the steps that are multiples of it.")
      .def_property_readonly(
          "attached", [](const PyCallback& c) { return c.attached; },
          "Whether it is still called (False after remove_callback()).")
      .def("__repr__", [](const PyCallback& c) {
        return "abrods.Callback(" + std::string(py::repr(c.fn)) +
               ", every=" + number_text(double(c.every) * c.dt) + (c.attached ? "" : ", removed") +
               ")";
      });

  py::class_<PyScene>(m, "Scene",
                      "A run's keys: a scene file and keywords over it, checked as the command "
                      "line checks them.")
      .def(py::init(&make_scene), py::arg("path") = py::none(),
           "A scene from an INI file (None = the built-in default, models/periodic-19.3l.ini) "
           "and keyword keys over it, checked as the command line checks them (ValueError).")
      .def_property_readonly(
          "rods_per_species",
          [](const PyScene& s) {
            py::dict d;
            for (const auto& sp : s.scene.species)
              d[py::str(sp.name)] = sp.count ? py::cast(*sp.count) : py::none();
            return d;
          },
          "Each species' rod count as given; None where it is set by the "
          "fill (phi_r/F), which only the placed Simulation knows.")
      .def_property_readonly(
          "species",
          [](const PyScene& s) {
            std::vector<std::string> names;
            for (const auto& sp : s.scene.species) names.push_back(sp.name);
            return names;
          },
          "The species' names, in the order of the species key.")
      .def_property_readonly(
          "ini", [](const PyScene& s) { return scene_ini(s.scene); },
          "The resolved scene as an INI text (every key, defaults included), as "
          "abrods --print-scene writes it.")
      .def_property_readonly(
          "dt", [](const PyScene& s) { return s.scene.dt; }, "The time step (s).")
      .def_property_readonly(
          "duration", [](const PyScene& s) { return s.scene.duration; },
          "The run's length (s), as the command line would run it.")
      .def_property_readonly(
          "seed", [](const PyScene& s) { return s.scene.seed; },
          "The seed that keys every random draw (with the step and the rod's id).")
      .def("__repr__", [](const PyScene& s) {
        std::ostringstream os;
        os << "abrods.Scene(" << (s.path.empty() ? "None" : "'" + s.path + "'");
        for (size_t k = 1; k < s.settings.size(); ++k)
          os << ", " << mangled(s.settings[k].key) << "='" << s.settings[k].value << "'";
        return os.str() + ")";
      });

  py::class_<PySimulation>(m, "Simulation",
                           "A scene's rods and trap, placed and stepped by the command line's "
                           "simulator; Python callbacks on triggers of simulated time.")
      .def(py::init<const PyScene&>(), py::arg("scene"),
           "Place the scene's rods and trap; the run starts at time 0.")
      .def(
          "run",
          [](const py::object& self, double seconds) {
            self.cast<PySimulation&>().run(self, seconds);
          },
          py::arg("seconds"),
          "Advance by `seconds`, rounded to whole steps of dt (a UserWarning when that "
          "changes it; ValueError for a time that is not finite and >= 0, for more than 1e9 "
          "steps, after finish(), and from a callback); releases the GIL while stepping and "
          "takes it to call the callbacks that are due; an exception a callback raises leaves "
          "run() at once, the simulation at the step it was called after; Ctrl-C stops "
          "between steps with KeyboardInterrupt.")
      .def(
          "finish", [](const py::object& self) { self.cast<PySimulation&>().finish(self); },
          "Write and commit the scene's outputs (time series, summary, XYZ, GSD, PNG, "
          "checkpoint) as the command line does at the end of a run, then call each "
          "callback's at_end(sim), in the order they were added; a second call does nothing.")
      .def(
          "add_callback",
          [](PySimulation& s, const py::object& fn, double every, const py::object& at_end) {
            return s.add_callback(fn, every, at_end);
          },
          py::arg("fn"), py::kw_only(), py::arg("every"), py::arg("at_end") = py::none(),
          "Call fn(sim) during run() after each step whose number is a multiple of `every` "
          "(seconds, rounded to whole steps as the outputs' intervals are: a UserWarning when "
          "that changes it; ValueError outside dt to 1e6 s), counted from time 0: at every, "
          "2 every, ..., not at 0. Callbacks due at one step are called in the order they were "
          "added. at_end(sim), if given, is called by finish(). Returns the Callback, which "
          "remove_callback() takes.")
      .def("remove_callback", &PySimulation::remove_callback, py::arg("callback"),
           "Stop calling a Callback that add_callback() returned (ValueError if it is not "
           "attached to this simulation).")
      .def_property_readonly("callbacks", &PySimulation::callbacks,
                             "The attached callbacks, in the order they are called.")
      .def(
          "checkpoint",
          [](PySimulation& s, const std::string& path) {
            refusing([&] {
              s.sim().checkpoint(path);
              return 0;
            });
          },
          py::arg("path"), "Write a checkpoint now; abrods.resume(path) continues from it exactly.")
      .def(
          "__enter__", [](PySimulation& s) -> PySimulation& { return s; },
          "The simulation itself: `with Simulation(scene) as sim:` finishes it on leaving.")
      .def(
          "__exit__",
          [](const py::object& self, py::handle type, py::handle, py::handle) {
            if (type.is_none()) self.cast<PySimulation&>().finish(self);
          },
          "Finish (write the outputs) unless an exception is leaving the block: no half run "
          "is written as if complete.")
      .def_property_readonly(
          "time", [](const PySimulation& s) { return s.sim().time(); },
          "Simulated time so far (s).")
      .def_property_readonly(
          "step_count", [](const PySimulation& s) { return s.sim().steps(); },
          "Steps taken so far.")
      .def_property_readonly(
          "dt", [](const PySimulation& s) { return s.sim().dt(); }, "The time step (s).")
      .def_property_readonly(
          "rod_count", [](const PySimulation& s) { return s.sim().rods().size(); },
          "Number of rods placed (all species).")
      .def_property(
          "positions",
          [](const PySimulation& s) {
            return rows2(s.sim(), [&](size_t i) { return s.sim().rods().position[i]; });
          },
          [](PySimulation& s, py::array_t<double, py::array::c_style | py::array::forcecast> a) {
            refusing([&] {
              const auto& rods = s.sim().rods();
              if (a.ndim() != 2 || a.shape(1) != 2 || size_t(a.shape(0)) != rods.size())
                throw SceneError("positions: give an array of shape (" +
                                 std::to_string(rods.size()) + ", 2) in cm");
              std::vector<Vec2d> p(rods.size());
              for (size_t i = 0; i < p.size(); ++i)
                p[i] = {units::to_internal(a.at(i, 0)), units::to_internal(a.at(i, 1))};
              s.sim().set_poses(p, rods.angle);
              return 0;
            });
          },
          "Centres of mass (N x 2, cm), in the box; settable between runs.")
      .def_property_readonly(
          "unwrapped_positions",
          [](const PySimulation& s) {
            return rows2(s.sim(), [&](size_t i) { return s.sim().unwrapped_position(int(i)); });
          },
          "Centres of mass with the periodic wraps undone (N x 2, cm).")
      .def_property(
          "angles",
          [](const py::object& self) {
            return view(self.cast<const PySimulation&>().sim().rods().angle, self);
          },
          [](PySimulation& s, py::array_t<double, py::array::c_style | py::array::forcecast> a) {
            refusing([&] {
              const auto& rods = s.sim().rods();
              if (a.ndim() != 1 || size_t(a.shape(0)) != rods.size())
                throw SceneError("angles: give an array of " + std::to_string(rods.size()) +
                                 " angles in radians");
              s.sim().set_poses(rods.position, std::vector<double>(a.data(), a.data() + a.size()));
              return 0;
            });
          },
          "Orientations (N, radians, continuous: turns add up; 0 = pointed end to +x). A "
          "read-only view, no copy; settable between runs.")
      .def_property_readonly(
          "velocities",
          [](const PySimulation& s) {
            return rows2(s.sim(), [&](size_t i) { return s.sim().rods().velocity[i]; });
          },
          "Velocities after the last step (N x 2, cm/s).")
      .def_property_readonly(
          "species",
          [](const py::object& self) {
            return view(self.cast<const PySimulation&>().sim().rods().species, self);
          },
          "Each rod's species index (N, into species_names); a read-only view.")
      .def_property_readonly(
          "species_names",
          [](const PySimulation& s) {
            std::vector<std::string> n;
            for (const auto& sp : s.sim().species()) n.push_back(sp.def.name);
            return n;
          },
          "The species' names; species[i] indexes into this list.")
      .def_property_readonly(
          "rod_areas",
          [](const PySimulation& s) {
            std::vector<double> a;
            for (const auto& sp : s.sim().species()) a.push_back(units::area_to_cm2(sp.shape.area));
            return a;
          },
          "Area of one rod of each species (cm^2).")
      .def_property_readonly(
          "rod_outlines",
          [](const PySimulation& s) {
            py::list per_species;
            for (const auto& sp : s.sim().species()) {
              py::list pieces;
              for (const auto& piece : sp.shape.pieces) {
                py::array_t<double> a({py::ssize_t(piece.size()), py::ssize_t(2)});
                auto v = a.mutable_unchecked<2>();
                for (size_t k = 0; k < piece.size(); ++k) {
                  v(py::ssize_t(k), 0) = units::to_cm(piece[k].x);
                  v(py::ssize_t(k), 1) = units::to_cm(piece[k].y);
                }
                pieces.append(a);
              }
              per_species.append(py::make_tuple(pieces, units::to_cm(sp.shape.rounding)));
            }
            return per_species;
          },
          "Each species' outline in the rod's frame (cm, centroid at the origin, pointed end "
          "toward +x): (pieces, rounding), the pieces convex K x 2 polygons, counter-clockwise, "
          "each widened by `rounding` (0 but for the rounded shape).")
      .def_property_readonly(
          "trap", [](const PySimulation& s) { return python::trap_of(s.sim()); },
          "The trap (an abrods.Trap: apex, axis, half angle, arm, A_t, rest speed, tips, "
          "contains(xy), distance_outside(xy)); None when the scene has none (trap.enabled "
          "false).")
      .def_property_readonly(
          "columns", [](const PySimulation& s) { return s.sim().recorder().columns(); },
          "The time series' columns, with units: time[s], eta[1], ...")
      .def_property_readonly(
          "timeseries",
          [](const PySimulation& s) {
            py::dict d;
            const auto& cols = s.sim().recorder().columns();
            for (size_t c = 0; c < cols.size(); ++c)
              d[py::str(base_name(cols[c]))] = column(s, int(c));
            return d;
          },
          "Every time-series column by name (without its unit) as an array over the samples.")
      .def_property_readonly(
          "overlap",
          [](const PySimulation& s) {
            const OverlapStats o = measure_overlaps(s.sim());
            py::dict d;
            d["touching"] = o.depths.size();
            d["p90_mm"] = 10.0 * units::to_cm(o.quantile(0.9));
            d["max_mm"] = 10.0 * units::to_cm(o.quantile(1.0));
            d["seam_touching"] = o.seam_depths.size();
            d["seam_p90_mm"] = 10.0 * units::to_cm(o.seam_quantile(0.9));
            d["seam_max_mm"] = 10.0 * units::to_cm(o.seam_quantile(1.0));
            return d;
          },
          "Contact overlap at the exact current poses: all touching points, and those of pairs "
          "that meet across a periodic seam (seam_*).")
      .def(
          "__getattr__",
          [](const PySimulation& s, const std::string& name) {
            const auto& cols = s.sim().recorder().columns();
            for (size_t c = 0; c < cols.size(); ++c)
              if (base_name(cols[c]) == name) return column(s, int(c));
            throw py::attribute_error("abrods.Simulation has no attribute or time-series column '" +
                                      name + "'");
          },
          "A time-series column by name (sim.eta, sim.n_trap_A, ...) as an array over the "
          "samples.");

  m.def(
      "resume",
      [](const std::string& path, const py::kwargs& keys) {
        return refusing([&] {
          PyScene s;
          s.settings = settings_of(keys);
          s.scene = resume_scene(path, s.settings);
          return PySimulation(s);
        });
      },
      py::arg("path"),
      "A Simulation continuing the checkpoint at `path`; keywords may change only duration, "
      "threads and output_* keys.");
}
