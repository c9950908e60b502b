#pragma once
// Rankine bond failure (docs/theory/damage.md): a beam breaks, alone, when the peak tensile stress
// of its circular section, F_n/A + (a/I) max(|M_bend,i|, |M_bend,j|), passes the strength of its
// bond type (F_n tension positive, A = pi a^2, I = pi a^4 / 4). Unlike RDEF no mass is lost.
#include <cstddef>
#include <vector>

#include "cobeam/damage/damage_settings.hpp"
#include "cobeam/model/model.hpp"

namespace cobeam {

/// Per bond: the strength of its type (Pa), or +infinity for a type that does not fail (and for
/// interface springs, which have their own law).
std::vector<double> rankine_strengths(const Model& model, const BondFailureSettings& settings);

/// Peak tensile fibre stress of beam k from the current bond buffers, Pa.
double peak_fibre_stress(const Particles& particles, const Bonds& bonds, std::size_t k);

}  // namespace cobeam
