// Checkpoints: the whole state of a run, written atomically by Sim on its
// checkpoint trigger (every output.checkpoint-every seconds, at the end, and
// when the run is stopped by SIGINT or SIGTERM), so that `abrods --resume
// FILE` continues it. A checkpoint holds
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

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include "atomic_file.h"
#include "checkpoint_io.h"
#include "keys/catalog.h"
#include "observables/frame_schedule.h"
#include "sim.h"

namespace abrods {
namespace {

constexpr char kMagic[] = "abrods checkpoint 2\n";
constexpr char kMagicV1[] = "abrods checkpoint 1\n";
// Read back as another value on a machine of the other byte order.
constexpr uint32_t kByteOrder = 0x01020304;

uint32_t crc32_of(const char* data, size_t n) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes lengths as uInt: feed a large state in pieces.
  for (size_t done = 0; done < n;) {
    const size_t piece = std::min<size_t>(n - done, size_t(1) << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data + done), uInt(piece));
    done += piece;
  }
  return uint32_t(crc);
}

}  // namespace

bool records_key(const std::vector<KeySetting>& settings, const char* key) {
  return std::any_of(settings.begin(), settings.end(),
                     [key](const KeySetting& s) { return s.key == key; });
}

void write_checkpoint(const Sim& sim, const std::string& path) {
  // Made whole in memory first: its checksum covers every byte before it.
  std::ostringstream body(std::ios::binary);
  body.write(kMagic, sizeof kMagic - 1);
  CheckpointOut head(body);
  head.put(kByteOrder);
  const Scene& sc = sim.scene();
  head.put(sc.source);
  head.put(sc.ini_text);
  // The late keys are written resolved (as --print-scene shows them), so that
  // a build with other defaults resumes the run as it was made.
  std::vector<KeySetting> settings = sc.settings;
  for (const LateKey& k : kLateKeys)
    if (!records_key(settings, k.key))
      settings.push_back({k.key, find_scene_key(k.key)->text_of(sc)});
  head.put(uint64_t(settings.size()));
  for (const auto& s : settings) {
    head.put(s.key);
    head.put(s.value);
  }
  CheckpointOut state(body);
  sim.save_state(state);
  const std::string bytes = body.str();
  AtomicFile f(path);
  f.out().write(bytes.data(), std::streamsize(bytes.size()));
  CheckpointOut trailer(f.out());
  trailer.put(state.layout());
  trailer.put(uint64_t(bytes.size()));
  trailer.put(crc32_of(bytes.data(), bytes.size()));
  f.commit();
}

CheckpointScene read_checkpoint_scene(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) scene_fail("--resume " + path + ": cannot open the checkpoint");
  std::ostringstream whole(std::ios::binary);
  whole << file.rdbuf();
  std::string bytes = whole.str();
  CheckpointScene c;
  c.state = std::make_shared<std::istringstream>(std::string(), std::ios::binary);
  CheckpointIn in(*c.state, path);
  const std::string magic(kMagic, sizeof kMagic - 1), old(kMagicV1, sizeof kMagicV1 - 1);
  if (bytes.compare(0, old.size(), old) == 0) {
    // Written before checkpoints carried a checksum: read as it was written.
    std::cerr << "abrods: --resume " << path
              << ": a checkpoint of format 1, without a checksum; resumed unverified\n";
    bytes.erase(0, old.size());
  } else {
    if (bytes.compare(0, magic.size(), magic) != 0) in.fail("it does not start as one");
    constexpr size_t kTrailer = 2 * sizeof(uint64_t) + sizeof(uint32_t);
    if (bytes.size() < magic.size() + kTrailer) in.fail("it is truncated");
    const size_t length = bytes.size() - kTrailer;
    uint64_t layout = 0, recorded_length = 0;
    uint32_t crc = 0;
    std::memcpy(&layout, bytes.data() + length, sizeof layout);
    std::memcpy(&recorded_length, bytes.data() + length + 8, sizeof recorded_length);
    std::memcpy(&crc, bytes.data() + length + 16, sizeof crc);
    if (recorded_length != length || crc != crc32_of(bytes.data(), length))
      in.fail("its checksum does not match: it is damaged or truncated");
    c.layout = layout;
    bytes.resize(length);
    bytes.erase(0, magic.size());
  }
  c.state->str(bytes);
  if (c.layout) {
    if (in.get<uint32_t>() != kByteOrder)
      in.fail("it was written on a machine of another byte order");
  }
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

}  // namespace abrods
