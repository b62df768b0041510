// The report printed at the end of a run (output.report, on by default; the
// Python module turns it off): what ran and how fast, the contacts' overlap at
// the final poses, and eta's mean and spread over the averaging window (or
// the polar order without a trap).
#include <chrono>
#include <iostream>

#include "keys/catalog.h"
#include "observables/contact_overlap.h"
#include "observables/observer.h"
#include "recorder.h"
#include "sim.h"
#include "style.h"
#include "units.h"

namespace abrods {
namespace {

class Report : public Observer {
 public:
  const char* name() const override { return "report"; }
  void start(const Sim&) override { started_ = std::chrono::steady_clock::now(); }
  const Trigger& trigger() const override { return trigger_; }
  bool to_lammps(LammpsDeck&) const override { return true; }  // LAMMPS' log stands in
  void observe(const Sim&) override {}
  void finish(const Sim& sim) override {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    const auto& sc = sim.scene();
    std::ostream& out = std::cout;
    out << "abrods: " << sim.rods().size() << " rods (";
    for (size_t s = 0; s < sim.species().size(); ++s)
      out << (s ? ", " : "") << sim.species()[s].def.name << " " << sim.species()[s].count;
    out << "), " << sim.box().type() << " box";
    if (sc.trap.enabled) out << ", trap " << sc.trap.theta_deg << " deg";
    out << "; " << sim.time() << " s simulated in " << wall << " s ("
        << double(sim.steps_run()) * double(sim.rods().size()) / std::max(wall, 1e-9) / 1e6
        << " M rod-steps/s)\n";
    if (sim.largest_split() > 1)
      out << "turn-sweep " << sc.turn_sweep
          << " cm: " << double(sim.engine_steps_run()) / double(std::max(1L, sim.steps_run()))
          << " Box2D steps per step (this process), at most " << sim.largest_split() << "\n";
    const OverlapStats o = measure_overlaps(sim);
    if (!o.depths.empty())
      out << "contacts: " << o.depths.size() << " touching points, overlap median "
          << units::to_cm(o.quantile(0.5)) << " cm, 90% " << units::to_cm(o.quantile(0.9))
          << " cm, max " << units::to_cm(o.quantile(1.0)) << " cm (rod-rod "
          << units::to_cm(o.rod_rod_max) << " cm, rod-trap/wall " << units::to_cm(o.fixed_max)
          << " cm)\n";
    const Recorder& rec = sim.recorder();
    const double from = sim.time() * (1.0 - sc.output.average_last);
    const int eta = rec.column("eta");
    // No sample in the window is no measurement: a mean of 0 would read as an empty trap.
    const int probe = eta >= 0 ? eta : rec.column("polar_order");
    if (rec.stats(probe, from).samples == 0) {
      out << (eta >= 0 ? "eta" : "polar order") << ": no samples over t >= " << from
          << " s (output.sample-every " << sc.output.sample_every
          << " s; lengthen --duration or sample more often)\n";
    } else if (eta >= 0) {
      const auto st = rec.stats(eta, from);
      out << "eta = " << st.mean << " +- " << st.std << " (mean +- std over t >= " << from << " s, "
          << st.samples << " samples); at rest in the trap:";
      for (const auto& s : sim.species())
        out << " " << s.def.name << " " << rec.stats(rec.column("n_rest_" + s.def.name), from).mean;
      out << "\n";
    } else {
      const auto st = rec.stats(rec.column("polar_order"), from);
      out << "polar order = " << st.mean << " +- " << st.std << " (no trap in this scene)\n";
    }
  }

 private:
  Trigger trigger_ = Trigger::never().and_at_end();  // printed at the end only
  std::chrono::steady_clock::time_point started_;
};

}  // namespace

KeyGroup report_keys() {
  KeyGroup g("Output: report", "observables/report.cpp");
  g.keys = {
      Key::flag("output.report", "true", "print the run, its contacts' overlap and eta at the end")
          .to(&Scene::output, &OutputDef::report)};
  return g;
}

std::unique_ptr<Observer> make_report(const Scene& sc) {
  if (!sc.output.report) return nullptr;
  return std::make_unique<Report>();
}

ABRODS_STYLE(report, Style{Style::Kind::kObserver, "report", 16, report_keys, {}, {}, make_report})

}  // namespace abrods
