// A checkpoint file's parts, for tests that read or rewrite one as another
// build would (the format: observables/checkpoint.h).
#pragma once

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <string>

namespace abrods::testing {

inline constexpr size_t kTrailer = 2 * sizeof(uint64_t) + sizeof(uint32_t);

// Where the recorded scene starts: after the magic line and the byte-order mark.
inline size_t scene_start(const std::string& f) { return f.find('\n') + 1 + sizeof(uint32_t); }

inline uint64_t u64_at(const std::string& f, size_t at) {
  uint64_t n = 0;
  std::memcpy(&n, f.data() + at, sizeof n);
  return n;
}

// Everything the trailer's checksum covers.
inline std::string body_of(const std::string& f) { return f.substr(0, f.size() - kTrailer); }
inline uint64_t layout_of(const std::string& f) { return u64_at(f, f.size() - kTrailer); }

// A body with the trailer a build would write for it.
inline std::string with_trailer(const std::string& body, uint64_t layout) {
  const uint64_t length = body.size();
  const auto crc = uint32_t(
      crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(body.data()), uInt(body.size())));
  std::string f = body;
  f.append(reinterpret_cast<const char*>(&layout), sizeof layout);
  f.append(reinterpret_cast<const char*>(&length), sizeof length);
  f.append(reinterpret_cast<const char*>(&crc), sizeof crc);
  return f;
}

// Where the saved state starts: after source, INI text and settings.
inline size_t state_start(const std::string& f) {
  size_t at = scene_start(f);
  auto skip_string = [&] { at += sizeof(uint64_t) + u64_at(f, at); };
  skip_string();
  skip_string();
  const uint64_t settings = u64_at(f, at);
  at += sizeof settings;
  for (uint64_t k = 0; k < 2 * settings; ++k) skip_string();
  return at;
}

}  // namespace abrods::testing
