// The rules for output paths (docs/model.md, "Output paths"), checked before
// a run takes its first step so that a run that cannot write its outputs
// exits 2 at once instead of failing after hours:
//  - each path's directory exists and may be written;
//  - an existing file that is not a regular one (a character device or a
//    FIFO: /dev/stdout, /dev/null) is written in place, never replaced; a
//    format that must seek (GSD) refuses one;
//  - a symlink is followed, and its target written atomically;
//  - an existing read-only file (no write bit, even for root) is refused;
//  - no two outputs share a file, and no output is an input (the scene file,
//    the placement file, the checkpoint being resumed, except that a resumed
//    run may write its checkpoints over the one it read).
#pragma once

#include <string>
#include <vector>

namespace abrods {

struct OutputTarget {
  std::string flag;                 // the key that names it, without dashes: "output.timeseries"
  std::string path;                 // a frame pattern's first frame for PNG frames
  bool needs_regular_file = false;  // the format seeks (GSD)
};

struct InputPath {
  std::string flag;  // "config", "placement-file", "resume"
  std::string path;
};

// Throws SceneError naming the flag, the path and the rule it breaks.
void check_output_paths(const std::vector<OutputTarget>& outputs,
                        const std::vector<InputPath>& inputs);

// Where an output named `path` is really written: a symlink's target (a
// relative link read from the link's directory), otherwise `path` itself.
std::string output_target(const std::string& path);

// Whether `path` exists and is not a regular file or a directory (a device,
// a FIFO, a socket): written in place, with no temporary file.
bool written_in_place(const std::string& path);

}  // namespace abrods
