#include "output_path.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>

#include "keys/key.h"

namespace abrods {
namespace fs = std::filesystem;

namespace {

// No write bit for anyone: read-only as its owner meant it, even to root,
// whom access(2) would let through.
bool no_write_bit(const fs::file_status& st) {
  const auto w = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
  return (st.permissions() & w) == fs::perms::none;
}

std::string canonical_text(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? path : p.lexically_normal().string();
}

const char* input_name(const std::string& flag) {
  if (flag == "config") return "scene file";
  if (flag == "resume") return "checkpoint being resumed";
  if (flag == "placement-file") return "placement file";
  return "input";
}

}  // namespace

std::string output_target(const std::string& path) {
  // A device or FIFO, however reached (/dev/stdout is a chain of links into
  // /proc), is written through the path as given.
  if (written_in_place(path)) return path;
  fs::path p = path;
  std::error_code ec;
  // Followed by hand, so that a dangling link still names where it points.
  for (int hop = 0; hop < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hop) {
    const fs::path t = fs::read_symlink(p, ec);
    if (ec) break;
    p = t.is_absolute() ? t : p.parent_path() / t;
  }
  return p.string();
}

bool written_in_place(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  return !ec && fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st);
}

void check_output_paths(const std::vector<OutputTarget>& outputs,
                        const std::vector<InputPath>& inputs) {
  std::map<std::string, const OutputTarget*> files;  // canonical path -> output
  std::vector<std::string> read;                     // each input's canonical path
  read.reserve(inputs.size());
  for (const InputPath& in : inputs)
    read.push_back(in.path.empty() ? std::string() : canonical_text(output_target(in.path)));
  for (const OutputTarget& o : outputs) {
    if (o.path.empty()) continue;
    const std::string name = "--" + o.flag + " " + shown_value(o.path);
    const std::string target = output_target(o.path);
    std::error_code ec;
    const fs::file_status st = fs::status(target, ec);
    if (fs::exists(st)) {
      if (fs::is_directory(st)) scene_fail(name + ": is a directory; give a file path");
      if (!fs::is_regular_file(st)) {
        if (o.needs_regular_file)
          scene_fail(name +
                     ": is not a regular file (a device or a FIFO), and this format "
                     "seeks in its file; give a file path");
        if (::access(target.c_str(), W_OK) != 0)
          scene_fail(name + ": cannot be written (" + std::strerror(errno) + ")");
        continue;  // written in place: neither replaced nor a file of the run's own
      }
      if (no_write_bit(st))
        scene_fail(name +
                   ": is read-only; abrods does not replace it (make it writable or "
                   "choose another path)");
    }
    const fs::path parent = fs::path(target).parent_path();
    const std::string dir = parent.empty() ? "." : parent.string();
    const fs::file_status ds = fs::status(dir, ec);
    const auto refuse = [&](const char* before, const char* after) {
      std::string m = name;
      m.append(before).append(dir).append(after);
      scene_fail(m);
    };
    if (!fs::exists(ds)) refuse(": its directory ", " does not exist");
    if (!fs::is_directory(ds)) refuse(": ", " is not a directory");
    if (no_write_bit(ds) || ::access(dir.c_str(), W_OK | X_OK) != 0)
      refuse(": its directory ", " is not writable");

    const std::string canonical = canonical_text(target);
    const auto [it, fresh] = files.emplace(canonical, &o);
    if (!fresh)
      scene_fail("--" + it->second->flag + " " + shown_value(it->second->path) + " and " + name +
                 " are the same file (" + shown_value(canonical) +
                 "): give each output its own path");
    for (size_t k = 0; k < inputs.size(); ++k) {
      const InputPath& in = inputs[k];
      if (in.path.empty() || read[k] != canonical) continue;
      // Continuing a run's checkpoint in place: the state was read whole
      // before the first step, and each new checkpoint replaces it atomically.
      if (o.flag == "output.checkpoint" && in.flag == "resume") continue;
      scene_fail(name + ": is the " + input_name(in.flag) + " this run reads (--" + in.flag +
                 "); abrods does not write over its inputs");
    }
  }
}

}  // namespace abrods
