#include "observables/plug_exchange.h"

#include <cstdint>

#include "keys/catalog.h"
#include "observables/displacement.h"
#include "sim.h"
#include "units.h"

namespace abrods {
namespace {

constexpr double kNotMeasured = -1.0;

class PlugExchange : public Observable {
 public:
  explicit PlugExchange(double margin) : margin_(margin) {}

  std::vector<std::string> columns(const Sim& sim) const override {
    std::vector<std::string> c;
    for (const char* what : {"held_", "arrived_", "escaped_"})
      for (const auto& s : sim.species()) c.push_back(what + s.def.name + "[rods]");
    return c;
  }

  std::vector<std::optional<double>> placeholders(const Sim& sim) const override {
    const size_t ns = sim.species().size();
    std::vector<std::optional<double>> p(ns);
    p.resize(3 * ns, kNotMeasured);
    return p;
  }

  void start(const Sim& sim) override {
    held_.assign(sim.rods().size(), 0);
    sampled_ = 0;
    track_.remember(sim);
  }

  void sample(const Sim& sim, double interval, std::vector<double>& out) override {
    const TrapGeometry& trap = *sim.trap();
    const size_t ns = sim.species().size();
    std::vector<double> held(ns, 0.0), arrived(ns, 0.0), escaped(ns, 0.0);
    const auto& rods = sim.rods();
    for (size_t i = 0; i < rods.size(); ++i) {
      const auto s = size_t(rods.species[i]);
      const Vec2d p = rods.position[i];
      const uint8_t now = (held_[i] && trap.distance_outside(p) <= margin_) ||
                          trap.at_rest(p, track_.speed(sim, i, interval));
      held[s] += double(now);
      arrived[s] += double(now && !held_[i]);
      escaped[s] += double(!now && held_[i]);
      held_[i] = now;
    }
    if (!sampled_) {
      arrived.assign(ns, kNotMeasured);
      escaped.assign(ns, kNotMeasured);
    }
    sampled_ = 1;
    for (const auto* v : {&held, &arrived, &escaped}) out.insert(out.end(), v->begin(), v->end());
    track_.remember(sim);
  }

  void save(CheckpointOut& out) const override {
    out.put(held_);
    out.put(sampled_);
    track_.save(out);
  }
  void load(CheckpointIn& in) override {
    in.get(held_);
    in.get(sampled_);
    track_.load(in);
  }

 private:
  double margin_;              // internal units
  std::vector<uint8_t> held_;  // per rod, at the last sample
  uint8_t sampled_ = 0;        // a sample has been taken since the start
  DisplacementTracker track_;
};

}  // namespace

KeyGroup plug_exchange_keys() {
  KeyGroup g("Output: plug exchange", "observables/plug_exchange.cpp");
  g.keys = {Key::flag("output.plug-exchange", "false",
                      "add held_S, arrived_S and escaped_S [rods] to the time series: rods held "
                      "in the trap (at rest in it at some sample since they entered), and those "
                      "that became held, and the held ones that left it, since the last sample "
                      "(needs a trap)")
                .to(&Scene::output, &OutputDef::plug_exchange),
            Key::number("output.plug-exchange-margin", "cm", "0",
                        "a held rod is let go only when its centre lies farther than this outside "
                        "the trap (0: as soon as it leaves; a rod length keeps flicker across the "
                        "edge out of arrived and escaped)")
                .range(0, 100)
                .to(&Scene::output, &OutputDef::plug_exchange_margin)};
  return g;
}

std::unique_ptr<Observable> make_plug_exchange(const Sim& sim) {
  return std::make_unique<PlugExchange>(
      units::to_internal(sim.scene().output.plug_exchange_margin));
}

}  // namespace abrods
