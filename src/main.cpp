// abrods: self-propelled polar rods around a V-shaped trap.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "export_lammps.h"
#include "scene.h"
#include "sim.h"
#include "units.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

struct Interrupted {};

void report_progress(const abrods::Sim& sim, double duration, double wall) {
  const double done = duration > 0 ? sim.time() / duration : 1.0;
  const double left = done > 0 ? wall * (1.0 - done) / done : 0.0;
  std::fprintf(stderr, "\r  t = %.1f / %.1f s  (%4.1f %%)  %.2f M rod-steps/s  %.0f s left   ",
               sim.time(), duration, 100.0 * done,
               double(sim.steps()) * double(sim.rods().size()) / std::max(wall, 1e-9) / 1e6, left);
}

void check_finite(const abrods::Sim& sim) {
  const abrods::Rods& rods = sim.rods();
  for (size_t i = 0; i < rods.size(); ++i) {
    const abrods::Vec2d c = rods.position[i];
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(rods.angle[i]))
      throw std::runtime_error("numerical failure: a rod's position became non-finite");
  }
}

void print_summary(const abrods::Sim& sim, double wall) {
  const auto& sc = sim.scene();
  std::cout << "abrods: " << sim.rods().size() << " rods (";
  for (size_t s = 0; s < sim.species().size(); ++s)
    std::cout << (s ? ", " : "") << sim.species()[s].def.name << " " << sim.species()[s].count;
  std::cout << "), " << sc.box.type << " box";
  if (sc.trap.enabled) std::cout << ", trap " << sc.trap.theta_deg << " deg";
  std::cout << "; " << sim.time() << " s simulated in " << wall << " s ("
            << double(sim.steps()) * double(sim.rods().size()) / std::max(wall, 1e-9) / 1e6
            << " M rod-steps/s)\n";
  const auto depth = sim.overlap_depths();
  if (!depth.empty()) {
    auto q = [&](double f) {
      return abrods::units::to_cm(depth[size_t(f * double(depth.size() - 1))]);
    };
    // The deepest overlap of each kind of pair: rods against rods, and
    // rods against the static trap and walls.
    double rods = 0.0, fixed = 0.0;
    for (const auto& c : sim.contacts()) {
      double& deepest = c.rod_rod ? rods : fixed;
      deepest = std::max(deepest, c.depth);
    }
    std::cout << "contacts: " << depth.size() << " touching points, overlap median " << q(0.5)
              << " cm, 90% " << q(0.9) << " cm, max " << q(1.0) << " cm (rod-rod "
              << abrods::units::to_cm(rods) << " cm, rod-trap/wall " << abrods::units::to_cm(fixed)
              << " cm)\n";
  }
  const auto& rec = sim.recorder();
  const double from = sim.time() * (1.0 - sc.output.average_last);
  const int eta = rec.column("eta");
  if (eta >= 0) {
    const auto st = rec.stats(eta, from);
    std::cout << "eta = " << st.mean << " +- " << st.std << " (mean +- std over t >= " << from
              << " s, " << st.samples << " samples); at rest in the trap:";
    for (const auto& s : sim.species()) {
      const auto n = rec.stats(rec.column("n_rest_" + s.def.name), from);
      std::cout << " " << s.def.name << " " << n.mean;
    }
    std::cout << "\n";
  } else {
    const auto st = rec.stats(rec.column("polar_order"), from);
    std::cout << "polar order = " << st.mean << " +- " << st.std << " (no trap in this scene)\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto scene = abrods::parse_scene(argc, argv);
    if (!scene) return 0;
    if (!scene->export_lammps.empty()) {
      const abrods::Sim placed(*scene);  // the deck starts from abrods' own placement
      const auto n = abrods::export_lammps(placed, scene->export_lammps);
      std::cout << "abrods: wrote " << scene->export_lammps
                << "/in.abrods and data.abrods: " << n.rods << " rods as " << n.beads << " beads, "
                << n.wall_beads << " frozen wall beads\n";
      return 0;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    abrods::Sim sim(*scene);
    const bool progress = !scene->output.quiet && ::isatty(STDERR_FILENO);
    const long total = std::lround(scene->duration / scene->dt);
    const auto t0 = std::chrono::steady_clock::now();
    auto wall = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    double next_report = 0.5;
    for (long k = 0; k < total; ++k) {
      sim.step();
      if (g_stop) throw Interrupted{};
      if (progress && (k & 63) == 0 && wall() > next_report) {
        report_progress(sim, scene->duration, wall());
        next_report = wall() + 0.5;
      }
    }
    if (progress) std::fprintf(stderr, "\r%*s\r", 79, "");
    check_finite(sim);
    sim.finish();
    print_summary(sim, wall());
    if (!scene->output.summary.empty())
      sim.recorder().write_summary_csv(
          scene->output.summary, sim.time() * (1.0 - scene->output.average_last),
          {{"rods", double(sim.rods().size())}, {"time_s", sim.time()}, {"wall_s", wall()}});
    return 0;
  } catch (const abrods::SceneError& e) {
    std::cerr << "abrods: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "abrods: " << e.what() << "\n";
    return 2;
  } catch (const Interrupted&) {
    std::cerr << "\nabrods: interrupted; no output files were written\n";
    return 130;
  } catch (const std::exception& e) {
    std::cerr << "abrods: " << e.what() << "\n";
    return 1;
  }
}
