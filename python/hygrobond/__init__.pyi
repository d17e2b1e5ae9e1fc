"""Type stubs of hygrobond: the kernel of the Haber & Kartnig (2020) solid-bridge model.

Every function broadcasts its array-like arguments (float64) and returns
arrays of the broadcast shape, or Python floats/bools for scalar arguments.
Angles in degrees; lengths over the particle diameter dp. Bad input raises
ValueError naming the parameter, its value and its valid range.
"""

from typing import Any, Dict, Literal, Optional, Tuple, TypedDict, Union, overload

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]
BoolArray = npt.NDArray[np.bool_]
Method = Literal["cubic", "exact"]
Validity = Literal["strict", "permissive"]
Geometry = Literal["laplace-young", "toroid"]

ABI_VERSION: Tuple[int, int, int]

@overload
def bulk_state(saturation: float, porosity: float, contact_angle_deg: float = ...,
               validity: Validity = ...) -> Dict[str, Union[float, bool]]: ...
@overload
def bulk_state(saturation: ArrayLike, porosity: ArrayLike, contact_angle_deg: ArrayLike = ...,
               validity: Validity = ...) -> Dict[str, Any]: ...
def bulk_state(saturation: ArrayLike, porosity: ArrayLike, contact_angle_deg: ArrayLike = ...,
               validity: Validity = ...) -> Dict[str, Any]:
    """Equations (2)-(4), (6)-(8): mean_filling_angle_deg, f_pk, extrapolated."""

def toroidal_bridge(f_pk: ArrayLike, gap_ratio: ArrayLike,
                    contact_angle_deg: ArrayLike = ...) -> Dict[str, Any]:
    """Exact toroid (6)-(8): bridge, beta_exact_deg, r1_over_dp, r2_over_dp,
    volume_over_dp3, force_over_pi_gamma_dp (None/NaN past rupture)."""

def toroidal_rupture(f_pk: ArrayLike, contact_angle_deg: ArrayLike = ...) -> Dict[str, Any]:
    """Rupture of the exact toroid: rupture_gap_ratio, rupture_beta_deg."""

def cubic_filling_angle(f_pk: ArrayLike, gap_ratio: ArrayLike, contact_angle_deg: ArrayLike = ...,
                        validity: Validity = ...) -> Dict[str, Any]:
    """Equations (9)-(12): bridge_cubic, beta_cubic_deg, r2_over_dp_cubic,
    rupture_gap_ratio_cubic, extrapolated."""

def bridge_radii(filling_angle_deg: ArrayLike, gap_ratio: ArrayLike,
                 contact_angle_deg: ArrayLike = ...) -> Tuple[Any, Any]:
    """Equations (6)-(7): (r1_over_dp, r2_over_dp)."""

def two_sphere_bridge(gap_ratio: ArrayLike, radius_ratio: ArrayLike = ...,
                      contact_angle_deg: ArrayLike = ..., f_pk: Optional[ArrayLike] = ...,
                      volume_over_dp3: Optional[ArrayLike] = ...,
                      geometry: Geometry = ...) -> Dict[str, Any]:
    """Two spheres (Q = R_small/R_large, lengths over the larger diameter), at
    F_pK (8) or a volume: the exact Laplace-Young bridge or the two-radius
    toroid ((6)-(8) at Q = 1), as `hygrobond bridge --geometry ... --json`:
    bridge, stable, f_pk, filling_angle_large_deg, filling_angle_small_deg,
    neck_radius_over_dp, volume_over_dp3, force_over_pi_gamma_dp,
    rupture_gap_ratio (None/NaN past rupture)."""

def two_sphere_bond(*, saturation: ArrayLike, porosity: ArrayLike, gap_ratio: ArrayLike,
                    storage_time_h: ArrayLike, t63_h: ArrayLike,
                    contact_angle_deg: ArrayLike = ..., solubility: Optional[ArrayLike] = ...,
                    temperature_c: Optional[ArrayLike] = ..., geometry: Geometry = ...,
                    radius_ratio: ArrayLike = ..., validity: Validity = ...) -> Dict[str, Any]:
    """(2)-(14) for two spheres (Q = R_small/R_large, lengths over the larger
    diameter): (2), (4), (6)-(8) for the bulk F_pK, the toroid or
    Laplace-Young bridge at the gap, (13)-(14) on its neck radius; as
    `hygrobond bond --geometry ... --radius-ratio Q --json`: f_pk,
    mean_filling_angle_deg, rupture_gap_ratio, solubility,
    crystallisation_progress, bridge, filling_angle_deg,
    filling_angle_large_deg, filling_angle_small_deg,
    liquid_bridge_radius_over_dp, bond_radius_over_dp, volume_over_dp3,
    extrapolated (None/NaN past rupture), and the inputs."""

