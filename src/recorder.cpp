#include "recorder.h"

#include <cmath>
#include <sstream>

#include "atomic_file.h"
#include "checkpoint_io.h"
#include "export_lammps.h"
#include "keys/catalog.h"
#include "sim.h"

namespace abrods {

bool Recorder::to_lammps(LammpsDeck& deck) const {
  return deck.scene().output.timeseries.empty() && deck.scene().output.summary.empty();
}

KeyGroup timeseries_keys() {
  KeyGroup g("Output: time series and summary", "recorder.cpp");
  g.keys = {
      Key::text("output.timeseries", "", "time-series CSV path (empty = none)")
          .to(&Scene::output, &OutputDef::timeseries),
      Key::number("output.sample-every", "s", "1", "time-series interval, at least dt")
          .above(0.0)
          .at_most(1e6)
          .to(&Scene::output, &OutputDef::sample_every),
      Key::text("output.summary", "",
                "one-row CSV: mean and std of every time-series column over the averaging "
                "window, rods, wall time (empty = none)")
          .to(&Scene::output, &OutputDef::summary),
      Key::number("output.average-last", "1", "0.5", "share of the run the summary averages over")
          .above(0.0)
          .at_most(1)
          .to(&Scene::output, &OutputDef::average_last),
  };
  g.check = [](const Scene& sc) {
    if (sc.output.sample_every < sc.dt)
      scene_fail("--output.sample-every = " + number_text(sc.output.sample_every) +
                 " is out of range: dt (" + number_text(sc.dt) + " s) to 1e6 s");
  };
  return g;
}

void Recorder::start(const Sim& sim) {
  started_ = std::chrono::steady_clock::now();
  observables_ = make_observables(sim);
  columns_ = {"time[s]"};
  placeholder_ = {std::nullopt};
  for (const auto& o : observables_) {
    auto c = o->columns(sim);
    auto p = o->placeholders(sim);
    p.resize(c.size());
    columns_.insert(columns_.end(), c.begin(), c.end());
    placeholder_.insert(placeholder_.end(), p.begin(), p.end());
    o->start(sim);
  }
  // At least every step: the time series is the run's own record.
  trigger_ = Trigger::every(sim.scene().output.sample_every, true).and_at_end();
  trigger_.start(sim.dt());
  interval_ = double(trigger_.period()) * sim.dt();
}

void Recorder::sample(const Sim& sim) {
  std::vector<double> row{sim.time()};
  row.reserve(columns_.size());
  for (const auto& o : observables_) o->sample(sim, interval_, row);
  rows_.push_back(std::move(row));
}

void Recorder::outputs(const Scene& sc, std::vector<OutputTarget>& out) const {
  out.push_back({"output.timeseries", sc.output.timeseries});
  out.push_back({"output.summary", sc.output.summary});
}

void Recorder::finish(const Sim& sim) {
  const OutputDef& o = sim.scene().output;
  if (!o.timeseries.empty()) write_csv(o.timeseries);
  if (!o.summary.empty()) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    write_summary_csv(
        o.summary, sim.time() * (1.0 - o.average_last),
        {{"rods", double(sim.rods().size())}, {"time_s", sim.time()}, {"wall_s", wall}});
  }
}

void Recorder::save(CheckpointOut& out) const {
  for (const auto& o : observables_) o->save(out);
  out.put(rows_);
}

void Recorder::load(CheckpointIn& in) {
  for (const auto& o : observables_) o->load(in);
  in.get(rows_);
  for (const auto& r : rows_)
    if (r.size() != columns_.size()) in.fail("its time series has other columns than this scene's");
}

int Recorder::column(const std::string& name) const {
  for (size_t k = 0; k < columns_.size(); ++k)
    if (columns_[k] == name || columns_[k].substr(0, columns_[k].find('[')) == name) return int(k);
  return -1;
}

ColumnStats Recorder::stats(int c, double from_time) const {
  ColumnStats s;
  s.from_time = from_time;
  double sum = 0.0, sum2 = 0.0;
  for (const auto& r : rows_) {
    if (r[0] < from_time - 1e-9) continue;
    if (placeholder_[size_t(c)] && r[size_t(c)] == *placeholder_[size_t(c)]) continue;
    sum += r[size_t(c)];
    sum2 += r[size_t(c)] * r[size_t(c)];
    ++s.samples;
  }
  if (s.samples > 0) {
    s.mean = sum / s.samples;
    s.std = s.samples > 1
                ? std::sqrt(std::max(0.0, (sum2 - s.samples * s.mean * s.mean) / (s.samples - 1)))
                : 0.0;
  }
  return s;
}

void Recorder::write_csv(const std::string& path) const {
  AtomicFile f(path);
  for (size_t k = 0; k < columns_.size(); ++k) f.out() << (k ? "," : "") << columns_[k];
  f.out() << "\n";
  for (const auto& r : rows_) {
    for (size_t k = 0; k < r.size(); ++k) f.out() << (k ? "," : "") << r[k];
    f.out() << "\n";
  }
  f.commit();
}

void Recorder::write_summary_csv(const std::string& path, double from_time,
                                 const std::vector<std::pair<std::string, double>>& extra) const {
  AtomicFile f(path);
  std::vector<std::string> values;
  bool first = true;
  auto head = [&](const std::string& name) {
    f.out() << (first ? "" : ",") << name;
    first = false;
  };
  auto number = [&](double x) {
    std::ostringstream os;
    os.precision(f.out().precision());
    os << x;
    return os.str();
  };
  for (size_t k = 1; k < columns_.size(); ++k) {
    const std::string base = columns_[k].substr(0, columns_[k].find('['));
    const ColumnStats st = stats(int(k), from_time);
    head(base + "_mean");
    head(base + "_std");
    // A column never measured in the window (only placeholders) has no mean.
    values.push_back(st.samples > 0 ? number(st.mean) : "");
    values.push_back(st.samples > 0 ? number(st.std) : "");
  }
  head("samples");
  values.push_back(number(double(stats(0, from_time).samples)));
  for (const auto& [name, value] : extra) {
    head(name);
    values.push_back(number(value));
  }
  f.out() << "\n";
  for (size_t k = 0; k < values.size(); ++k) f.out() << (k ? "," : "") << values[k];
  f.out() << "\n";
  f.commit();
}

}  // namespace abrods
