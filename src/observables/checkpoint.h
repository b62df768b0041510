// Checkpoints (output.checkpoint, --resume): see checkpoint.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "scene.h"

namespace abrods {

class Sim;

// Writes the whole state of `sim` to `path` atomically.
void write_checkpoint(const Sim& sim, const std::string& path);

// The scene a checkpoint was made with, and its saved state (for
// Sim::load_state). The file is read whole and its checksum verified first:
// a damaged or truncated checkpoint is refused (SceneError naming it).
//
// Format 2: the magic line "abrods checkpoint 2", the byte-order mark
// 0x01020304, the scene (source, INI text, settings), the state
// (checkpoint_io.h), then a trailer: the state's layout signature (uint64),
// the length of everything before the trailer (uint64) and zlib's CRC-32 of
// it (uint32). Format 1 (no byte-order mark, no trailer) is still read.
struct CheckpointScene {
  std::string source, ini;
  std::vector<KeySetting> settings;
  std::shared_ptr<std::istringstream> state;  // positioned at the saved state
  std::optional<uint64_t> layout;             // format 1 has none
};
CheckpointScene read_checkpoint_scene(const std::string& path);

// Keys written resolved into every checkpoint, because their defaults came
// after the first checkpoints: a checkpoint without one predates it, and
// resumes with the value that leaves the run as it began.
struct LateKey {
  const char* key;
  const char* before;  // the value that behaves as builds before the key
};
inline constexpr LateKey kLateKeys[] = {{"engine.turn-sweep", "off"},
                                        {"engine.part-substeps", "1"}};
// Whether `settings` (a scene's, or a checkpoint's) name `key`.
bool records_key(const std::vector<KeySetting>& settings, const char* key);

}  // namespace abrods
