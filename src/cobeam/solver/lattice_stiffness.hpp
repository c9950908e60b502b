#pragma once
// The assembled linearised stiffness of the bonded lattice at the particles' current state: one
// 6x6 block row per particle (translation, then rotation times the length scale l), built from the
// per-bond tangents of solver/beam_tangent.hpp. It is what the static solver's conjugate gradients
// multiply by; it reads the model and changes nothing in it.
#include <cstdint>
#include <vector>

#include "cobeam/model/model.hpp"
#include "cobeam/solver/block_sparse_matrix.hpp"

namespace cobeam {

/// Unknowns the solver moves, per particle: bit a (0..2) = translation along axis a, bit 3 + a =
/// rotation about axis a.
using FreeMask = std::vector<std::uint8_t>;
inline bool is_free(const FreeMask& mask, std::size_t particle, int dof) { return (mask[particle] >> dof) & 1u; }

/// K (u, l theta) -> (F, M / l) over all intact bonds, unconstrained. Columns sorted per row.
BlockSparseMatrix assemble_lattice_stiffness(const Model& model, double rotation_scale);

/// Keeps the free-free part: rows and columns of the other unknowns become those of the identity.
void restrict_to_free(BlockSparseMatrix& a, const FreeMask& free);

/// Zeroes the entries of a 6-per-particle vector that are not free.
void zero_fixed(const FreeMask& free, Vector& v);

}  // namespace cobeam
