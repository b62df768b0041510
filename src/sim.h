// The simulation state and the step loop. The loop knows no effect by name:
// it calls, in stage order, exactly the effects and observables that the
// scene switched on (see effect.h), so an effect a scene leaves out costs
// nothing.
#pragma once

#include <box2d/box2d.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "random.h"
#include "recorder.h"
#include "rod_shape.h"
#include "scene.h"

namespace abrods {

class Effect;

// What a fixture is, for contact materials and for the periodic filter.
enum class Material : uint8_t { Rod, Trap, Wall };

struct FixtureTag {
  Material material = Material::Rod;
  bool ghost = false;  // a periodic image of rod `rod`, not the rod itself
  int rod = -1;

  // Packed into the fixture's user data, so that a contact costs no lookup.
  uintptr_t pack() const {
    return (static_cast<uintptr_t>(rod + 1) << 3) | (ghost ? 4u : 0u) |
           static_cast<uintptr_t>(material);
  }
  static FixtureTag unpack(uintptr_t u) {
    return {static_cast<Material>(u & 3u), (u & 4u) != 0, static_cast<int>(u >> 3) - 1};
  }
  static FixtureTag of(b2Fixture* f) { return unpack(f->GetUserData().pointer); }
};

struct Species {
  SpeciesDef def;
  RodShape shape;
  double v = 0.0;             // internal units/s
  double rot_diff = 0.0;      // D_r, 1/s
  double trans_diff = 0.0;    // internal units^2/s
  double shuffle = 0.0;       // std of the axial speed fluctuation, internal units/s
  double tumble_speed = 0.0;  // axial speed while tumbling, internal units/s
  int count = 0;
};

struct Rod {
  b2Body* body = nullptr;
  int species = 0;
  std::array<int, 2> image{0, 0};  // periodic images crossed: unwrapped = wrapped + image * L
};

// A V-shaped trap: apex, unit bisector pointing into the opening, half-angle.
struct TrapGeometry {
  b2Vec2 apex;
  b2Vec2 axis;
  double half_angle = 0.0;
  double arm = 0.0;               // internal units
  double area = 0.0;              // A_t = L^2 sin(theta) / 2, internal units^2
  double rest_speed = 0.0;        // internal units/s
  bool contains(b2Vec2 p) const;  // inside the triangle apex + the two arm tips
};

struct BoxGeometry {
  std::string type;
  double lx = 0.0, ly = 0.0;  // periodic/square side, internal
  double radius = 0.0;        // circle, internal
  bool periodic() const { return type == "periodic"; }
  // Box lengths to add to a centre at c to bring it back into [0, l) (periodic box).
  std::array<int, 2> wrap_count(b2Vec2 c) const {
    return {c.x < 0.0f ? 1 : (c.x >= float(lx) ? -1 : 0),
            c.y < 0.0f ? 1 : (c.y >= float(ly) ? -1 : 0)};
  }
  double area() const;
  b2Vec2 center() const;
};

class Sim {
 public:
  explicit Sim(const Scene& scene);
  ~Sim();
  Sim(const Sim&) = delete;
  Sim& operator=(const Sim&) = delete;

  void step();
  void run_for(double seconds);
  // End of run: effects commit their files, the time series is written.
  void finish();
  const Recorder& recorder() const { return recorder_; }

  const Scene& scene() const { return scene_; }
  b2World& world() { return *world_; }
  const b2World& world() const { return *world_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  double dt() const { return scene_.dt; }

  std::vector<Rod>& rods() { return rods_; }
  std::vector<Species>& mutable_species() { return species_; }
  const std::vector<Rod>& rods() const { return rods_; }
  const std::vector<Species>& species() const { return species_; }
  const BoxGeometry& box() const { return box_; }
  const std::optional<TrapGeometry>& trap() const { return trap_; }
  void set_trap(const TrapGeometry& t) { trap_ = t; }

  // Rod i's centre of mass without periodic wrapping (internal units).
  b2Vec2 unwrapped_position(int i) const;

  // Creates the Box2D body of a rod of species s (also used for periodic images).
  b2Body* create_rod_body(int species, b2Vec2 pos, float angle, FixtureTag tag);

  // A random stream of its own for each named user, seeded from the run seed.
  Rng make_rng(const std::string& name) const { return Rng(Rng::stream_seed(scene_.seed, name)); }

  // Deepest overlap among touching contacts (internal units, >= 0).
  double max_overlap() const;
  // Overlap depth of every touching contact point at the current poses,
  // sorted (internal units; contact_geometry.h).
  std::vector<double> overlap_depths() const;

  const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
  // Effects by stage, for the step loop and for tests of "costs nothing".
  std::vector<std::string> effect_names() const;

 private:
  void build_species();

  Scene scene_;
  std::unique_ptr<b2World> world_;
  std::vector<Species> species_;
  std::vector<Rod> rods_;
  BoxGeometry box_;
  std::optional<TrapGeometry> trap_;
  std::vector<std::unique_ptr<Effect>> effects_;
  std::vector<Effect*> before_;
  std::vector<Effect*> after_;
  std::unique_ptr<b2ContactListener> materials_;
  Recorder recorder_;
  double time_ = 0.0;
  long steps_ = 0;
};

}  // namespace abrods
