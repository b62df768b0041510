// Checkpoints: the whole state of a run, written atomically every
// output.checkpoint-every seconds and when the run is stopped by SIGINT or
// SIGTERM, so that `abrods --resume FILE` continues it. A checkpoint holds
// the scene as given (INI text and settings), the step count, every rod's
// state, each effect's per-rod state and each observer's record so far (the
// time series, the observables' last positions).
//
// Box2D's internal state (contact pairs, warm-starting impulses, islands)
// cannot be saved. So that a resumed run continues exactly, the running
// simulation rebuilds its engine from the saved rods' state right after each
// checkpoint, as the resumed one does: a run with checkpoints every S seconds
// and a run resumed from any of them reach bit-identical states, while a run
// without checkpoints follows a (statistically equivalent) other trajectory.
#include "observables/checkpoint.h"

#include <algorithm>
#include <fstream>

#include "atomic_file.h"
#include "checkpoint_io.h"
#include "keys/catalog.h"
#include "observables/frame_schedule.h"
#include "sim.h"

namespace abrods {
namespace {

constexpr char kMagic[] = "abrods checkpoint 1\n";

class Checkpoint : public Observer {
 public:
  explicit Checkpoint(const OutputDef& o) : path_(o.checkpoint), every_(o.checkpoint_every) {}
  const char* name() const override { return "checkpoint"; }
  void start(const Sim& sim) override { schedule_.start(every_, sim.dt()); }
  bool due(long step) const override { return schedule_.due(step); }
  void observe(const Sim& sim) override { write_checkpoint(sim, path_); }
  bool restarts_engine() const override { return true; }
  void interrupted(const Sim& sim) override { write_checkpoint(sim, path_); }
  // The end state too, so that a finished run can be continued.
  void finish(const Sim& sim) override { write_checkpoint(sim, path_); }

 private:
  std::string path_;
  double every_;
  FrameSchedule schedule_;
};

}  // namespace

bool records_key(const std::vector<KeySetting>& settings, const char* key) {
  return std::any_of(settings.begin(), settings.end(),
                     [key](const KeySetting& s) { return s.key == key; });
}

void write_checkpoint(const Sim& sim, const std::string& path) {
  AtomicFile f(path);
  CheckpointOut out(f.out());
  f.out().write(kMagic, sizeof kMagic - 1);
  const Scene& sc = sim.scene();
  out.put(sc.source);
  out.put(sc.ini_text);
  // The late keys are written resolved (as --print-scene shows them), so that
  // a build with other defaults resumes the run as it was made.
  std::vector<KeySetting> settings = sc.settings;
  for (const LateKey& k : kLateKeys)
    if (!records_key(settings, k.key))
      settings.push_back({k.key, find_scene_key(k.key)->text_of(sc)});
  out.put(uint64_t(settings.size()));
  for (const auto& s : settings) {
    out.put(s.key);
    out.put(s.value);
  }
  sim.save_state(out);
  f.commit();
}

CheckpointScene read_checkpoint_scene(const std::string& path, std::ifstream& file) {
  file.open(path, std::ios::binary);
  if (!file) scene_fail("--resume " + path + ": cannot open the checkpoint");
  std::string magic(sizeof kMagic - 1, '\0');
  file.read(magic.data(), std::streamsize(magic.size()));
  CheckpointIn in(file, path);
  if (!file || magic != kMagic) in.fail("it does not start as one");
  CheckpointScene c;
  in.get(c.source);
  in.get(c.ini);
  c.settings.resize(in.size(1 << 20));
  for (auto& s : c.settings) {
    in.get(s.key);
    in.get(s.value);
  }
  return c;
}

KeyGroup checkpoint_keys() {
  KeyGroup g("Output: checkpoints", "observables/checkpoint.cpp");
  g.keys = {
      Key::text("output.checkpoint", "",
                "checkpoint path: the whole state, for --resume; written every "
                "checkpoint-every, at the end, and on SIGINT or SIGTERM (empty = none)")
          .to(&Scene::output, &OutputDef::checkpoint),
      Key::number("output.checkpoint-every", "s", "0",
                  "checkpoint interval; after each one the engine is rebuilt from the saved "
                  "state, so that a resumed run continues exactly")
          .range(0, 1e7)
          .note("0 = only when interrupted; else >= dt")
          .to(&Scene::output, &OutputDef::checkpoint_every),
  };
  g.check = [](const Scene& sc) {
    check_frame_interval(sc, "output.checkpoint-every", sc.output.checkpoint_every);
    if (sc.output.checkpoint_every > 0.0 && sc.output.checkpoint.empty())
      scene_fail("--output.checkpoint-every needs --output.checkpoint FILE");
  };
  return g;
}

std::unique_ptr<Observer> make_checkpoint(const Scene& sc) {
  if (sc.output.checkpoint.empty()) return nullptr;
  return std::make_unique<Checkpoint>(sc.output);
}

}  // namespace abrods
