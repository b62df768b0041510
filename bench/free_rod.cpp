// bench-free-rod: a free active Brownian rod against the exact results.
//
// Runs the given scene (meant to be dilute: rods that never meet) and, at the
// lag times --bench.lags (comma-separated seconds, multiples of dt), averages
// over rods and over time origins every --bench.origin-every seconds
//   MSD(t)        vs 2 v^2 tau^2 (t/tau - 1 + exp(-t/tau)) + 4 D t
//   <cos(da(t))>  vs exp(-t/tau)
// Prints one CSV row per lag (header first): lag_s, msd, msd_exact, msd_se,
// corr, corr_exact, corr_se, wall_s, rod_steps. The standard errors treat
// rods as independent (origins of one rod are not), so they are a floor.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <vector>

#include "bench_args.h"
#include "sim.h"
#include "units.h"

namespace {

struct Sample {
  abrods::Vec2d r;
  double a;
};

std::vector<double> parse_list(const std::string& s) {
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::atof(item.c_str()));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto args = abrods::bench::parse_args(argc, argv);
    const std::vector<double> lags = parse_list(args.str("lags", "0.04,0.08,0.16,0.32,0.64"));
    abrods::Sim sim(args.scene);
    const double dt = sim.dt();
    const auto& sp = sim.species().at(0);
    const double v = abrods::units::to_cm(sp.v), dr = sp.rot_diff;
    const double d = abrods::units::area_to_cm2(sp.trans_diff);
    const long origin_every = std::lround(args.num("origin-every", 0.5) / dt);
    std::vector<long> lag_steps;
    lag_steps.reserve(lags.size());
    for (double t : lags) lag_steps.push_back(std::lround(t / dt));
    const long span = lag_steps.back();
    const long total = std::lround(sim.scene().duration / dt);
    const size_t n = sim.rods().size();

    // Sums per lag of the per-rod observables, and of their squares.
    std::vector<double> m1(lags.size()), m2(lags.size()), c1(lags.size()), c2(lags.size());
    std::vector<long> count(lags.size());
    std::vector<std::vector<Sample>> origins;  // one ring entry per live origin
    std::vector<long> origin_step;
    auto state = [&] {
      std::vector<Sample> s(n);
      for (size_t i = 0; i < n; ++i) s[i] = {sim.unwrapped_position(int(i)), sim.rods().angle[i]};
      return s;
    };
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k <= total; ++k) {
      if (k % origin_every == 0 && k + span <= total) {
        origins.push_back(state());
        origin_step.push_back(k);
      }
      for (size_t o = 0; o < origins.size(); ++o) {
        for (size_t l = 0; l < lags.size(); ++l) {
          if (k - origin_step[o] != lag_steps[l]) continue;
          const auto now = state();
          for (size_t i = 0; i < n; ++i) {
            const double dx = abrods::units::to_cm(now[i].r.x - origins[o][i].r.x);
            const double dy = abrods::units::to_cm(now[i].r.y - origins[o][i].r.y);
            const double msd = dx * dx + dy * dy, c = std::cos(now[i].a - origins[o][i].a);
            m1[l] += msd;
            m2[l] += msd * msd;
            c1[l] += c;
            c2[l] += c * c;
            ++count[l];
          }
        }
      }
      if (k < total) sim.step();
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::puts("lag_s,msd,msd_exact,msd_se,corr,corr_exact,corr_se,wall_s,rod_steps");
    for (size_t l = 0; l < lags.size(); ++l) {
      const double t = double(lag_steps[l]) * dt, c = double(count[l]);
      const double tau = dr > 0 ? 1.0 / dr : INFINITY;
      const double msd_exact =
          (std::isfinite(tau) ? 2 * v * v * tau * tau * (t / tau - 1 + std::exp(-t / tau))
                              : v * v * t * t) +
          4 * d * t;
      const double corr_exact = std::exp(-dr * t);
      const double mm = m1[l] / c, cm = c1[l] / c;
      // Independent rods: n of them, each the mean of its origins.
      const double nrods = double(n);
      std::printf("%.6g,%.8g,%.8g,%.3g,%.8g,%.8g,%.3g,%.4f,%.0f\n", t, mm, msd_exact,
                  std::sqrt(std::max(0.0, m2[l] / c - mm * mm) / nrods), cm, corr_exact,
                  std::sqrt(std::max(0.0, c2[l] / c - cm * cm) / nrods), wall,
                  double(total) * nrods);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench-free-rod: " << e.what() << "\n";
    return 2;
  }
}
