// An observer added in one file: counts the samples it is given on its
// trigger (--output.example-every S seconds) and writes the count to
// --output.example-count FILE at the end.
#include <fstream>
#include <memory>
#include <string>

#include "observables/frame_schedule.h"
#include "observables/observer.h"
#include "sim.h"
#include "style.h"

namespace abrods {
namespace {

struct CounterConfig {
  std::string path;
  double every = 0.0;
};

class Counter : public Observer {
 public:
  explicit Counter(CounterConfig c) : config_(std::move(c)) {}
  const char* name() const override { return "example-counter"; }
  void start(const Sim& sim) override { schedule_.start(config_.every, sim.dt()); }
  const Trigger& trigger() const override { return schedule_.trigger(); }
  void observe(const Sim&) override { ++count_; }
  void outputs(const Scene&, std::vector<OutputTarget>& out) const override {
    out.push_back({"output.example-count", config_.path});
  }
  void finish(const Sim&) override { std::ofstream(config_.path) << count_ << "\n"; }

 private:
  CounterConfig config_;
  FrameSchedule schedule_;
  long count_ = 0;
};

KeyGroup counter_keys() {
  KeyGroup g("Example: sample counter", "tests/sim/example_counter.cpp");
  g.keys = {
      Key::text("output.example-count", "", "file for the number of samples (empty = none)")
          .to_config<Scene>(&CounterConfig::path),
      Key::number("output.example-every", "s", "1", "sample interval")
          .range(0, 1e6)
          .to_config<Scene>(&CounterConfig::every),
  };
  return g;
}

std::unique_ptr<Observer> make_counter(const Scene& sc) {
  const auto& c = sc.configs.get<CounterConfig>();
  if (c.path.empty()) return nullptr;
  return std::make_unique<Counter>(c);
}

}  // namespace

ABRODS_STYLE(
    example_counter,
    Style{Style::Kind::kObserver, "example-counter", 150.5, counter_keys, {}, {}, make_counter})

}  // namespace abrods
