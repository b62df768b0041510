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

// Written resolved into every checkpoint (its default came after the first
// checkpoints): a checkpoint without it predates it, and resumes with it off.
inline constexpr const char* kTurnSweepKey = "engine.turn-sweep";
// Whether `settings` (a scene's, or a checkpoint's) name engine.turn-sweep.
bool records_turn_sweep(const std::vector<KeySetting>& settings);

}  // namespace abrods
