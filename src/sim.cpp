#include "sim.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "contact_geometry.h"
#include "effect.h"
#include "placement.h"
#include "spatial_order.h"
#include "units.h"

namespace abrods {
namespace {

// Per-pair friction and restitution (Box2D would mix per-fixture values).
class ContactMaterials : public b2ContactListener {
 public:
  explicit ContactMaterials(const ContactDef& c) : c_(c) {}
  void BeginContact(b2Contact* contact) override {
    const Material a = FixtureTag::of(contact->GetFixtureA()).material;
    const Material b = FixtureTag::of(contact->GetFixtureB()).material;
    const Material other = a == Material::Rod ? b : a;
    switch (other) {
      case Material::Rod:
        contact->SetFriction(float(c_.rod_rod_friction));
        contact->SetRestitution(float(c_.rod_rod_restitution));
        break;
      case Material::Trap:
        contact->SetFriction(float(c_.rod_trap_friction));
        contact->SetRestitution(float(c_.rod_trap_restitution));
        break;
      case Material::Wall:
        contact->SetFriction(float(c_.rod_wall_friction));
        contact->SetRestitution(float(c_.rod_wall_restitution));
        break;
    }
  }

 private:
  ContactDef c_;
};

}  // namespace

bool TrapGeometry::contains(b2Vec2 p) const {
  const double dx = p.x - apex.x, dy = p.y - apex.y;
  const double along = dx * axis.x + dy * axis.y;
  const double across = std::fabs(-dx * axis.y + dy * axis.x);
  // Inside both arms, and on the apex side of the segment joining the tips.
  return along > 0.0 && across <= along * std::tan(half_angle) &&
         along <= arm * std::cos(half_angle);
}

double BoxGeometry::area() const {
  return type == "circle" ? units::kPi * radius * radius : lx * ly;
}

b2Vec2 BoxGeometry::center() const {
  return type == "circle" ? b2Vec2(0.0f, 0.0f) : b2Vec2(float(0.5 * lx), float(0.5 * ly));
}

Sim::Sim(const Scene& scene) : scene_(scene) {
  box_.type = scene_.box.type;
  box_.lx = box_.ly = units::to_internal(scene_.box.side);
  box_.radius = units::to_internal(0.5 * scene_.box.diameter);

  world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  world_->SetAllowSleeping(false);
  world_->SetContinuousPhysics(scene_.continuous);
  // Overdamped rods are driven by velocities, never forces: no force to clear
  // after each step (b2World::ClearForces walks every body, ~2 % of a step).
  world_->SetAutoClearForces(scene_.dynamics == "inertial");
  materials_ = std::make_unique<ContactMaterials>(scene_.contact);
  world_->SetContactListener(materials_.get());

  // Static geometry first: the rod count may follow from the trap's area,
  // and placement must avoid the trap and the walls.
  effects_ = make_effects(scene_);
  for (auto& e : effects_) e->setup(*this);
  build_species();
  place_rods(*this);
  // Memory locality for Box2D (spatial_order.cpp); rods the user gave one by
  // one keep their numbering.
  if (scene_.initial_rods.empty()) order_rods_spatially(*this);
  for (auto& e : effects_) e->rods_created(*this);
  recorder_.start(*this);
  for (auto& e : effects_) {
    if (e->acts_before_step()) before_.push_back(e.get());
    if (e->acts_after_step()) after_.push_back(e.get());
  }
}

Sim::~Sim() {
  // Effects may own Box2D callbacks that the world points to.
  world_.reset();
}

void Sim::build_species() {
  const double max_step = 0.2;  // fraction of the narrowest rod width one step may cross
  int total = 0;
  for (const auto& def : scene_.species) {
    Species s;
    s.def = def;
    s.shape = make_rod_shape(def.shape, def.name + ".");
    s.v = units::to_internal(def.v);
    s.rot_diff = std::isfinite(def.tau) ? 1.0 / def.tau : 0.0;
    s.trans_diff = units::area_to_internal(def.diffusion);
    s.shuffle = units::to_internal(def.shuffle);
    s.tumble_speed = units::to_internal(def.tumble_speed);
    const double rod_area_cm2 = units::area_to_cm2(s.shape.area);
    if (!scene_.initial_rods.empty()) {
      s.count = 0;
      for (const auto& r : scene_.initial_rods) s.count += r.species == int(species_.size());
    } else if (def.count) {
      s.count = *def.count;
    } else if (def.fill || trap_) {
      if (!trap_)
        throw SceneError("--" + def.name + ".fill needs a trap: give --trap.theta, or use --" +
                         def.name + ".count");
      const double fill = def.fill.value_or(1.2);
      s.count = int(std::lround(fill * units::area_to_cm2(trap_->area) / rod_area_cm2));
    } else {
      const double phi = def.area_fraction.value_or(0.1);
      s.count = int(std::lround(phi * units::area_to_cm2(box_.area()) / rod_area_cm2));
    }
    // A step must not carry a rod across a sizeable part of its own width:
    // Box2D would then resolve contacts from the wrong side.
    const double speed = std::max(s.v, s.tumble_speed) + 4.0 * s.shuffle +
                         4.0 * std::sqrt(2.0 * s.trans_diff / scene_.dt);
    if (speed * scene_.dt > max_step * s.shape.min_width) {
      std::ostringstream os;
      os << "--dt = " << scene_.dt << " s is too large for species " << def.name << ": a rod at "
         << units::to_cm(speed) << " cm/s would move " << units::to_cm(speed * scene_.dt)
         << " cm per step, more than a fifth of its narrowest width ("
         << units::to_cm(s.shape.min_width)
         << " cm); use dt <= " << max_step * s.shape.min_width / speed << " s";
      throw SceneError(os.str());
    }
    total += s.count;
    species_.push_back(std::move(s));
  }
  double rod_area = 0.0;
  for (const auto& s : species_) rod_area += s.count * s.shape.area;
  const double free_area = box_.area();
  if (rod_area > 0.9 * free_area) {
    std::ostringstream os;
    os << "more rods than fit: " << total << " rods cover " << units::area_to_cm2(rod_area)
       << " cm^2, over 90 % of the box (" << units::area_to_cm2(free_area)
       << " cm^2); lower the count, fill or area-fraction";
    throw SceneError(os.str());
  }
}

b2Body* Sim::create_rod_body(int species, b2Vec2 pos, float angle, FixtureTag tag) {
  const Species& sp = species_[size_t(species)];
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position = pos;
  bd.angle = angle;
  bd.allowSleep = false;
  if (scene_.dynamics == "inertial" && !tag.ghost) {
    bd.linearDamping = float(1.0 / scene_.momentum_time);
    bd.angularDamping = float(1.0 / scene_.momentum_time);
  }
  b2Body* body = world_->CreateBody(&bd);
  for (const auto& piece : sp.shape.pieces) {
    b2Vec2 v[b2_maxPolygonVertices];
    for (size_t k = 0; k < piece.size(); ++k) v[k].Set(float(piece[k].x), float(piece[k].y));
    b2PolygonShape poly;
    poly.Set(v, int(piece.size()));
    b2FixtureDef fd;
    fd.shape = &poly;
    fd.density = 1.0f;
    fd.friction = float(scene_.contact.rod_rod_friction);
    fd.restitution = float(scene_.contact.rod_rod_restitution);
    fd.restitutionThreshold = float(units::to_internal(scene_.contact.restitution_threshold));
    fd.userData.pointer = tag.pack();
    if (!scene_.contact.rods_collide) {
      // Rods (category 2) then meet only the trap and walls (category 1).
      fd.filter.categoryBits = 0x2;
      fd.filter.maskBits = 0x1;
    }
    body->CreateFixture(&fd);
  }
  return body;
}

b2Vec2 Sim::unwrapped_position(int i) const {
  const Rod& r = rods_[size_t(i)];
  b2Vec2 p = r.body->GetWorldCenter();
  return {float(p.x + r.image[0] * box_.lx), float(p.y + r.image[1] * box_.ly)};
}

void Sim::step() {
  for (Effect* e : before_) e->before_step(*this);
  world_->Step(float(scene_.dt), scene_.velocity_iterations, scene_.position_iterations);
  ++steps_;
  time_ = double(steps_) * scene_.dt;
  for (Effect* e : after_) e->after_step(*this);
  if (recorder_.due(steps_)) recorder_.sample(*this);
}

void Sim::finish() {
  for (auto& e : effects_) e->finish(*this);
  if (!scene_.output.timeseries.empty()) recorder_.write_csv(scene_.output.timeseries);
}

void Sim::run_for(double seconds) {
  const long n = std::lround(seconds / scene_.dt);
  for (long k = 0; k < n; ++k) step();
}

double Sim::max_overlap() const {
  const auto d = overlap_depths();
  return d.empty() ? 0.0 : d.back();
}

std::vector<double> Sim::overlap_depths() const {
  std::vector<double> d;
  for_each_touching(
      *this, [&d](b2Contact&, const ContactSide&, const ContactSide&, const FreshContact& f) {
        for (int k = 0; k < f.manifold.pointCount; ++k)
          d.push_back(std::max(0.0, -double(f.world.separations[k])));
      });
  std::sort(d.begin(), d.end());
  return d;
}

std::vector<std::string> Sim::effect_names() const {
  std::vector<std::string> out;
  for (const auto& e : effects_) out.emplace_back(e->name());
  return out;
}

}  // namespace abrods
