// Checkpoints (output.checkpoint, --resume): see checkpoint.cpp.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "scene.h"

namespace abrods {

class Sim;

// Writes the whole state of `sim` to `path` atomically.
void write_checkpoint(const Sim& sim, const std::string& path);

// The scene a checkpoint was made with; leaves `file` at the saved state,
// for Sim::load_state.
struct CheckpointScene {
  std::string source, ini;
  std::vector<KeySetting> settings;
};
CheckpointScene read_checkpoint_scene(const std::string& path, std::ifstream& file);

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
