// The time series: at every `output.sample-every` seconds, one row of every
// observable the scene calls for. Kept in memory (a row is a few doubles) and
// written atomically at the end (output.timeseries), so an interrupted run
// leaves no partial CSV; with it the one-row summary (output.summary). Always
// on: the report and the Python module read it.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "observables/observable.h"
#include "observables/observer.h"

namespace abrods {

class Sim;

struct ColumnStats {
  double mean = 0.0, std = 0.0;
  int samples = 0;
  double from_time = 0.0;
};

class Recorder : public Observer {
 public:
  const char* name() const override { return "timeseries"; }
  void start(const Sim& sim) override;
  const Trigger& trigger() const override { return trigger_; }
  void observe(const Sim& sim) override { sample(sim); }
  // Carried while it writes no file: LAMMPS has no counterpart of its CSVs.
  bool to_lammps(LammpsDeck& deck) const override;
  void finish(const Sim& sim) override;
  void outputs(const Scene& sc, std::vector<OutputTarget>& out) const override;
  void save(CheckpointOut& out) const override;
  void load(CheckpointIn& in) override;

  void sample(const Sim& sim);
  void write_csv(const std::string& path) const;
  // One row: <column>_mean and <column>_std of every column over t >= from_time,
  // then the extra (name, value) pairs.
  void write_summary_csv(const std::string& path, double from_time,
                         const std::vector<std::pair<std::string, double>>& extra) const;

  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<double>>& rows() const { return rows_; }
  int column(const std::string& name) const;  // -1 if absent
  // Mean and standard deviation of a column over rows with time >= from_time.
  ColumnStats stats(int column, double from_time) const;

 private:
  std::vector<std::unique_ptr<Observable>> observables_;
  std::vector<std::string> columns_;
  std::vector<std::optional<double>> placeholder_;  // per column (observable.h)
  std::vector<std::vector<double>> rows_;
  Trigger trigger_;
  double interval_ = 0.0;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace abrods
