// An output file that appears complete or not at all: written to a temporary
// file beside the target and renamed onto it by commit(). Destroyed without
// commit() (an error, an interrupted run), it removes the temporary file.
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
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace abrods
