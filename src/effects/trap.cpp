// The V-shaped trap: two straight arms of length L meeting at the apex with
// opening angle theta, static geometry. The trap region used by the
// observables is the triangle of the apex and the two arm tips, area
// A_t = L^2 sin(theta) / 2. The trap sits at the centre of the box with its
// opening toward +x. The inner faces of the arms lie exactly on the triangle's
// sides, so a rod against an arm is inside the region.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "effect.h"
#include "keys/catalog.h"
#include "sim.h"
#include "style.h"
#include "units.h"

namespace abrods {
namespace {

class Trap : public Effect {
 public:
  explicit Trap(const TrapDef& d) : def_(d) {}
  const char* name() const override { return "trap"; }
  int stage() const override { return kGeometry; }
  bool to_lammps(LammpsDeck&) const override { return true; }  // its arms become frozen beads

  void setup(Sim& sim) override {
    const double half = 0.5 * units::deg_to_rad(def_.theta_deg);
    const double l = units::to_internal(def_.arm);
    const double t = units::to_internal(def_.thickness);
    const double depth = l * std::cos(half) + t * std::sin(half);  // along the axis
    const double span = 2.0 * (l * std::sin(half) + t * std::cos(half));

    const Box& box = sim.box();
    const Vec2d c = box.center();
    const std::string why = box.misfit(depth, span, t);
    if (!why.empty())
      throw SceneError("trap larger than the box (--trap.theta " + fmt(def_.theta_deg) +
                       ", --trap.arm " + fmt(def_.arm) + "): " + why +
                       "; use a larger --box.side or --box.diameter");

    TrapGeometry g;
    g.apex = {c.x - 0.5 * l * std::cos(half), c.y};
    g.axis = {1.0, 0.0};
    g.half_angle = half;
    g.arm = l;
    g.area = 0.5 * l * l * std::sin(2.0 * half);
    g.rest_speed = units::to_internal(def_.rest_speed);
    sim.set_trap(g);

    for (int side : {-1, 1}) {
      const double a = side * half;
      const Vec2d dir{std::cos(a), std::sin(a)};
      const Vec2d out{-std::sin(a) * side, std::cos(a) * side};  // away from the axis
      const Vec2d tip = g.apex + l * dir;
      StaticShape arm{Material::Trap, {g.apex, tip, tip + t * out, g.apex + t * out}, false};
      if (side < 0) arm.points = {g.apex, g.apex + t * out, tip + t * out, tip};
      sim.add_static(arm);
    }
    // Close the notch behind the apex between the two arms' outer corners.
    const Vec2d outa{-std::sin(half), std::cos(half)};
    const Vec2d outb{-std::sin(half), -std::cos(half)};
    sim.add_static({Material::Trap, {g.apex, g.apex + t * outa, g.apex + t * outb}, false});
  }

 private:
  static std::string fmt(double x) {
    std::ostringstream os;
    os << x;
    return os.str();
  }
  TrapDef def_;
};

}  // namespace

KeyGroup trap_keys() {
  KeyGroup g("Trap", "effects/trap.cpp");
  g.keys = {
      Key::number("trap.theta", "degrees", "", "V-trap opening angle; no trap unless given")
          .above(0.0)
          .below(180.0)
          .unset_at(0.0)
          .to(&Scene::trap, &TrapDef::theta_deg),
      Key::flag("trap.enabled", "true", "false: drop the scene's trap")
          .to(&Scene::trap, &TrapDef::enabled),
      Key::number("trap.arm", "cm", "4.5", "arm length L (10 rod lengths)")
          .above(0.0)
          .at_most(1000)
          .to(&Scene::trap, &TrapDef::arm),
      Key::number("trap.thickness", "cm", "0.2", "arm thickness, up to the arm length")
          .range(0.02, 1000)
          .to(&Scene::trap, &TrapDef::thickness),
      Key::number("trap.rest-speed", "cm/s", "0.05",
                  "rods in the trap slower than this count as trapped, N0")
          .above(0.0)
          .at_most(100)
          .to(&Scene::trap, &TrapDef::rest_speed),
  };
  // trap.theta's range excludes 0, so 0 means it was not given.
  g.finish = [](Scene& sc) { sc.trap.enabled = sc.trap.enabled && sc.trap.theta_deg > 0.0; };
  g.check = [](const Scene& sc) {
    if (sc.trap.thickness > sc.trap.arm)
      scene_fail("--trap.thickness = " + number_text(sc.trap.thickness) +
                 " is out of range: 0.02 cm up to the arm length (" + number_text(sc.trap.arm) +
                 " cm)");
    if (!sc.trap.enabled) return;
    // The joint behind the apex is a triangle of height t sin(theta/2); Box2D
    // drops a hull point within 2 linear slops (0.005 length units each) of a
    // line, so a thinner one cannot be built. 2.5 slops keeps a margin.
    const double slop_cm = units::to_cm(0.005 * sc.length_units);
    const double smallest =
        2.0 * std::asin(std::min(1.0, 2.5 * slop_cm / sc.trap.thickness)) * 180.0 / units::kPi;
    if (sc.trap.theta_deg < smallest) {
      std::ostringstream os;
      os << "--trap.theta = " << number_text(sc.trap.theta_deg)
         << " is out of range: " << number_text(std::ceil(smallest * 100.0) / 100.0)
         << " <= theta < 180 degrees at --trap.thickness " << number_text(sc.trap.thickness)
         << " cm (the arms' joint behind the apex would be thinner than Box2D resolves)";
      scene_fail(os.str());
    }
  };
  return g;
}

std::unique_ptr<Effect> make_trap(const Scene& sc) {
  if (!sc.trap.enabled) return nullptr;
  return std::make_unique<Trap>(sc.trap);
}

ABRODS_STYLE(trap, Style{Style::Kind::kEffect, "trap", 6, trap_keys, {}, make_trap, {}})

}  // namespace abrods
