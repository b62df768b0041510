// An output file that appears complete or not at all: written to a temporary
// file beside the target and renamed onto it by commit(). Destroyed without
// commit() (an error, an interrupted run), it removes the temporary file.
//
// A symlink is followed: its target is written atomically and the link kept.
// A path that is not a regular file (/dev/stdout, /dev/null, a FIFO) is
// written in place: a device is never replaced by a file (output_path.h).
#pragma once

#include <fstream>
#include <string>

namespace abrods {

class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);  // throws std::runtime_error naming the path
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& out() { return out_; }
  void commit();  // throws std::runtime_error if writing failed
  const std::string& path() const { return path_; }

 private:
  std::string path_, target_, tmp_;  // tmp_ empty: written in place
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace abrods
