#!/usr/bin/python3
"""Writes the bonded FCC lattice of the peer benchmark, the input every code reads.

The problem: FCC lattice points (i, j, k) with 0 <= i, j, k < M and i + j + k even, spacing
h = sqrt(2) R, so that nearest neighbours are 2R apart and touch; every touching pair is a bond
(the 12 offsets (+-1, +-1, 0) and their permutations). Every sphere gets a velocity and a spin
drawn uniformly in [-0.01, 0.01] m/s and [-10, 10] rad/s per component (numpy's default_rng,
seed 12345: all velocities first, then all spins), so that every bond works in all six degrees
of freedom. R = 1 mm. M = 40 gives 32 000 spheres and 182 520 bonds; M = 74, 202 612 and 1 183 038.

Usage: fcc_lattice.py M PREFIX
Writes PREFIX.spheres ("id x y z r vx vy vz wx wy wz", SI), PREFIX.bonds ("i j", 0-based, i < j,
sorted), PREFIX.info ("M", "N", "bonds", "R", "box") and PREFIX.geo (the same particles and bonds
as an ESyS-Particle LSMGeometry file; tag 1 + id mod 8, see esys_fcc.py).
"""
import math
import sys

import numpy as np

RADIUS = 1e-3  # m
VELOCITY = 1e-2  # m/s, per component
SPIN = 10.0  # rad/s, per component
SEED = 12345
NEIGHBOUR_OFFSETS = [(a, b, 0) for a in (-1, 1) for b in (-1, 1)] + \
                    [(a, 0, b) for a in (-1, 1) for b in (-1, 1)] + \
                    [(0, a, b) for a in (-1, 1) for b in (-1, 1)]


def lattice_points(M):
    """The (i, j, k) of the FCC points, k fastest, and the id of every grid cell (-1: no point)."""
    grid = np.indices((M, M, M)).reshape(3, -1).T
    points = grid[grid.sum(axis=1) % 2 == 0]
    ids = np.full((M, M, M), -1, dtype=np.int64)
    ids[tuple(points.T)] = np.arange(len(points))
    return points, ids


def touching_pairs(points, ids, M):
    """Every pair of touching points once, (i, j) with i < j, sorted by i then j."""
    pairs = []
    for offset in NEIGHBOUR_OFFSETS:
        other = points + np.array(offset)
        inside = np.all((other >= 0) & (other < M), axis=1)
        i = np.flatnonzero(inside)
        j = ids[tuple(other[inside].T)]
        forward = i < j
        pairs.append(np.column_stack([i[forward], j[forward]]))
    pairs = np.concatenate(pairs)
    return pairs[np.lexsort((pairs[:, 1], pairs[:, 0]))]


def write_esys_geometry(path, centres, pairs, box):
    """LSMGeometry 1.2: particles "x y z r id tag", then the bonds "i j bond-tag"."""
    n = len(centres)
    with open(path, "w") as f:
        lo, hi = -0.5 * box, 1.5 * box  # a domain larger than the cube: the spheres move a little
        f.write("LSMGeometry 1.2\n")
        f.write(f"BoundingBox {lo!r} {lo!r} {lo!r} {hi!r} {hi!r} {hi!r}\n")
        f.write("PeriodicBoundaries 0 0 0\nDimension 3D\nBeginParticles\nSimple\n")
        f.write(f"{n}\n")
        for k, (x, y, z) in enumerate(centres):
            f.write(f"{x!r} {y!r} {z!r} {RADIUS!r} {k} {1 + k % 8}\n")
        f.write(f"EndParticles\nBeginConnect\n{len(pairs)}\n")
        for i, j in pairs:
            f.write(f"{i} {j} 0\n")
        f.write("EndConnect\n")


def main():
    if len(sys.argv) != 3 or not sys.argv[1].isdigit() or int(sys.argv[1]) < 2:
        sys.exit("usage: fcc_lattice.py M PREFIX  (M >= 2 lattice points per edge)")
    M, prefix = int(sys.argv[1]), sys.argv[2]
    points, ids = lattice_points(M)
    centres = points * (math.sqrt(2.0) * RADIUS) + RADIUS
    pairs = touching_pairs(points, ids, M)
    lengths = np.linalg.norm(centres[pairs[:, 1]] - centres[pairs[:, 0]], axis=1)
    if not np.allclose(lengths, 2 * RADIUS, rtol=1e-12, atol=0):
        sys.exit(f"bond lengths {lengths.min()} to {lengths.max()} m, expected {2 * RADIUS}")
    rng = np.random.default_rng(SEED)
    n = len(centres)
    velocity = rng.uniform(-VELOCITY, VELOCITY, size=(n, 3))
    spin = rng.uniform(-SPIN, SPIN, size=(n, 3))
    box = (M - 1) * math.sqrt(2.0) * RADIUS + 2 * RADIUS
    table = np.column_stack([np.arange(n), centres, np.full(n, RADIUS), velocity, spin])
    np.savetxt(prefix + ".spheres", table, fmt=["%d"] + ["%.17g"] * 10)
    np.savetxt(prefix + ".bonds", pairs, fmt="%d %d")
    with open(prefix + ".info", "w") as f:
        f.write(f"M {M}\nN {n}\nbonds {len(pairs)}\nR {RADIUS}\nbox {box}\n")
    write_esys_geometry(prefix + ".geo", centres, pairs, box)
    print(f"M = {M}: {n} spheres, {len(pairs)} bonds, cube {box:.6g} m -> {prefix}.spheres/.bonds/.info/.geo")


if __name__ == "__main__":
    main()
