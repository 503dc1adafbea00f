#pragma once
// A probe reads the particles at an output instant and returns one row of values.
#include <memory>
#include <string>
#include <vector>

#include "solver/sph_context.h"
#include "solver/spec.h"
#include "solver/state.h"
#include "solver/state_archive.h"

namespace overtop::solver {

struct ProbeColumn {
  std::string name;  // "front_x"
  std::string unit;  // "m"
};

class Probe {
 public:
  explicit Probe(std::string name) : name_(std::move(name)) {}
  virtual ~Probe() = default;
  const std::string& name() const { return name_; }
  virtual std::vector<ProbeColumn> columns() const = 0;
  virtual std::vector<Real> sample(const State& state, const SphContext& ctx) = 0;
  /// Called with the initial state and after every step, for probes that must see every step
  /// (the overtopping gate follows each particle across its line); most probes ignore it.
  virtual void observe(const State& /*state*/) {}
  /// What the probe carries from one sample to the next (a restart restores it); most carry nothing.
  virtual void save_state(StateWriter& /*w*/) const {}
  virtual void restore_state(StateReader& /*r*/) {}

 private:
  std::string name_;
};

std::unique_ptr<Probe> make_probe(const ProbeSpec& spec, const CaseSpec& c);

}  // namespace overtop::solver
