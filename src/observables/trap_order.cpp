#include "observables/trap_order.h"

#include <cmath>
#include <complex>
#include <vector>

#include "sim.h"
#include "units.h"

namespace abrods {
namespace {

using Phasor = std::complex<double>;

// The spacings tried for the layers, as multiples of the rod length.
constexpr double kSpacingLo = 0.8, kSpacingHi = 1.2;
constexpr int kSpacings = 41;

struct TrapRod {
  Vec2d p;  // relative to the apex
  double angle;
  double length;
  int side;  // +1 or -1: which side of the bisector
};

double director(const std::vector<TrapRod>& rods, int side, int* n) {
  Phasor q = 0.0;
  *n = 0;
  for (const auto& r : rods)
    if (side == 0 || r.side == side) {
      q += std::polar(1.0, 2.0 * r.angle);
      ++*n;
    }
  return 0.5 * std::arg(q);
}

class TrapOrderSeries : public Observable {
 public:
  std::vector<std::string> columns(const Sim&) const override {
    return {"trap_nematic[1]", "trap_smectic[1]", "trap_tilt[deg]"};
  }
  std::vector<std::optional<double>> placeholders(const Sim&) const override {
    return {std::nullopt, std::nullopt, -1.0};  // the tilt: a half holds too few rods
  }
  void sample(const Sim& sim, double, std::vector<double>& out) override {
    const TrapOrder o = measure_trap_order(sim);
    out.push_back(o.nematic);
    out.push_back(o.smectic);
    out.push_back(o.tilt_deg);
  }
};

}  // namespace

TrapOrder measure_trap_order(const Sim& sim) {
  TrapOrder o;
  if (!sim.trap()) return o;
  const TrapGeometry& trap = *sim.trap();
  std::vector<TrapRod> in;
  const Rods& rods = sim.rods();
  for (size_t i = 0; i < rods.size(); ++i) {
    const Vec2d c = rods.position[i];
    if (!trap.contains(c)) continue;
    const Vec2d p = c - trap.apex;
    const double cross = trap.axis.x * p.y - trap.axis.y * p.x;
    in.push_back({p, rods.angle[i], sim.shape_of(int(i)).length, cross >= 0.0 ? 1 : -1});
  }
  o.rods = int(in.size());
  if (o.rods < TrapOrder::kMinRods) return o;

  Phasor q = 0.0;
  double length = 0.0;
  for (const auto& r : in) {
    q += std::polar(1.0, 2.0 * r.angle);
    length += r.length;
  }
  o.nematic = std::abs(q) / o.rods;
  length /= o.rods;
  int n = 0;
  const double psi = director(in, 0, &n);
  const double nx = std::cos(psi), ny = std::sin(psi);
  for (int k = 0; k < kSpacings; ++k) {
    const double d = length * (kSpacingLo + (kSpacingHi - kSpacingLo) * k / (kSpacings - 1));
    Phasor m = 0.0;
    for (const auto& r : in) m += std::polar(1.0, 2.0 * units::kPi * (r.p.x * nx + r.p.y * ny) / d);
    const double v = std::abs(m) / o.rods;
    if (v > o.smectic) {
      o.smectic = v;
      o.spacing = d;
    }
  }

  int n_up = 0, n_down = 0;
  const double up = director(in, 1, &n_up), down = director(in, -1, &n_down);
  if (n_up >= TrapOrder::kMinRods && n_down >= TrapOrder::kMinRods)
    o.tilt_deg = units::rad_to_deg(std::fabs(std::remainder(up - down, units::kPi)));
  return o;
}

std::unique_ptr<Observable> make_trap_order() { return std::make_unique<TrapOrderSeries>(); }

}  // namespace abrods
