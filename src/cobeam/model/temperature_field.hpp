#pragma once
// The temperature change dT of every particle, in K from the state in which the bonds were made
// (stress-free). A bond's free length follows the dT of its two ends (physics/bond_geometry.hpp).
// A uniform field, which every temperature history gives, is held as one value: the kernels then
// read no per-particle array, and their arithmetic is that of a single dT. A non-uniform field
// holds one value per particle. This file owns the storage only; temperature sources fill it.
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

#include "cobeam/core/binary_archive.hpp"
#include "cobeam/core/error.hpp"

namespace cobeam {

class TemperatureField {
 public:
  /// Every particle at dT = change (K).
  void set_uniform(double change) {
    uniform_ = true;
    value_ = change;
    values_.clear();
  }
  /// One dT per particle (K). An empty vector is refused: use set_uniform.
  void set_per_particle(std::vector<double> changes) {
    COBEAM_VERIFY(!changes.empty(), "a per-particle temperature field needs one value per particle");
    uniform_ = false;
    values_ = std::move(changes);
  }

  /// One dT per particle, copied into the field's own storage (no allocation once it has the size):
  /// for a source that sets the field at every step.
  void assign_per_particle(const std::vector<double>& changes) {
    COBEAM_VERIFY(!changes.empty(), "a per-particle temperature field needs one value per particle");
    uniform_ = false;
    values_.assign(changes.begin(), changes.end());
  }

  bool uniform() const { return uniform_; }
  /// The single dT of a uniform field.
  double uniform_value() const {
    COBEAM_VERIFY(uniform_, "the temperature field is not uniform");
    return value_;
  }
  /// Per-particle values of a non-uniform field.
  const std::vector<double>& per_particle() const {
    COBEAM_VERIFY(!uniform_, "a uniform temperature field has no per-particle array");
    return values_;
  }
  double at(std::size_t p) const { return uniform_ ? value_ : values_[p]; }

  /// Mean dT over the particles (a uniform field: its value, exactly).
  double mean() const {
    if (uniform_) return value_;
    return std::accumulate(values_.begin(), values_.end(), 0.0) / static_cast<double>(values_.size());
  }
  double min() const { return uniform_ ? value_ : *std::min_element(values_.begin(), values_.end()); }
  double max() const { return uniform_ ? value_ : *std::max_element(values_.begin(), values_.end()); }

  /// Same representation and the same values bit for bit.
  bool operator==(const TemperatureField& o) const {
    return uniform_ == o.uniform_ && (uniform_ ? value_ == o.value_ : values_ == o.values_);
  }
  std::size_t bytes() const { return values_.capacity() * sizeof(double); }

 private:
  bool uniform_ = true;
  double value_ = 0;            // K, when uniform
  std::vector<double> values_;  // K per particle, when not
};

/// A field in a checkpoint: its kind, then its one value or its values (at most `particles`).
inline void save_field(const TemperatureField& f, ArchiveWriter& out) {
  out.put<std::uint8_t>(f.uniform());
  if (f.uniform())
    out.put(f.uniform_value());
  else
    out.put(f.per_particle());
}
inline void restore_field(TemperatureField& f, ArchiveReader& in, std::size_t particles) {
  if (in.get<std::uint8_t>("temperature field kind"))
    f.set_uniform(in.get<double>("temperature field"));
  else
    f.set_per_particle(in.get_vector<double>("temperature field", particles));
}

}  // namespace cobeam
