// An observable is a set of columns of the time series, computed from the
// state at each sample time only; it costs nothing between samples.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace abrods {

class Sim;
class CheckpointOut;
class CheckpointIn;

class Observable {
 public:
  virtual ~Observable() = default;
  // Column names with their unit in brackets, e.g. "eta[1]", "n_trap_A[rods]".
  virtual std::vector<std::string> columns(const Sim&) const = 0;
  virtual void start(const Sim&) {}
  // Per column, the value that means "not measured in this sample" (the
  // tilt of a trap half without rods), which means and spreads leave out;
  // empty: every value counts.
  virtual std::vector<std::optional<double>> placeholders(const Sim&) const { return {}; }
  // Appends one value per column.
  virtual void sample(const Sim&, double interval, std::vector<double>& out) = 0;
  // What it remembers between samples (checkpoints).
  virtual void save(CheckpointOut&) const {}
  virtual void load(CheckpointIn&) {}
};

// Every observable the scene calls for (observables/registry.cpp).
std::vector<std::unique_ptr<Observable>> make_observables(const Sim& sim);

}  // namespace abrods
