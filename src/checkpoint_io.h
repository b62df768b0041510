// The byte layout of a checkpoint's state: plain values in the machine's own
// representation (a checkpoint resumes on the machine and build that wrote
// it; doubles are kept bit for bit, which text would not guarantee), strings
// and vectors with their length first. Reading past the end, or a file that
// is not a checkpoint, throws SceneError naming the file.
//
// Both sides also fold the size of every value they write or read, in
// order, into a layout signature (FNV-1a): a build whose state differs in
// layout (another effect's record, a wider field) reads another sequence and
// is refused by name, where the checksum alone would pass the intact bytes.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "keys/key.h"

namespace abrods {

class LayoutSignature {
 public:
  void add(uint64_t size, char kind) {
    for (int b = 0; b < 8; ++b) mix(uint8_t(size >> (8 * b)));
    mix(uint8_t(kind));
  }
  uint64_t value() const { return h_; }

 private:
  void mix(uint8_t byte) { h_ = (h_ ^ byte) * 1099511628211ULL; }
  uint64_t h_ = 14695981039346656037ULL;
};

class CheckpointOut {
 public:
  explicit CheckpointOut(std::ostream& out) : out_(out) {}
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>, "a checkpoint holds plain values");
    layout_.add(sizeof v, 'v');
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  uint64_t layout() const { return layout_.value(); }
  void put(const std::string& s) {
    layout_.add(0, 's');
    put(uint64_t(s.size()));
    out_.write(s.data(), std::streamsize(s.size()));
  }
  // Structs are written as their bytes: give them no padding (flags as
  // 8-byte integers beside doubles), so that equal states give equal files.
  template <class T>
  void put(const std::vector<T>& v) {
    put(uint64_t(v.size()));
    for (const T& x : v) put(x);
  }

 private:
  std::ostream& out_;
  LayoutSignature layout_;
};

class CheckpointIn {
 public:
  CheckpointIn(std::istream& in, std::string path) : in_(in), path_(std::move(path)) {}
  template <class T>
  void get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>, "a checkpoint holds plain values");
    layout_.add(sizeof v, 'v');
    in_.read(reinterpret_cast<char*>(&v), sizeof v);
    if (!in_) fail("it ends too early");
  }
  void get(std::string& s) {
    layout_.add(0, 's');
    s.resize(size(1 << 30));
    in_.read(s.data(), std::streamsize(s.size()));
    if (!in_) fail("it ends too early");
  }
  template <class T>
  void get(std::vector<T>& v) {
    v.resize(size(uint64_t(1) << 32));
    for (T& x : v) get(x);
  }
  // Per-rod state: refused unless it has as many entries as `v` has now
  // (the rods of the scene being resumed).
  template <class T>
  void get_same_size(std::vector<T>& v) {
    const size_t n = v.size();
    get(v);
    if (v.size() != n) fail("its rods do not match the scene's");
  }
  template <class T>
  T get() {
    T v;
    get(v);
    return v;
  }
  // A count, refused beyond `limit` (a damaged file must not allocate wildly).
  uint64_t size(uint64_t limit) {
    const auto n = get<uint64_t>();
    if (n > limit) fail("a length in it is implausible");
    return n;
  }
  [[noreturn]] void fail(const std::string& why) const {
    scene_fail("--resume " + path_ + ": not a usable abrods checkpoint (" + why + ")");
  }
  const std::string& path() const { return path_; }
  uint64_t layout() const { return layout_.value(); }
  // Everything was read, in the layout it was written in.
  void expect_end(uint64_t written_layout) {
    if (layout_.value() != written_layout || in_.peek() != std::char_traits<char>::eof())
      fail("its state was written by a build with another layout; resume it with that build");
  }

 private:
  std::istream& in_;
  std::string path_;
  LayoutSignature layout_;
};

}  // namespace abrods
