#include "observables/trap_flux.h"

#include <cstdint>

#include "keys/catalog.h"
#include "observables/displacement.h"
#include "sim.h"

namespace abrods {
namespace {

constexpr double kNotMeasured = -1.0;

class TrapFlux : public Observable {
 public:
  std::vector<std::string> columns(const Sim& sim) const override {
    std::vector<std::string> c;
    for (const char* what : {"entered_", "left_", "joined_", "released_"})
      for (const auto& s : sim.species()) c.push_back(what + s.def.name + "[rods]");
    return c;
  }

  std::vector<std::optional<double>> placeholders(const Sim& sim) const override {
    const size_t ns = sim.species().size();
    std::vector<std::optional<double>> p(2 * ns);
    p.resize(4 * ns, kNotMeasured);
    return p;
  }

  void start(const Sim& sim) override {
    const auto& rods = sim.rods();
    inside_.assign(rods.size(), 0);
    for (size_t i = 0; i < rods.size(); ++i) inside_[i] = sim.trap()->contains(rods.position[i]);
    resting_.assign(rods.size(), 0);
    rest_known_ = 0;
    track_.remember(sim);
  }

  void sample(const Sim& sim, double interval, std::vector<double>& out) override {
    const TrapGeometry& trap = *sim.trap();
    const size_t ns = sim.species().size();
    std::vector<double> entered(ns, 0.0), left(ns, 0.0), joined(ns, 0.0), released(ns, 0.0);
    const auto& rods = sim.rods();
    for (size_t i = 0; i < rods.size(); ++i) {
      const auto s = size_t(rods.species[i]);
      const uint8_t in = trap.contains(rods.position[i]);
      const uint8_t rest = trap.at_rest(rods.position[i], track_.speed(sim, i, interval));
      entered[s] += double(in && !inside_[i]);
      left[s] += double(!in && inside_[i]);
      joined[s] += double(rest && !resting_[i]);
      released[s] += double(!rest && resting_[i]);
      inside_[i] = in;
      resting_[i] = rest;
    }
    if (!rest_known_) {
      joined.assign(ns, kNotMeasured);
      released.assign(ns, kNotMeasured);
    }
    rest_known_ = 1;
    for (const auto* v : {&entered, &left, &joined, &released})
      out.insert(out.end(), v->begin(), v->end());
    track_.remember(sim);
  }

  void save(CheckpointOut& out) const override {
    out.put(inside_);
    out.put(resting_);
    out.put(rest_known_);
    track_.save(out);
  }
  void load(CheckpointIn& in) override {
    in.get(inside_);
    in.get(resting_);
    in.get(rest_known_);
    track_.load(in);
  }

 private:
  std::vector<uint8_t> inside_, resting_;  // at the last sample, per rod
  uint8_t rest_known_ = 0;                 // a sample has been taken since the start
  DisplacementTracker track_;
};

}  // namespace

KeyGroup trap_flux_keys() {
  KeyGroup g("Output: trap flux", "observables/trap_flux.cpp");
  g.keys = {Key::flag("output.trap-flux", "false",
                      "add entered_S, left_S, joined_S and released_S [rods] to the time series: "
                      "rods that crossed into and out of the trap, and became and stopped being at "
                      "rest in it, since the last sample (needs a trap)")
                .to(&Scene::output, &OutputDef::trap_flux)};
  return g;
}

std::unique_ptr<Observable> make_trap_flux(const Sim& /*sim*/) {
  return std::make_unique<TrapFlux>();
}

}  // namespace abrods
