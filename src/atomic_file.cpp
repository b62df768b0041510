#include "atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "output_path.h"

namespace abrods {

AtomicFile::AtomicFile(const std::string& path) : path_(path), target_(output_target(path)) {
  if (!written_in_place(target_)) tmp_ = target_ + ".tmp." + std::to_string(::getpid());
  out_.open(tmp_.empty() ? target_ : tmp_, std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error(path_ + ": cannot write (does its directory exist?)");
  out_.precision(9);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    if (!tmp_.empty()) std::remove(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = bool(out_);
  out_.close();
  if (!ok || (!tmp_.empty() && std::rename(tmp_.c_str(), target_.c_str()) != 0)) {
    if (!tmp_.empty()) std::remove(tmp_.c_str());
    throw std::runtime_error(path_ + ": writing failed (disk full or not writable?)");
  }
  committed_ = true;
}

}  // namespace abrods
