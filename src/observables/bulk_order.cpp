// Polar order P = |<e>| and nematic order S = |<exp(2 i a)>| of all rods, and
// their mean speed (displacement over the sampling interval, in cm/s).
#include <cmath>

#include "observables/displacement.h"
#include "observables/observable.h"
#include "sim.h"
#include "units.h"

namespace abrods {
namespace {

class BulkOrder : public Observable {
 public:
  std::vector<std::string> columns(const Sim&) const override {
    return {"polar_order[1]", "nematic_order[1]", "mean_speed[cm/s]"};
  }
  void start(const Sim& sim) override { track_.remember(sim); }
  void save(CheckpointOut& out) const override { track_.save(out); }
  void load(CheckpointIn& in) override { track_.load(in); }
  void sample(const Sim& sim, double interval, std::vector<double>& out) override {
    const auto& rods = sim.rods();
    double px = 0, py = 0, qx = 0, qy = 0, speed = 0;
    for (size_t i = 0; i < rods.size(); ++i) {
      const double a = rods.angle[i];
      px += std::cos(a);
      py += std::sin(a);
      qx += std::cos(2 * a);
      qy += std::sin(2 * a);
      speed += track_.speed(sim, i, interval);
    }
    const double n = rods.size() == 0 ? 1.0 : double(rods.size());
    out.push_back(std::hypot(px, py) / n);
    out.push_back(std::hypot(qx, qy) / n);
    out.push_back(units::to_cm(speed / n));
    track_.remember(sim);
  }

 private:
  DisplacementTracker track_;
};

}  // namespace

std::unique_ptr<Observable> make_bulk_order() { return std::make_unique<BulkOrder>(); }

}  // namespace abrods
