#include "trap.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>
#include <string>

#include "sim.h"
#include "units.h"

namespace py = pybind11;

namespace abrods::python {
namespace {

using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The points of an N x 2 array (or one point of shape (2,)), cm -> internal
// units; refused, naming the method, when the shape or a value is wrong.
std::vector<Vec2d> points_of(const Points& xy, const char* what) {
  const bool one = xy.ndim() == 1 && xy.shape(0) == 2;
  if (!one && !(xy.ndim() == 2 && xy.shape(1) == 2)) {
    std::string shape;
    for (py::ssize_t d = 0; d < xy.ndim(); ++d)
      shape += (d ? ", " : "") + std::to_string(xy.shape(d));
    throw py::value_error(std::string("Trap.") + what +
                          ": give an N x 2 array of points in cm (or one point of shape (2,)), "
                          "not shape (" +
                          shape + (xy.ndim() == 1 ? ",)" : ")"));
  }
  const py::ssize_t n = one ? 1 : xy.shape(0);
  std::vector<Vec2d> p(static_cast<size_t>(n));
  const double* v = xy.data();
  for (py::ssize_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[2 * i]) || !std::isfinite(v[2 * i + 1]))
      throw py::value_error(std::string("Trap.") + what + ": point " + std::to_string(i) +
                            " is not finite");
    p[size_t(i)] = {units::to_internal(v[2 * i]), units::to_internal(v[2 * i + 1])};
  }
  return p;
}

// f of every point: an array of N values, or one value for one point.
template <class T, class F>
py::object each_point(const Points& xy, const char* what, F f) {
  const auto p = points_of(xy, what);
  if (xy.ndim() == 1) return py::cast(f(p[0]));
  py::array_t<T> out(py::ssize_t(p.size()));
  auto o = out.template mutable_unchecked<1>();
  for (size_t i = 0; i < p.size(); ++i) o(py::ssize_t(i)) = f(p[i]);
  return std::move(out);
}

py::tuple cm(Vec2d p) { return py::make_tuple(units::to_cm(p.x), units::to_cm(p.y)); }

// The members a script once read as dict keys (sim.trap["apex"]), still read so.
const char* const kKeys[] = {"apex", "axis", "half_angle", "arm", "area", "rest_speed", "tips"};

}  // namespace

void bind_trap(py::module_& m) {
  py::class_<TrapGeometry>(m, "Trap",
                           "The V-shaped trap (cm, radians): the simulator's own geometry, "
                           "that eta, n_trap and the trap's other columns use.")
      .def_property_readonly(
          "apex", [](const TrapGeometry& t) { return cm(t.apex); }, "The apex (x, y), cm.")
      .def_property_readonly(
          "axis", [](const TrapGeometry& t) { return py::make_tuple(t.axis.x, t.axis.y); },
          "The unit bisector from the apex into the opening.")
      .def_property_readonly(
          "half_angle", [](const TrapGeometry& t) { return t.half_angle; },
          "Half the opening angle theta (radians).")
      .def_property_readonly(
          "arm", [](const TrapGeometry& t) { return units::to_cm(t.arm); },
          "The arm length L (cm).")
      .def_property_readonly(
          "area", [](const TrapGeometry& t) { return units::area_to_cm2(t.area); },
          "The trap's area A_t = L^2 sin(theta) / 2 (cm^2), eta's denominator.")
      .def_property_readonly(
          "rest_speed", [](const TrapGeometry& t) { return units::to_cm(t.rest_speed); },
          "The speed below which a rod inside counts as at rest (cm/s).")
      .def_property_readonly(
          "tips",
          [](const TrapGeometry& t) {
            py::array_t<double> a({py::ssize_t(2), py::ssize_t(2)});
            auto v = a.mutable_unchecked<2>();
            const auto tips = t.tips();
            for (py::ssize_t k = 0; k < 2; ++k) {
              v(k, 0) = units::to_cm(tips[size_t(k)].x);
              v(k, 1) = units::to_cm(tips[size_t(k)].y);
            }
            return a;
          },
          "The two arm tips (2 x 2, cm): the axis turned by +half_angle, then by -half_angle.")
      .def(
          "contains",
          [](const TrapGeometry& t, const Points& xy) {
            return each_point<bool>(xy, "contains", [&](Vec2d p) { return t.contains(p); });
          },
          py::arg("xy"),
          "For each point of an N x 2 array in cm, whether it lies inside the triangle of the "
          "apex and the two tips (N booleans; one for one point of shape (2,)). The test eta "
          "and n_trap apply to rods' centres.")
      .def(
          "distance_outside",
          [](const TrapGeometry& t, const Points& xy) {
            return each_point<double>(xy, "distance_outside",
                                      [&](Vec2d p) { return units::to_cm(t.distance_outside(p)); });
          },
          py::arg("xy"),
          "For each point of an N x 2 array in cm, how far it lies outside that triangle "
          "(cm, 0 inside).")
      .def(
          "keys",
          [](const TrapGeometry&) {
            return std::vector<std::string>(std::begin(kKeys), std::end(kKeys));
          },
          "The members' names: trap[name] reads a member as trap.name does, and dict(trap) "
          "holds them all.")
      .def(
          "__getitem__",
          [](const py::object& self, const std::string& name) {
            for (const char* k : kKeys)
              if (name == k) return self.attr(k);
            throw py::key_error("abrods.Trap has no member '" + name +
                                "' (keys(): apex, axis, "
                                "half_angle, arm, area, rest_speed, tips)");
          },
          py::arg("name"), "A member by name, as trap.name.")
      .def("__repr__", [](const TrapGeometry& t) {
        std::ostringstream os;  // 6 digits: a repr to read, not to restore
        os << "abrods.Trap(apex=(" << units::to_cm(t.apex.x) << ", " << units::to_cm(t.apex.y)
           << "), theta=" << units::rad_to_deg(2.0 * t.half_angle)
           << " deg, arm=" << units::to_cm(t.arm) << " cm)";
        return os.str();
      });
}

py::object trap_of(const Sim& sim) {
  const auto& t = sim.trap();
  return t ? py::cast(*t) : py::none();
}

}  // namespace abrods::python
