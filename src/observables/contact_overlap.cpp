#include "observables/contact_overlap.h"

#include <algorithm>

#include "keys/catalog.h"
#include "sim.h"
#include "units.h"

namespace abrods {

double OverlapStats::quantile_of(const std::vector<double>& sorted, double q) {
  return sorted.empty() ? 0.0 : sorted[size_t(q * double(sorted.size() - 1))];
}

OverlapStats measure_overlaps(const Sim& sim) {
  OverlapStats s;
  for (const ContactPoint& c : sim.engine().contacts()) {
    s.depths.push_back(c.depth);
    if (c.through_image) s.seam_depths.push_back(c.depth);
    double& deepest = c.rod_rod ? s.rod_rod_max : s.fixed_max;
    deepest = std::max(deepest, c.depth);
  }
  std::sort(s.depths.begin(), s.depths.end());
  std::sort(s.seam_depths.begin(), s.seam_depths.end());
  return s;
}

namespace {

class ContactOverlap : public Observable {
 public:
  std::vector<std::string> columns(const Sim&) const override {
    return {"overlap_p90[mm]", "overlap_max[mm]", "touching[points]"};
  }
  void sample(const Sim& sim, double, std::vector<double>& out) override {
    const OverlapStats s = measure_overlaps(sim);
    out.push_back(units::to_cm(s.quantile(0.9)) * 10.0);
    out.push_back(units::to_cm(s.quantile(1.0)) * 10.0);
    out.push_back(double(s.depths.size()));
  }
};

}  // namespace

KeyGroup overlap_keys() {
  KeyGroup g("Output: contact overlaps", "observables/contact_overlap.cpp");
  g.keys = {Key::flag("output.overlaps", "false",
                      "add overlap_p90[mm], overlap_max[mm] and touching[points] to the time "
                      "series (one exact narrow-phase pass per sample)")
                .to(&Scene::output, &OutputDef::overlaps)};
  return g;
}

std::unique_ptr<Observable> make_contact_overlap() { return std::make_unique<ContactOverlap>(); }

}  // namespace abrods
