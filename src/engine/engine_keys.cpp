// The engine's and the contacts' keys. Declared here, beside the engine,
// but without Box2D: what each one sets in Box2D is in docs/model.md.
#include <sstream>

#include "keys/catalog.h"
#include "scene.h"

namespace abrods {

KeyGroup engine_keys() {
  KeyGroup g("Engine", "engine/engine_keys.cpp");
  g.keys = {
      Key::integer("substeps", "", "24", "Box2D soft-step substeps per step")
          .range(1, 256)
          .to(&Scene::substeps),
      Key::integer("threads", "", "1",
                   "worker threads for Box2D's step; results are the same for any count "
                   "(1: two were slower than one on the 2-core test machine, "
                   "docs/performance.md (d))")
          .range(0, 64)  // Box2D's B2_MAX_WORKERS
          .note("0 = the machine's cores, at most 64")
          .to(&Scene::threads),
      Key::number(
          "engine.length-units", "per mm", "10",
          "Box2D's b2SetLengthUnitsPerMeter per internal unit (1 mm): its slop 0.005, "
          "speculative distance 0.02 and AABB margin 0.05 (v3.1.1 constants.h) scale with it")
          .range(0.1, 10)
          .to(&Scene::length_units),
      Key::number("engine.turn-sweep", "cm", "0.07",
                  "the farthest a rod's outline may sweep by turning in one Box2D step: a step "
                  "whose largest turn sweeps further is split into k Box2D steps of dt/k with "
                  "ceil(substeps/k) substeps each (at least engine.part-substeps), so that "
                  "contacts are found anew as rods turn (docs/model.md, \"Fast-turning rods\"); "
                  "off: one Box2D step per step")
          .range(0.001, 1.0)
          .word("off", 0.0)
          .to(&Scene::turn_sweep),
      Key::integer("engine.part-substeps", "", "8",
                   "the fewest substeps of each Box2D step of a split step (at most substeps): "
                   "with fewer, jammed plugs compress past the overlap target although the "
                   "substep is as short (docs/model.md, \"Fast-turning rods\"); 1: "
                   "ceil(substeps/k), as before this key")
          .range(1, 256)
          .to(&Scene::part_substeps),
      Key::number("engine.dt-bound", "", "speculative",
                  "the most two rods at twice the fastest drive may close in one step, in Box2D "
                  "speculative distances (0.2 mm at length units 10); a larger dt is refused. "
                  "speculative (= 1): the sufficient condition, every contact of a step is found "
                  "at its start; 1.5 (dt <= 0.044 s at v = 0.34 cm/s) kept a jammed trap at "
                  "tau = 20 s within the contact target, not one at kick noise "
                  "(docs/performance.md, \"Speed against c553049\")")
          .range(0.1, 10)
          .word("speculative", 1.0)
          .to(&Scene::dt_bound),
      Key::flag("continuous", "false",
                "Box2D time of impact against trap and walls; off: dt is bounded instead")
          .to(&Scene::continuous),
  };
  return g;
}

KeyGroup contact_keys() {
  KeyGroup g("Contacts", "engine/engine_keys.cpp");
  auto material = [](const char* name, const char* def, bool restitution, double ContactDef::*f) {
    return Key::number(name, "", def, restitution ? "restitution e" : "friction coefficient mu")
        .range(0.0, restitution ? 1.0 : 10.0)
        .to(&Scene::contact, f);
  };
  g.keys = {
      material("contact.rod-rod-friction", "0.05", false, &ContactDef::rod_rod_friction),
      material("contact.rod-rod-restitution", "0.3", true, &ContactDef::rod_rod_restitution),
      material("contact.rod-trap-friction", "0.03", false, &ContactDef::rod_trap_friction),
      material("contact.rod-trap-restitution", "0.65", true, &ContactDef::rod_trap_restitution),
      material("contact.rod-wall-friction", "0.03", false, &ContactDef::rod_wall_friction),
      material("contact.rod-wall-restitution", "0.65", true, &ContactDef::rod_wall_restitution),
      Key::flag("contact.rods-collide", "true",
                "false: rods pass through each other (ideal active Brownian rods)")
          .to(&Scene::contact, &ContactDef::rods_collide),
      Key::number("contact.restitution-threshold", "cm/s", "0.1",
                  "impacts slower than this are inelastic")
          .range(0.0, 1e3)
          .to(&Scene::contact, &ContactDef::restitution_threshold),
      Key::number("contact.hertz", "Hz", "auto",
                  "contact stiffness; auto = Box2D's cap, 0.125 substeps / dt (a larger value "
                  "is refused, never capped)")
          .above(0.0)
          .word("auto", 0.0)
          .to(&Scene::contact, &ContactDef::hertz),
      Key::number("contact.damping-ratio", "", "10", "contact damping ratio")
          .range(0.1, 100)
          .to(&Scene::contact, &ContactDef::damping_ratio),
      Key::number("contact.push-speed", "cm/s", "auto",
                  "fastest overlap recovery; auto = the larger of 2 cm/s and 3 x the fastest "
                  "rod's drive")
          .range(0.01, 1000)
          .word("auto", 0.0)
          .to(&Scene::contact, &ContactDef::push_speed),
  };
  g.check = [](const Scene& sc) {
    // Box2D would silently cap a stiffer contact: refuse it instead.
    const double cap = contact_hertz_cap(sc);
    if (sc.contact.hertz > cap * (1.0 + 1e-9)) {
      std::ostringstream os;
      os << "--contact.hertz = " << sc.contact.hertz
         << " is out of range: 0 < hertz <= 0.125 substeps / dt = " << cap
         << " Hz (Box2D's cap), or auto";
      scene_fail(os.str());
    }
  };
  return g;
}

double contact_hertz_cap(const Scene& sc) { return 0.125 * sc.substeps / sc.dt; }

}  // namespace abrods
