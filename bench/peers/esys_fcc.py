# ESyS-Particle's run of the bonded FCC benchmark (PREFIX.geo from fcc_lattice.py).
#
# Every bond is a RotBondedInteraction (normal, shear, torsion and bending springs, break forces
# out of reach); there is no contact interaction group, no damping, no gravity, dt fixed.
# Stiffness as spring constants (scaling off), matched to YADE's: k_n = E R = 1e6 N/m,
# k_s = 0.3 k_n, torsion and bending 2 k_s R^2.
# Velocities: ESyS has no fast per-particle setter, so fcc_lattice.py gives particle k the tag
# 1 + k mod 8 and each tag one random velocity here (spins start at zero); the bonds still bend
# and twist as the tags move apart.
#
# Run: mpirun --allow-run-as-root --mca mpi_yield_when_idle 1 --oversubscribe -np WORKERS+1 \
#        esysparticle esys_fcc.py PREFIX STEPS WORKERS
# (rank 0 is ESyS's master; without mpi_yield_when_idle it spins and takes a core.)
# Prints one line "RESULT key=value ..." that run_peer.py reads.
import random
import sys
import time

from esys.lsm import LsmMpi, RotBondPrms
from esys.lsm.util import BoundingBox, Vec3

prefix, steps, workers = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
WARM_UP_STEPS = 2
DENSITY = 2500.0  # kg/m^3
DT = 1e-7  # s
VELOCITY = 1e-2  # m/s, per component

started = time.time()
info = {key: value for key, value in (line.split() for line in open(prefix + ".info"))}
radius, box = float(info["R"]), float(info["box"])
sim = LsmMpi(numWorkerProcesses=workers, mpiDimList=[workers, 1, 1])
sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=2.5 * radius, verletDist=0.2 * radius)
sim.setNumTimeSteps(WARM_UP_STEPS + steps)
sim.setTimeStepSize(DT)
sim.setSpatialDomain(BoundingBox(Vec3(-0.5 * box, -0.5 * box, -0.5 * box), Vec3(1.5 * box, 1.5 * box, 1.5 * box)))
sim.readGeometry(prefix + ".geo")
draw = random.Random(12345)
for tag in range(1, 9):
    sim.setParticleDensity(tag, -1, DENSITY)
    sim.setTaggedParticleVelocity(tag, Vec3(*(draw.uniform(-VELOCITY, VELOCITY) for _ in range(3))))
normal = 1e6  # N/m
shear = 0.3 * normal
rotation = 2 * shear * radius * radius
sim.createInteractionGroup(RotBondPrms(
    name="bonds", normalK=normal, shearK=shear, torsionK=rotation, bendingK=rotation,
    normalBrkForce=1e30, shearBrkForce=1e30, torsionBrkForce=1e30, bendingBrkForce=1e30,
    tag=0, scaling=False))
build_seconds = time.time() - started

started = time.time()
for _ in range(WARM_UP_STEPS):
    sim.runTimeStep()
bond_seconds = time.time() - started
started = time.time()
for _ in range(steps):
    sim.runTimeStep()
run_seconds = time.time() - started

particles = sim.getParticleList()
mean_displacement = sum((p.getPosn() - p.getInitialPosn()).norm() for p in particles) / len(particles)
n, bonds = int(info["N"]), int(info["bonds"])
print(f"RESULT peer=esys N={n} bonds={bonds} workers={workers} steps={steps} t_build={build_seconds:.3f} "
      f"t_bond={bond_seconds:.3f} t_run={run_seconds:.4f} s_per_step={run_seconds / steps:.6e} "
      f"bond_steps_per_s={bonds * steps / run_seconds:.4e} mean_disp={mean_displacement:.3e}")
sys.stdout.flush()
sim.exit()
