# YADE's run of the bonded FCC benchmark (the lattice from fcc_lattice.py).
#
# Every touching pair becomes a cohesive CohFrictPhys interaction with normal, shear, bending and
# twisting stiffness and unbreakable strengths; then the steps are timed with the collider taken
# out of the engine list (the bonds stay; the peers and cobeam all step a fixed bond list).
# Stiffness: YADE gives a bond k_n = E 2 R1 R2 / (R1 + R2) = E R, k_s = nu k_n, and bending and
# twist alpha k_s R^2 with alpha = 2 (alphaKr, alphaKtw).
#
# Run: yade -j THREADS -n -x yade_fcc.py PREFIX STEPS
# Prints one line "RESULT key=value ..." that run_peer.py reads (s_per_step among them).
import resource
import sys
import time

from yade import *  # noqa: F401,F403 (the yade interpreter has them already)

prefix, steps = sys.argv[1], int(sys.argv[2])
YOUNGS_MODULUS = 1e9  # Pa
DENSITY = 2500.0  # kg/m^3
DT = 1e-7  # s

started = time.time()
bond_material = O.materials.append(CohFrictMat(
    young=YOUNGS_MODULUS, poisson=0.3, density=DENSITY, frictionAngle=0.5,
    isCohesive=True, normalCohesion=1e300, shearCohesion=1e300, fragile=False,
    momentRotationLaw=True, alphaKr=2.0, alphaKtw=2.0, etaRoll=-1.0, etaTwist=-1.0))

spheres = []
for line in open(prefix + ".spheres"):
    _, x, y, z, r, vx, vy, vz, wx, wy, wz = (float(v) for v in line.split())
    body = sphere((x, y, z), r, material=bond_material)
    body.state.vel = Vector3(vx, vy, vz)
    body.state.angVel = Vector3(wx, wy, wz)
    spheres.append(body)
O.bodies.append(spheres)
expected_bonds = sum(1 for _ in open(prefix + ".bonds"))

# A 1 % margin finds the touching pairs; afterwards contact detection is exact again.
aabb = Bo1_Sphere_Aabb(aabbEnlargeFactor=1.01)
geometry = Ig2_Sphere_Sphere_ScGeom6D(interactionDetectionFactor=1.01)
collider = InsertionSortCollider([aabb])
O.engines = [
    ForceResetter(),
    collider,
    InteractionLoop([geometry],
                    [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys(setCohesionNow=True, setCohesionOnNewContacts=False)],
                    [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(useIncrementalForm=False, always_use_moment_law=True)]),
    NewtonIntegrator(damping=0.0, gravity=(0, 0, 0)),
]
O.dt = DT
build_seconds = time.time() - started

started = time.time()
O.step()  # makes the interactions, cohesive from the start
bonds = sum(1 for i in O.interactions if i.isReal)
aabb.aabbEnlargeFactor = -1
geometry.interactionDetectionFactor = 1.0
O.engines = [e for e in O.engines if not isinstance(e, InsertionSortCollider)]
O.step()  # one step without the collider before the clock starts
bond_seconds = time.time() - started

cpu_before = resource.getrusage(resource.RUSAGE_SELF)
started = time.time()
O.run(steps, True)
run_seconds = time.time() - started
cpu_after = resource.getrusage(resource.RUSAGE_SELF)
cpu_seconds = (cpu_after.ru_utime - cpu_before.ru_utime) + (cpu_after.ru_stime - cpu_before.ru_stime)
bonds_after = sum(1 for i in O.interactions if i.isReal)

print(f"RESULT peer=yade N={len(O.bodies)} bonds={bonds} bonds_expected={expected_bonds} bonds_end={bonds_after} "
      f"threads={O.numThreads} steps={steps} t_build={build_seconds:.3f} t_bond={bond_seconds:.3f} "
      f"t_run={run_seconds:.4f} s_per_step={run_seconds / steps:.6e} "
      f"bond_steps_per_s={bonds * steps / run_seconds:.4e} cpu_run={cpu_seconds:.3f}")
sys.stdout.flush()
