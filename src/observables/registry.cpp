#include <string>
#include <tuple>

#include "observables/contact_overlap.h"
#include "observables/observable.h"
#include "observables/observer.h"
#include "observables/plug_exchange.h"
#include "observables/trap_efficiency.h"
#include "observables/trap_flux.h"
#include "observables/trap_order.h"
#include "recorder.h"
#include "sim.h"
#include "style.h"

namespace abrods {

std::unique_ptr<Observable> make_bulk_order();

// The columns of the time series.
std::vector<std::unique_ptr<Observable>> make_observables(const Sim& sim) {
  std::vector<std::unique_ptr<Observable>> out;
  if (sim.trap()) out.push_back(make_trap_efficiency());
  if (sim.trap()) out.push_back(make_trap_order());
  out.push_back(make_bulk_order());
  if (sim.scene().output.overlaps) out.push_back(make_contact_overlap());
  // The outputs that count rods against the trap.
  const std::tuple<bool OutputDef::*, const char*, std::unique_ptr<Observable> (*)(const Sim&)>
      of_trap[] = {{&OutputDef::trap_flux, "trap-flux", make_trap_flux},
                   {&OutputDef::plug_exchange, "plug-exchange", make_plug_exchange}};
  for (const auto& [flag, key, make] : of_trap) {
    if (!(sim.scene().output.*flag)) continue;
    if (!sim.trap())
      throw SceneError(std::string("--output.") + key +
                       " true: the scene has no trap (give --trap.theta)");
    out.push_back(make(sim));
  }
  return out;
}

// The outputs. The time series is always kept (the report and the Python
// module read it; it costs a row per sample) and observes first, so that a
// checkpoint taken at a sample time holds that sample.
std::vector<std::unique_ptr<Observer>> make_observers(const Scene& scene) {
  std::vector<std::unique_ptr<Observer>> out;
  out.push_back(std::make_unique<Recorder>());
  for (const Style& s : styles())
    if (s.make_observer)
      if (auto o = s.make_observer(scene)) out.push_back(std::move(o));
  return out;
}

}  // namespace abrods
