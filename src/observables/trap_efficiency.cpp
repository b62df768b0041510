#include "observables/trap_efficiency.h"

#include <cmath>

#include "observables/displacement.h"
#include "sim.h"

namespace abrods {
namespace {

class TrapEfficiency : public Observable {
 public:
  std::vector<std::string> columns(const Sim& sim) const override {
    std::vector<std::string> c{"eta[1]"};
    for (const auto& s : sim.species()) c.push_back("n_trap_" + s.def.name + "[rods]");
    for (const auto& s : sim.species()) c.push_back("n_rest_" + s.def.name + "[rods]");
    return c;
  }

  void start(const Sim& sim) override { track_.remember(sim); }
  void save(CheckpointOut& out) const override { track_.save(out); }
  void load(CheckpointIn& in) override { track_.load(in); }

  void sample(const Sim& sim, double interval, std::vector<double>& out) override {
    const TrapGeometry& trap = *sim.trap();
    const size_t ns = sim.species().size();
    std::vector<double> in(ns, 0.0), rest(ns, 0.0);
    const auto& rods = sim.rods();
    for (size_t i = 0; i < rods.size(); ++i) {
      if (!trap.contains(rods.position[i])) continue;
      in[size_t(rods.species[i])] += 1.0;
      if (trap.at_rest(rods.position[i], track_.speed(sim, i, interval)))
        rest[size_t(rods.species[i])] += 1.0;
    }
    double covered = 0.0;
    for (size_t s = 0; s < ns; ++s) covered += rest[s] * sim.species()[s].shape.area;
    out.push_back(covered / trap.area);
    out.insert(out.end(), in.begin(), in.end());
    out.insert(out.end(), rest.begin(), rest.end());
    track_.remember(sim);
  }

 private:
  DisplacementTracker track_;
};

}  // namespace

std::unique_ptr<Observable> make_trap_efficiency() { return std::make_unique<TrapEfficiency>(); }

}  // namespace abrods
