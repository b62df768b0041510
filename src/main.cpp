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

struct Interrupted {
  std::string checkpoint;
  std::vector<std::string> kept;  // files written all the same (PNG frames)
};

void report_progress(const abrods::Sim& sim, double duration, double wall) {
  const double done = duration > 0 ? sim.time() / duration : 1.0;
  const double done_here =
      duration > 0 && sim.steps() > 0 ? double(sim.steps_run()) / double(sim.steps()) * done : done;
  const double left = done_here > 0 ? wall * (1.0 - done) / done_here : 0.0;
  std::fprintf(stderr, "\r  t = %.1f / %.1f s  (%4.1f %%)  %.2f M rod-steps/s  %.0f s left   ",
               sim.time(), duration, 100.0 * done,
               double(sim.steps_run()) * double(sim.rods().size()) / std::max(wall, 1e-9) / 1e6,
               left);
}

void check_finite(const abrods::Sim& sim) {
  const abrods::Rods& rods = sim.rods();
  for (size_t i = 0; i < rods.size(); ++i) {
    const abrods::Vec2d c = rods.position[i];
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(rods.angle[i]))
      throw std::runtime_error("numerical failure: a rod's position became non-finite");
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto scene = abrods::parse_scene(argc, argv);
    if (!scene) return 0;
    if (!scene->export_lammps.empty()) {
      const auto n = abrods::export_lammps(*scene, scene->export_lammps);
      std::cout << "abrods: wrote " << scene->export_lammps
                << "/in.abrods and data.abrods: " << n.rods << " rods as " << n.beads << " beads, "
                << n.wall_beads << " frozen wall beads\n";
      return 0;
    }
    std::string note;
    const long steps = abrods::steps_in("--duration", scene->duration, scene->dt, note);
    if (!note.empty()) std::cerr << "abrods: " << note << "\n";
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    abrods::Sim sim(*scene);
    const bool progress = !scene->output.quiet && ::isatty(STDERR_FILENO);
    const long total = steps - sim.steps();
    if (total < 0)
      throw abrods::SceneError("--duration " + abrods::number_text(scene->duration) +
                               " s: the checkpoint is at " + abrods::number_text(sim.time()) +
                               " s already; give a longer duration");
    const auto t0 = std::chrono::steady_clock::now();
    auto wall = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    double next_report = 0.5;
    for (long k = 0; k < total; ++k) {
      sim.step();
      if (g_stop) {
        auto kept = sim.interrupt();
        throw Interrupted{scene->output.checkpoint, std::move(kept)};
      }
      if (progress && (k & 63) == 0 && wall() > next_report) {
        report_progress(sim, scene->duration, wall());
        next_report = wall() + 0.5;
      }
    }
    if (progress) std::fprintf(stderr, "\r%*s\r", 79, "");
    check_finite(sim);
    sim.finish();
    return 0;
  } catch (const abrods::SceneError& e) {
    std::cerr << "abrods: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "abrods: " << e.what() << "\n";
    return 2;
  } catch (const Interrupted& i) {
    std::cerr << "\nabrods: interrupted; ";
    if (i.checkpoint.empty())
      std::cerr << "no checkpoint";
    else
      std::cerr << "wrote the checkpoint " << i.checkpoint << " (abrods --resume " << i.checkpoint
                << " continues the run)";
    if (!i.kept.empty())
      std::cerr << "; kept the " << i.kept.size() << " PNG frames written (" << i.kept.front()
                << (i.kept.size() > 1 ? " to " + i.kept.back() : "") << ")";
    std::cerr << "; no other output files were written\n";
    return 130;
  } catch (const std::exception& e) {
    std::cerr << "abrods: " << e.what() << "\n";
    return 1;
  }
}
