#pragma once
// Whether debonding has separated the phases: the inclusion is "totally debonded" when no chain of
// intact bonds joins its main body to the matrix's. The main body of a phase is the connected
// component (of live particles through intact bonds) that holds most of its particles. A few
// particles at the interface may end up on the other side, held by springs that then carry no
// load and never break; they do not keep the phases together in this sense.
#include "cobeam/model/model.hpp"

namespace cobeam {

/// True when, for every phase other than phase 0 that has particles, its main body is a different
/// component from phase 0's main body.
bool phases_separated(const Model& model);

}  // namespace cobeam
