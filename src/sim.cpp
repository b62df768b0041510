#include "sim.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "checkpoint_io.h"
#include "effect.h"
#include "keys/catalog.h"
#include "observables/checkpoint.h"
#include "observables/observer.h"
#include "output_path.h"
#include "placement.h"
#include "spatial_order.h"
#include "units.h"

namespace abrods {

KeyGroup run_keys() {
  KeyGroup g("Run", "sim.cpp");
  g.keys = {
      Key::number("dt", "s", "0.02",
                  "time step (bounded by the speculative distance: docs/model.md)")
          .above(0.0)
          .at_most(0.1)
          .to(&Scene::dt),
      Key::number("duration", "s", "300",
                  "simulated time, rounded to whole steps of dt (with a note when that changes "
                  "it)")
          .range(0.0, 1e7)
          .to(&Scene::duration),
      Key::integer("seed", "", "1", "random seed; the same seed and keys give the same run")
          .range(0.0, 1.8446744073709552e19)
          .to(&Scene::seed),
  };
  g.check = [](const Scene& sc) {
    std::string note;
    steps_in("--duration", sc.duration, sc.dt, note);
  };
  return g;
}

long steps_in(const std::string& what, double seconds, double dt, std::string& note) {
  std::ostringstream os;
  os << what << " = " << number_text(seconds) << " s ";
  if (!std::isfinite(seconds) || seconds < 0.0) {
    os << "is out of range: a finite time >= 0";
    scene_fail(os.str());
  }
  const double n = seconds / dt;
  if (n > kMostSteps) {
    os << "at --dt " << number_text(dt) << " s is " << number_text(n)
       << " steps, more than 1e9: use a larger dt or a shorter time";
    scene_fail(os.str());
  }
  const double whole = std::round(n);
  note.clear();
  // Decimal times are rarely exact multiples in binary (2700 / 0.02 is
  // 135000.00000000003): a part in 1e9 of a step is rounding, not a request.
  if (std::fabs(n - whole) > 1e-9 * std::max(1.0, whole)) {
    os << "is " << number_text(n) << " steps of --dt " << number_text(dt) << " s: simulating "
       << number_text(whole) << " steps, " << number_text(whole * dt) << " s";
    note = os.str();
  }
  return long(whole);
}

bool TrapGeometry::contains(Vec2d p) const {
  const double dx = p.x - apex.x, dy = p.y - apex.y;
  const double along = dx * axis.x + dy * axis.y;
  const double across = std::fabs(-dx * axis.y + dy * axis.x);
  // Inside both arms, and on the apex side of the segment joining the tips.
  return along > 0.0 && across <= along * std::tan(half_angle) &&
         along <= arm * std::cos(half_angle);
}

std::array<Vec2d, 2> TrapGeometry::tips() const {
  const double c = std::cos(half_angle), s = std::sin(half_angle);
  return {
      Vec2d{apex.x + arm * (axis.x * c - axis.y * s), apex.y + arm * (axis.y * c + axis.x * s)},
      Vec2d{apex.x + arm * (axis.x * c + axis.y * s), apex.y + arm * (axis.y * c - axis.x * s)}};
}

double TrapGeometry::distance_outside(Vec2d p) const {
  if (contains(p)) return 0.0;
  const auto [tip1, tip2] = tips();
  // Outside a triangle the nearest point lies on one of its edges.
  auto to_segment = [p](Vec2d a, Vec2d b) {
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double u =
        std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    return std::hypot(p.x - (a.x + u * ex), p.y - (a.y + u * ey));
  };
  return std::min({to_segment(apex, tip1), to_segment(tip1, tip2), to_segment(tip2, apex)});
}

Sim::Sim(const Scene& scene)
    : scene_(scene),
      integrator_(scene.dynamics == Dynamics::kInertial, scene.momentum_time, scene.dt) {
  box_ = make_box(scene_.box);

  // Static geometry first: the rod count may follow from the trap's area,
  // and placement must avoid the trap and the walls.
  effects_ = make_effects(scene_);
  for (auto& e : effects_) e->setup(*this);
  build_species();
  observers_ = make_observers(scene_);
  for (auto& o : observers_)
    if (auto* r = dynamic_cast<Recorder*>(o.get())) recorder_ = r;
  check_outputs();
  checkpoint_trigger_ = Trigger::every(scene_.output.checkpoint_every).and_at_end().and_on_signal();
  checkpoint_trigger_.start(scene_.dt);
  if (!scene_.resume.empty()) {
    const CheckpointScene c = read_checkpoint_scene(scene_.resume);  // its scene was read already
    CheckpointIn in(*c.state, scene_.resume);
    load_state(in);  // rods, then the effects' and observers' state
    if (c.layout) in.expect_end(*c.layout);
  } else {
    new_engine();
    place_rods(*this);
    // Memory locality for Box2D (spatial_order.cpp); rod ids do not change.
    order_rods_spatially(*this);
    engine_->read(rods_);
    for (auto& e : effects_) e->rods_created(*this);
    for (auto& o : observers_) o->start(*this);
  }
  for (auto& e : effects_) {
    if (e->acts_before_step()) before_.push_back(e.get());
    if (e->acts_after_step()) after_.push_back(e.get());
  }
}

void Sim::check_outputs() const {
  std::vector<OutputTarget> outputs;
  for (const auto& o : observers_) o->outputs(scene_, outputs);
  outputs.push_back({"output.checkpoint", scene_.output.checkpoint});
  std::vector<InputPath> inputs = {{"resume", scene_.resume},
                                   {"placement-file", scene_.placement_file}};
  if (scene_.source != "<built-in default>") inputs.push_back({"config", scene_.source});
  check_output_paths(outputs, inputs);
}

void Sim::new_engine() {
  engine_ = std::make_unique<Engine>(engine_def());
  for (const auto& s : statics_) engine_->add_static(s);
}

void Sim::rebuild_engine() {
  const Rods saved = rods_;
  new_engine();
  for (size_t i = 0; i < saved.size(); ++i) {
    engine_->add_rod(shape_of(int(i)), saved.position[i], saved.angle[i]);
    engine_->restore(int(i), {}, 0.0, saved.image[i]);
  }
  order_rods_spatially(*this);
  for (size_t i = 0; i < saved.size(); ++i)
    engine_->restore(int(i), saved.velocity[i], saved.omega[i], saved.image[i]);
  engine_->read(rods_);
}

void Sim::checkpoint(const std::string& path) {
  write_checkpoint(*this, path);
  rebuild_engine();
}

void Sim::set_poses(const std::vector<Vec2d>& position, const std::vector<double>& angle) {
  const size_t n = rods_.size();
  if (position.size() != n || angle.size() != n)
    throw SceneError("positions and angles must have one row per rod (" + std::to_string(n) + ")");
  const Box& box = *box_;
  for (size_t i = 0; i < n; ++i) {
    Vec2d p = position[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(angle[i]))
      throw SceneError("rod " + std::to_string(i) + ": positions and angles must be finite");
    if (!box.contains(p)) throw SceneError("rod " + std::to_string(i) + " is outside the box");
    if (box.periodic()) {
      // Fold into the cell; the image counters keep the unwrapped position.
      const Vec2d l = box.size();
      const double fx = std::floor(p.x / l.x), fy = std::floor(p.y / l.y);
      p = {p.x - fx * l.x, p.y - fy * l.y};
      rods_.image[i] = {rods_.image[i][0] + int(fx), rods_.image[i][1] + int(fy)};
    }
    rods_.position[i] = p;
    rods_.angle[i] = angle[i];
  }
  rebuild_engine();
}

void Sim::save_state(CheckpointOut& out) const {
  out.put(int64_t(steps_));
  out.put(rods_.species);
  out.put(rods_.position);
  out.put(rods_.angle);
  out.put(rods_.velocity);
  out.put(rods_.omega);
  out.put(rods_.image);
  for (const auto& e : effects_) e->save(out);
  for (const auto& o : observers_) o->save(out);
}

void Sim::load_state(CheckpointIn& in) {
  steps_ = long(in.get<int64_t>());
  first_step_ = steps_;
  time_ = double(steps_) * scene_.dt;
  in.get(rods_.species);
  in.get(rods_.position);
  in.get(rods_.angle);
  in.get(rods_.velocity);
  in.get(rods_.omega);
  in.get(rods_.image);
  size_t expected = 0;
  for (const auto& s : species_) expected += size_t(s.count);
  const size_t n = rods_.species.size();
  if (n != expected || rods_.position.size() != n || rods_.angle.size() != n ||
      rods_.velocity.size() != n || rods_.omega.size() != n || rods_.image.size() != n)
    in.fail("its rods do not match the scene's");
  for (int s : rods_.species)
    if (s < 0 || s >= int(species_.size())) in.fail("a rod of an unknown species");
  rods_.push.assign(n, RodPush{});
  rebuild_engine();
  for (auto& e : effects_) {
    e->rods_created(*this);
    e->load(in);
  }
  for (auto& o : observers_) {
    o->start(*this);
    o->load(in);
  }
}

Sim::~Sim() = default;

void Sim::add_static(const StaticShape& s) { statics_.push_back(s); }

EngineDef Sim::engine_def() const {
  EngineDef d;
  d.dt = scene_.dt;
  d.substeps = scene_.substeps;
  d.part_substeps = scene_.part_substeps;
  d.contact_hertz = scene_.contact.hertz > 0.0 ? scene_.contact.hertz : contact_hertz_cap(scene_);
  d.damping_ratio = scene_.contact.damping_ratio;
  // Box2D's push-out speed caps how fast an overlap is undone; below the
  // rods' drive a jam ratchets deeper every step (at v = 34 cm/s and 2 cm/s
  // the deepest overlap is 1.1 mm, at 100 cm/s 0.18 mm): at least 3x the
  // fastest drive, and never below 2 cm/s.
  double fastest = 0.0;
  for (const auto& s : species_)
    fastest = std::max(fastest, std::max(s.v, s.tumble_speed) + 4.0 * s.shuffle);
  d.push_speed = scene_.contact.push_speed > 0.0 ? units::to_internal(scene_.contact.push_speed)
                                                 : std::max(units::to_internal(2.0), 3.0 * fastest);
  d.length_units = scene_.length_units;
  // Box2D keeps at most B2_MAX_WORKERS (64) workers' contexts.
  d.threads = scene_.threads > 0
                  ? scene_.threads
                  : std::clamp(int(std::thread::hardware_concurrency()), 1, kMostThreads);
  d.continuous = scene_.continuous;
  d.rods_collide = scene_.contact.rods_collide;
  d.momentum_time = scene_.dynamics == Dynamics::kInertial ? scene_.momentum_time : 0.0;
  d.restitution_threshold = units::to_internal(scene_.contact.restitution_threshold);
  const ContactDef& c = scene_.contact;
  d.friction[0] = c.rod_rod_friction;
  d.friction[1] = c.rod_trap_friction;
  d.friction[2] = c.rod_wall_friction;
  d.restitution[0] = c.rod_rod_restitution;
  d.restitution[1] = c.rod_trap_restitution;
  d.restitution[2] = c.rod_wall_restitution;
  for (const auto& s : species_) d.max_speed = std::max(d.max_speed, std::max(s.v, s.tumble_speed));
  d.periodic = box_->periodic();
  d.lx = box_->size().x;
  d.ly = box_->size().y;
  return d;
}

void Sim::build_species() {
  // Two rods closing at twice the fastest speed may cover at most
  // engine.dt-bound speculative distances (4 slops, 0.2 mm at the default 10
  // length units per mm) in one step. At 1 (the sufficient condition) every
  // contact a step makes is among the contact points found at its start;
  // above 1 a pair may close the rest of the way unseen within one step.
  const double speculative = 4.0 * 0.005 * scene_.length_units;
  const double closing = scene_.dt_bound * speculative;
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
    } else if (def.fill || (trap_ && !def.area_fraction)) {
      // Given an area fraction, a scene with a trap takes it (count, fill and
      // area-fraction are one choice: the one given is the one that runs).
      if (!trap_)
        throw SceneError("--" + def.name + ".fill needs a trap: give --trap.theta, or use --" +
                         def.name + ".count");
      const double fill = def.fill.value_or(1.2);
      s.count = int(std::lround(fill * units::area_to_cm2(trap_->area) / rod_area_cm2));
    } else {
      const double phi = def.area_fraction.value_or(0.1);
      s.count = int(std::lround(phi * units::area_to_cm2(box_->area()) / rod_area_cm2));
    }
    const double speed = std::max(s.v, s.tumble_speed) + 4.0 * s.shuffle +
                         4.0 * std::sqrt(2.0 * s.trans_diff / scene_.dt);
    if (2.0 * speed * scene_.dt > closing) {
      std::ostringstream os;
      os << "--dt = " << scene_.dt << " s is too large for species " << def.name << ": two rods at "
         << units::to_cm(speed) << " cm/s would close by " << units::to_cm(2.0 * speed * scene_.dt)
         << " cm per step, more than --engine.dt-bound " << scene_.dt_bound
         << " x Box2D's speculative distance (" << units::to_cm(speculative)
         << " cm at --engine.length-units " << scene_.length_units
         << "); use dt <= " << closing / (2.0 * speed) << " s";
      throw SceneError(os.str());
    }
    total += s.count;
    species_.push_back(std::move(s));
  }
  double rod_area = 0.0;
  for (const auto& s : species_) rod_area += s.count * s.shape.area;
  const double free_area = box_->area();
  if (rod_area > 0.9 * free_area) {
    std::ostringstream os;
    os << "more rods than fit: " << total << " rods cover " << units::area_to_cm2(rod_area)
       << " cm^2, over 90 % of the box (" << units::area_to_cm2(free_area)
       << " cm^2); lower the count, fill or area-fraction";
    throw SceneError(os.str());
  }
}

