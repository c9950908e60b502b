#pragma once
// Closed-form effective properties of two-phase composites with isotropic, linear thermoelastic
// phases: Hashin-Shtrikman bounds, Levin's CTE relation, the composite cylinder assemblage (CCA) of a
// unidirectional (UD) fibre composite with the Rosen-Hashin CTE relations, Hill's bounds, and
// Schapery's estimates. They are the references the composite study (paper section 4.1,
// docs/theory/composite_analytic.md) is compared with. Pure functions of their arguments: no
// state, no I/O, no allocation.
//
// Units are SI (Pa, 1/K, volume fractions in [0, 1]). "cte" is always the LINEAR coefficient of
// thermal expansion. Derivations, assumptions and the map symbol -> function are in
// docs/theory/composite_analytic.md. A violated precondition (a fraction outside [0, 1], E <= 0,
// nu outside (-1, 1/2), a degenerate pair for which the answer is not determined) throws
// cobeam::InternalError through COBEAM_VERIFY.

namespace cobeam::analytic {

/// One isotropic, linear thermoelastic phase.
struct Phase {
  double youngs_modulus = 0;  // E, Pa, > 0
  double poisson_ratio = 0;   // nu, dimensionless, in (-1, 1/2)
  double cte = 0;             // alpha, linear coefficient of thermal expansion, 1/K
};

/// A closed interval [lower, upper] (lower <= upper always).
struct Bounds {
  double lower = 0;
  double upper = 0;
};

// ---------------------------------------------------------------------------------------------
// Isotropic conversions (standard linear elasticity, e.g. Timoshenko & Goodier; Hill 1964 for k).

/// Bulk modulus K = E / (3 (1 - 2 nu)), Pa: hydrostatic stress over volumetric strain.
double bulk_modulus(double youngs_modulus, double poisson_ratio);
/// Shear modulus G = E / (2 (1 + nu)), Pa.
double shear_modulus(double youngs_modulus, double poisson_ratio);
/// Plane-strain bulk modulus k = K + G/3 = lambda + G = E / (2 (1 + nu)(1 - 2 nu)), Pa: the mean
/// transverse stress (s_xx + s_yy)/2 over the transverse dilatation (e_xx + e_yy) at e_zz = 0. For a
/// UD composite with fibres along z this is the "transverse bulk modulus" k_T of a phase.
double plane_strain_bulk_modulus(double youngs_modulus, double poisson_ratio);

double bulk_modulus(const Phase& phase);
double shear_modulus(const Phase& phase);
double plane_strain_bulk_modulus(const Phase& phase);

// ---------------------------------------------------------------------------------------------
// Statistically isotropic two-phase composites in 3-D (e.g. random spheres). Symmetric in the two
// phases; `inclusion_fraction` is the volume fraction of `inclusion`, the matrix has the rest.

/// Hashin-Shtrikman bounds on the effective bulk modulus K*, Pa (Hashin & Shtrikman, J. Mech. Phys.
/// Solids 11 (1963) 127-140), in Walpole's form (J. Mech. Phys. Solids 14 (1966) 151-162), valid
/// also when the phases are not well ordered:
///   K(G0) = [ sum_r f_r / (K_r + 4 G0/3) ]^-1 - 4 G0/3,  lower: G0 = min G_r, upper: G0 = max G_r.
/// The bounds coincide when G_1 = G_2 (Hill 1963: K* is then exact for any geometry). The composite
/// sphere assemblage with a coating of shear modulus G0 attains K(G0) (Hashin 1962).
Bounds hashin_shtrikman_bulk_modulus(const Phase& matrix, const Phase& inclusion, double inclusion_fraction);

/// Hashin-Shtrikman bounds on the effective shear modulus G*, Pa (same sources), Walpole's form:
///   G(K0, G0) = [ sum_r f_r / (G_r + z) ]^-1 - z,  z = G0 (9 K0 + 8 G0) / (6 (K0 + 2 G0)),
/// lower: (K0, G0) = (min K_r, min G_r), upper: (max K_r, max G_r).
Bounds hashin_shtrikman_shear_modulus(const Phase& matrix, const Phase& inclusion, double inclusion_fraction);

/// Levin's exact relation (V. M. Levin, Mech. Solids 2 (1967) 58-61; also Rosen & Hashin, Int. J.
/// Engng Sci. 8 (1970) 157-173) for the effective CTE of a macroscopically isotropic two-phase
/// composite with isotropic phases, given its effective bulk modulus K*:
///   alpha* = <alpha> + (alpha_1 - alpha_2) / (1/K_1 - 1/K_2) * (1/K* - <1/K>),
/// <.> = volume average. Exact for any geometry once K* is known. When alpha_1 = alpha_2 it returns
/// that value for any K* (the uniform free expansion is stress free). Precondition: K_1 != K_2
/// unless alpha_1 = alpha_2 (with equal bulk moduli, alpha* is not determined by K*).
double levin_cte(const Phase& matrix, const Phase& inclusion, double inclusion_fraction,
                 double effective_bulk_modulus);

/// Levin's alpha* evaluated at both ends of an interval of K*; alpha* is affine in 1/K*, so the
/// result bounds alpha* for every K* in the interval. Which end of K gives which end of alpha
/// depends on the sign of (alpha_1 - alpha_2)/(1/K_1 - 1/K_2): when the phase with the smaller K
/// has the larger alpha (the paper's metal fibre for c > 1), the LOWER K* gives the UPPER alpha*.
Bounds levin_cte_bounds(const Phase& matrix, const Phase& inclusion, double inclusion_fraction,
                        const Bounds& effective_bulk_modulus);

/// Bounds on the CTE of any statistically isotropic composite of the two phases: levin_cte_bounds
/// over hashin_shtrikman_bulk_modulus (Rosen & Hashin 1970). This is the 3-D isotropic reference;
/// a UD fibre composite is transversely isotropic and has two CTEs (see ud_composite_cte).
Bounds hashin_shtrikman_cte_bounds(const Phase& matrix, const Phase& inclusion, double inclusion_fraction);

// ---------------------------------------------------------------------------------------------
// Unidirectional fibre composites: continuous, aligned cylindrical fibres (axis = "axial" = L),
// transversely isotropic overall. Matrix and fibre are isotropic.

/// The effective moduli the CTE of a two-phase UD composite depends on.
struct UdModuli {
  double axial_youngs_modulus = 0;     // E_L, Pa
  double axial_poisson_ratio = 0;      // nu_L = -e_T / e_L under axial stress, dimensionless
  double transverse_bulk_modulus = 0;  // k_T, Pa: plane-strain bulk modulus of the composite
};

/// Exact moduli of the composite cylinder assemblage (Hashin & Rosen, J. Appl. Mech. 31 (1964)
/// 223-232; Hill, J. Mech. Phys. Solids 12 (1964) 199-212; Hashin, J. Appl. Mech. 50 (1983) 481):
///   k_T = [ f_m/(k_m + G_m) + f_f/(k_f + G_m) ]^-1 - G_m
///   E_L = <E> + 4 (nu_f - nu_m)^2 f_m f_f / (f_m/k_f + f_f/k_m + 1/G_m)
///   nu_L = <nu> + (nu_f - nu_m)(1/k_m - 1/k_f) f_m f_f / (f_m/k_f + f_f/k_m + 1/G_m)
/// with k the phases' plane-strain bulk moduli and f_f = fibre_fraction, f_m = 1 - f_f.
UdModuli cca_moduli(const Phase& matrix, const Phase& fibre, double fibre_fraction);

/// Bounds on k_T of ANY transversely isotropic two-phase UD composite (Hill 1964; Hashin, J. Mech.
/// Phys. Solids 13 (1965) 119-134), the 2-D Hashin-Shtrikman bounds:
///   k(G0) = [ sum_r f_r / (k_r + G0) ]^-1 - G0,  lower: G0 = min G_r, upper: G0 = max G_r.
/// cca_moduli's k_T is k(G_m): the upper bound when the matrix is the phase stiffer in shear (the
/// paper's alumina), the lower bound when it is the softer one (polymer matrices).
Bounds hill_transverse_bulk_modulus_bounds(const Phase& matrix, const Phase& fibre, double fibre_fraction);

/// Hill's universal relations (Hill 1964): for any two-phase UD composite, E_L and nu_L follow from
/// k_T exactly, whatever the transverse geometry. With r = (nu_1 - nu_2)/(1/k_1 - 1/k_2):
///   nu_L = <nu> + r (1/k_T - <1/k>),   E_L = <E> + 4 r^2 (<1/k> - 1/k_T).
/// Precondition: k_m != k_f unless nu_m = nu_f.
UdModuli hill_moduli(const Phase& matrix, const Phase& fibre, double fibre_fraction, double transverse_bulk_modulus);

/// Axial (along the fibres) and transverse CTE, 1/K.
struct UdCte {
  double axial = 0;       // alpha_L
  double transverse = 0;  // alpha_T
};

/// Exact CTEs of a two-phase UD composite from its effective E_L, nu_L, k_T (Levin 1967; Rosen &
/// Hashin 1970, specialised to isotropic phases and a transversely isotropic composite):
///   alpha_L = <alpha> + P [ (1 - 2 nu_L)/E_L - <1/(3K)> ]
///   alpha_T = <alpha> + P [ 1/(2 k_T) - nu_L (1 - 2 nu_L)/E_L - <1/(3K)> ]
///   P = (alpha_f - alpha_m) / (1/(3 K_f) - 1/(3 K_m)).
/// Equal CTEs give that CTE for any moduli. Precondition: K_m != K_f unless alpha_m = alpha_f.
UdCte rosen_hashin_cte(const Phase& matrix, const Phase& fibre, double fibre_fraction, const UdModuli& effective);

/// Schapery's energy-based estimates (R. A. Schapery, J. Compos. Mater. 2 (1968) 380-404):
///   alpha_L = <E alpha> / <E>
///   alpha_T = (1 + nu_m) alpha_m f_m + (1 + nu_f) alpha_f f_f - alpha_L <nu>.
/// alpha_L is exact when nu_m = nu_f; otherwise both are approximations (a cross-check only).
UdCte schapery_cte(const Phase& matrix, const Phase& fibre, double fibre_fraction);

/// Everything the composite study compares with, for one fibre fraction.
struct UdCteResult {
  double axial = 0;          // alpha_L of the CCA (exact for that geometry), 1/K
  double transverse = 0;     // alpha_T of the CCA, 1/K
  Bounds axial_bounds;       // alpha_L over every transversely isotropic UD geometry, 1/K
  Bounds transverse_bounds;  // alpha_T over every transversely isotropic UD geometry, 1/K
  UdCte schapery;            // Schapery's estimates, 1/K
};

/// CCA CTEs (rosen_hashin_cte of cca_moduli) and their bounds over all transversely isotropic
/// geometries (Rosen & Hashin 1970): rosen_hashin_cte of hill_moduli at the two ends of
/// hill_transverse_bulk_modulus_bounds. Both CTEs are monotonic in 1/k_T (see the theory page), so
/// the ends of the k_T interval give the ends of the CTE intervals. For the paper's composite (stiff
/// matrix) the CCA values coincide with one end of each interval.
UdCteResult ud_composite_cte(const Phase& matrix, const Phase& fibre, double fibre_fraction);

}  // namespace cobeam::analytic