def laplace_young_table_bridge(gap_ratio: ArrayLike, radius_ratio: ArrayLike = ...,
                               contact_angle_deg: ArrayLike = ...,
                               f_pk: ArrayLike = ...) -> Dict[str, Any]:
    """The Laplace-Young bridge from the kernel's table (the fast path; Q in
    [0.25, 1], contact angle 0-40 deg, F_pK (8) in [0.1, 18], gap >= -0.01):
    bridge, exact, filling_angle_large_deg, filling_angle_small_deg,
    neck_radius_over_dp, force_over_pi_gamma_dp, rupture_gap_ratio; angles
    within 1e-5 rad of two_sphere_bridge (None/NaN past rupture)."""

@overload
def sorption_moisture_content(relative_humidity_pct: float) -> float: ...
@overload
def sorption_moisture_content(relative_humidity_pct: ArrayLike) -> FloatArray: ...
def sorption_moisture_content(relative_humidity_pct: ArrayLike) -> Any:
    """Table 4: moisture content X (fraction) of urea at RH (%), 12-97 %."""

def saturation_from_moisture(moisture_content: ArrayLike, porosity: ArrayLike,
                             particle_density_kg_m3: ArrayLike,
                             liquid_density_kg_m3: Optional[ArrayLike] = ...) -> Any:
    """Equation (16): saturation S from X (water at 25 °C without a liquid density)."""

def saturation_from_volumes(liquid_volume_m3: ArrayLike, porosity: ArrayLike,
                            total_volume_m3: ArrayLike) -> Any:
    """Equation (1): S = V_liquid / (eps V_total)."""

def moisture_content(liquid_mass_kg: ArrayLike, dry_particle_mass_kg: ArrayLike) -> Any:
    """Equation (15): X = m_liquid / m_particle,dry."""

def water_density(temperature_c: ArrayLike) -> Any:
    """IAPWS saturated-liquid density of water (kg/m^3)."""

def water_surface_tension(temperature_c: ArrayLike) -> Any:
    """IAPWS surface tension of water (N/m)."""

def solubility(temperature_c: ArrayLike) -> Any:
    """Table 3: solubility L (g/g) of urea, 0-100 °C."""

def bond_radius(liquid_bridge_radius: ArrayLike, storage_time_h: ArrayLike, t63_h: ArrayLike,
                solubility: ArrayLike = ...) -> Any:
    """Equations (13)-(14): R_B = L R2 (1 - exp(-t/t63))."""

def normal_stiffness_per_area(youngs_modulus_pa: ArrayLike, diameter_m: ArrayLike) -> Any:
    """Equations (17)-(18): k_N = E / dp (N/m^3)."""

def shear_stiffness_per_area(youngs_modulus_pa: ArrayLike, bond_radius_m: ArrayLike) -> Any:
    """Equations (17), (19): k_T = E / (2 R_B) (N/m^3)."""

def set_threads(n: Optional[int] = ...) -> None:
    """Threads of the array calls (None: HYGROBOND_THREADS or the number of cores)."""

def get_threads() -> int:
    """Threads of the array calls that are given none."""

class PairResult(TypedDict):
    """The keys of `hygrobond bond --json`, plus liquid_volume_over_dp3."""
    saturation: float
    porosity: float
    gap_ratio: float
    storage_time_h: float
    t63_h: float
    method: Method
    f_pk: float
    mean_filling_angle_deg: float
    rupture_gap_ratio: float
    solubility: float
    crystallisation_progress: float
    bridge: bool
    filling_angle_deg: Optional[float]
    liquid_bridge_radius_over_dp: Optional[float]
    bond_radius_over_dp: Optional[float]
    liquid_volume_over_dp3: Optional[float]
    extrapolated: bool
    validity: Validity

class BondSizer:
    """The bond model (2)-(14) for one bulk state, as `hygrobond bond`."""
    saturation: float
    porosity: float
    storage_time_h: float
    t63_h: float
    contact_angle_deg: float
    method: Method
    validity: Validity
    f_pk: float
    mean_filling_angle_deg: float
    rupture_gap_ratio: float
    solubility: float
    crystallisation_progress: float
    extrapolated: bool
    def __init__(self, *, saturation: float, porosity: float, storage_time_h: float,
                 t63_h: float, contact_angle_deg: float = ..., solubility: Optional[float] = ...,
                 temperature_c: Optional[float] = ..., method: Method = ...,
                 validity: Validity = ...) -> None: ...
    def pair(self, gap_ratio: float) -> PairResult:
        """One pair at gap a/dp: the dict of `hygrobond bond --json`."""
    def pairs(self, gap_ratios: ArrayLike, threads: Optional[int] = ...) -> Dict[str, Any]:
        """Many pairs: per-pair keys as arrays (NaN past rupture), bulk keys as scalars;
        on at most `threads` threads (default get_threads()), bit-identical for any count."""
    def bond_radii(self, gap_ratios: ArrayLike, threads: Optional[int] = ...) -> Any:
        """R_B/dp at the gaps, 0 past the rupture distance (threads as in pairs)."""