Vec2d Sim::unwrapped_position(int i) const {
  const Vec2d p = rods_.position[size_t(i)];
  const auto& im = rods_.image[size_t(i)];
  const Vec2d l = box_->size();
  return {p.x + im[0] * l.x, p.y + im[1] * l.y};
}

void Sim::step() {
  std::fill(rods_.push.begin(), rods_.push.end(), RodPush{});
  for (Effect* e : before_) e->before_step(*this);
  const int split = integrator_.split(*this, rods_);
  for (int part = 0; part < split; ++part) {
    engine_->begin_step();
    integrator_.apply(*this, rods_, *engine_, part, split);
    engine_->step(rods_, split);
  }
  engine_steps_ += split;
  largest_split_ = std::max(largest_split_, split);
  ++steps_;
  time_ = double(steps_) * scene_.dt;
  for (Effect* e : after_) e->after_step(*this);
  for (auto& o : observers_)
    if (o->trigger().due(steps_)) o->observe(*this);
  // Sim's own output, after every observer has observed (the time series'
  // sample at this step is in it); then the engine is rebuilt from it.
  if (checkpointing() && checkpoint_trigger_.due(steps_)) checkpoint(scene_.output.checkpoint);
}

void Sim::finish() {
  for (auto& o : observers_) o->finish(*this);
  // The end state too, so that a finished run can be continued.
  if (checkpointing() && checkpoint_trigger_.at_end())
    write_checkpoint(*this, scene_.output.checkpoint);
}

std::vector<std::string> Sim::interrupt() {
  std::vector<std::string> kept;
  for (auto& o : observers_)
    for (auto& f : o->interrupted(*this)) kept.push_back(std::move(f));
  if (checkpointing() && checkpoint_trigger_.on_signal())
    write_checkpoint(*this, scene_.output.checkpoint);
  return kept;
}

void Sim::run_for(double seconds) {
  std::string note;
  const long n = steps_in("run_for", seconds, scene_.dt, note);
  for (long k = 0; k < n; ++k) step();
}

std::vector<std::string> Sim::effect_names() const {
  std::vector<std::string> out;
  for (const auto& e : effects_) out.emplace_back(e->name());
  return out;
}

std::vector<std::string> Sim::observer_names() const {
  std::vector<std::string> out;
  for (const auto& o : observers_) out.emplace_back(o->name());
  return out;
}

}  // namespace abrods
