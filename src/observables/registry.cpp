#include "observables/observable.h"
#include "observables/trap_efficiency.h"
#include "observables/trap_order.h"
#include "sim.h"

namespace abrods {

std::unique_ptr<Observable> make_bulk_order();

std::vector<std::unique_ptr<Observable>> make_observables(const Sim& sim) {
  std::vector<std::unique_ptr<Observable>> out;
  if (sim.trap()) out.push_back(make_trap_efficiency());
  if (sim.trap()) out.push_back(make_trap_order());
  out.push_back(make_bulk_order());
  return out;
}

}  // namespace abrods
