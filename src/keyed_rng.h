// Random numbers keyed by (run seed, effect, rod id, step), as HOOMD-blue
// does: a counter-based generator (Philox4x32-10, Random123) maps the key and
// a counter to random bits with no state carried between draws. So a rod's
// noise at a step depends on nothing else: not on the order rods are visited
// in, not on threads, not on which other effects or rods exist; and a run
// resumed at step n draws exactly what the uninterrupted run drew.
#pragma once

#include <Random123/philox.h>

#include <cmath>
#include <cstdint>
#include <string_view>

namespace abrods {

class KeyedRng {
 public:
  // A stream for one user (an effect), for the run's seed.
  static uint64_t stream_key(uint64_t seed, std::string_view name) {
    uint64_t h = 1469598103934665603ULL;  // FNV-1a of the name
    for (char c : name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    uint64_t x = seed ^ h;
    return splitmix64(x);
  }

  // The draws of rod `rod` at step `step` from the stream `key`.
  KeyedRng(uint64_t key, uint32_t rod, uint64_t step) {
    key_ = {{uint32_t(key), uint32_t(key >> 32)}};
    ctr_ = {{rod, uint32_t(step), uint32_t(step >> 32), 0u}};
  }

  uint32_t next_u32() {
    if (used_ == 4) refill();
    return block_.v[used_++];
  }
  // Uniform on [0, 1) with 53 random bits.
  double uniform() {
    const uint64_t hi = next_u32(), lo = next_u32();
    return double(((hi << 32) | lo) >> 11) * 0x1.0p-53;
  }
  // Standard normal (Box-Muller; the spare deviate is kept).
  double normal() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    const double u = 1.0 - uniform();  // (0, 1]: the log is finite
    const double r = std::sqrt(-2.0 * std::log(u));
    const double phi = 2.0 * 3.14159265358979323846 * uniform();
    spare_ = r * std::sin(phi);
    have_spare_ = true;
    return r * std::cos(phi);
  }

 private:
  static uint64_t splitmix64(uint64_t& x) {
    uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  void refill() {
    block_ = r123::Philox4x32()(ctr_, key_);
    ++ctr_.v[3];
    used_ = 0;
  }

  r123::Philox4x32::key_type key_;
  r123::Philox4x32::ctr_type ctr_;
  r123::Philox4x32::ctr_type block_{};
  int used_ = 4;
  double spare_ = 0.0;
  bool have_spare_ = false;
};

}  // namespace abrods
