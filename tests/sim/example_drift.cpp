// A style added in one file, as a user adds one: a drift of every rod along
// +x at a species' own speed (--drift, --NAME.drift). Its config, keys,
// factory and registration are all here; tests/sim/test_styles.cpp checks
// that nothing else had to know of it.
#include <memory>
#include <vector>

#include "effect.h"
#include "sim.h"
#include "style.h"
#include "units.h"

namespace abrods {
namespace {

struct DriftConfig {
  double speed = 0.0;  // cm/s along +x
};

class Drift : public Effect {
 public:
  const char* name() const override { return "example-drift"; }
  int stage() const override { return kDrive; }
  bool acts_before_step() const override { return true; }
  void rods_created(Sim& sim) override {
    speed_.clear();
    for (int s : sim.rods().species)
      speed_.push_back(
          units::to_internal(sim.species()[size_t(s)].def.configs.get<DriftConfig>().speed));
  }
  void before_step(Sim& sim) override {
    auto& push = sim.rods().push;
    for (size_t i = 0; i < push.size(); ++i) push[i].velocity.x += speed_[i];
  }

 private:
  std::vector<double> speed_;
};

KeyGroup drift_keys() {
  KeyGroup g("Example: drift", "tests/sim/example_drift.cpp");
  g.keys = {Key::number("drift", "cm/s", "0", "a drift along +x (a style added in one file)")
                .range(0, 10)
                .to_config<SpeciesDef>(&DriftConfig::speed)};
  return g;
}

std::unique_ptr<Effect> make_drift(const Scene& sc) {
  for (const auto& s : sc.species)
    if (s.configs.get<DriftConfig>().speed > 0.0) return std::make_unique<Drift>();
  return nullptr;
}

}  // namespace

ABRODS_STYLE(example_drift,
             Style{Style::Kind::kEffect, "example-drift", 150, {}, drift_keys, make_drift, {}})

}  // namespace abrods
