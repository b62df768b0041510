// Snapshots in extended XYZ (read by OVITO and ASE), in cm: one frame every
// output.snapshot-every seconds and always the last one. Per rod: species,
// centre of mass, orientation as a quaternion (x, y, z, w) about the z axis,
// the unit dipole along the axis toward the pointed end, velocity (cm/s), and
// the periodic image counts. The file is committed atomically at the end.
//
// The species name is the column `type`, not `species`: OVITO reads either as
// the particle type, but ASE takes `species` for chemical elements and fails
// on a rod species called A or RT.
#include <cmath>

#include "atomic_file.h"
#include "export_lammps.h"
#include "keys/catalog.h"
#include "observables/frame_schedule.h"
#include "observables/observer.h"
#include "sim.h"
#include "style.h"
#include "units.h"

namespace abrods {
namespace {

class Snapshots : public Observer {
 public:
  explicit Snapshots(const OutputDef& o) : def_(o) {}
  const char* name() const override { return "snapshots"; }
  const Trigger& trigger() const override { return schedule_.trigger(); }
  void outputs(const Scene&, std::vector<OutputTarget>& out) const override {
    out.push_back({"output.snapshot", def_.snapshot});
  }
  bool to_lammps(LammpsDeck& deck) const override {  // as the deck's trajectory dump
    deck.dump_every(def_.snapshot_every);
    return true;
  }

  void start(const Sim& sim) override {
    file_ = std::make_unique<AtomicFile>(def_.snapshot);
    schedule_.start(def_.snapshot_every, sim.dt());
    if (schedule_.periodic()) write_frame(sim);
  }
  void observe(const Sim& sim) override { write_frame(sim); }
  void finish(const Sim& sim) override {
    if (!schedule_.wrote_at(sim.steps())) write_frame(sim);
    file_->commit();
  }

 private:
  void write_frame(const Sim& sim) {
    std::ostream& o = file_->out();
    const Box& box = sim.box();
    const double lx = units::to_cm(box.size().x), ly = units::to_cm(box.size().y);
    const Vec2d lo{units::to_cm(box.lo().x), units::to_cm(box.lo().y)};
    const double lz = units::to_cm(sim.species().empty() ? 1.0 : sim.species()[0].shape.width);
    o << sim.rods().size() << "\n";
    o << "Lattice=\"" << lx << " 0 0 0 " << ly << " 0 0 0 " << lz << "\"";
    if (lo.x != 0.0 || lo.y != 0.0) o << " Origin=\"" << lo.x << " " << lo.y << " 0\"";
    o << " Properties=type:S:1:pos:R:3:orientation:R:4:dipole:R:3:velo:R:3:image:I:2"
      << " Time=" << sim.time() << " pbc=\"" << (box.periodic() ? "T T F" : "F F F") << "\"\n";
    const Rods& rods = sim.rods();
    for (size_t i = 0; i < rods.size(); ++i) {
      const Vec2d c = rods.position[i], v = rods.velocity[i];
      const double a = rods.angle[i];
      o << sim.species()[size_t(rods.species[i])].def.name << " " << units::to_cm(c.x) << " "
        << units::to_cm(c.y) << " 0 0 0 " << std::sin(0.5 * a) << " " << std::cos(0.5 * a) << " "
        << std::cos(a) << " " << std::sin(a) << " 0 " << units::to_cm(v.x) << " "
        << units::to_cm(v.y) << " 0 " << rods.image[i][0] << " " << rods.image[i][1] << "\n";
    }
    schedule_.wrote(sim.steps());
  }

  OutputDef def_;
  std::unique_ptr<AtomicFile> file_;
  FrameSchedule schedule_;
};

}  // namespace

KeyGroup snapshot_keys() {
  KeyGroup g("Output: extended-XYZ snapshots", "observables/snapshot_xyz.cpp");
  g.keys = {
      Key::text("output.snapshot", "", "extended-XYZ trajectory path (empty = none)")
          .to(&Scene::output, &OutputDef::snapshot),
      frame_interval_key("output.snapshot-every", "snapshot interval", &OutputDef::snapshot_every),
  };
  g.check = [](const Scene& sc) {
    check_frame_interval(sc, "output.snapshot-every", sc.output.snapshot_every);
  };
  return g;
}

std::unique_ptr<Observer> make_snapshots(const Scene& sc) {
  if (sc.output.snapshot.empty()) return nullptr;
  return std::make_unique<Snapshots>(sc.output);
}

ABRODS_STYLE(snapshots,
             Style{Style::Kind::kObserver, "snapshots", 9, snapshot_keys, {}, {}, make_snapshots})

}  // namespace abrods
