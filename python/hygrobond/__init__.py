"""hygrobond: the verified kernel of the Haber & Kartnig (2020) solid-bridge model.

The same compiled Rust kernel as the ``hygrobond`` command and the C ABI
(``libhygrobond_c``), vectorised over numpy arrays: every function broadcasts
its array arguments (float64), returns arrays of the broadcast shape, and
returns Python floats/bools when all arguments are scalars. Angles are in
degrees, lengths over the particle diameter ``dp`` (``gap_ratio = a/dp``).

Bad input raises ``ValueError`` naming the parameter, its value and its
valid range (and the element's flat index for arrays).

Threads: the array loops run without the GIL, on several threads from
16384 elements per thread on (each element is the same call wherever it
runs: the results are bit-identical for any thread count). The count is
``HYGROBOND_THREADS`` (read at import) or else the number of cores;
``set_threads(n)`` changes it, ``BondSizer.pairs``/``bond_radii`` take
their own ``threads=``.

Equations (numbers as in the paper):

==========================  =====================================
``bulk_state``              (2)-(4), (6)-(8)
``toroidal_bridge``         exact toroid (6)-(8), volume, force
``toroidal_rupture``        rupture of the exact toroid
``cubic_filling_angle``     (9)-(12)
``bridge_radii``            (6), (7)
``two_sphere_bridge``       Laplace-Young or two-radius toroid
                            (docs/laplace-young.md; issue 14)
``laplace_young_table_bridge`` Laplace-Young from the kernel's table
                            (the fast path, within 1e-5 rad)
``two_sphere_bond``         (2)-(14) for two spheres, toroid or
                            Laplace-Young, as ``hygrobond bond --geometry``
``saturation_from_volumes`` (1)
``moisture_content``        (15)
``saturation_from_moisture`` (16)
``sorption_moisture_content`` Table 4
``solubility``              Table 3
``bond_radius``             (13), (14)
``normal_stiffness_per_area`` (17), (18)
``shear_stiffness_per_area``  (17), (19)
``BondSizer``               (2)-(14) chained, as ``hygrobond bond``
==========================  =====================================
"""

import numpy as np

from . import _native

__all__ = [
    "ABI_VERSION", "BondSizer", "bulk_state", "toroidal_bridge", "toroidal_rupture",
    "cubic_filling_angle", "bridge_radii", "two_sphere_bridge", "laplace_young_table_bridge",
    "two_sphere_bond",
    "sorption_moisture_content",
    "saturation_from_moisture", "saturation_from_volumes", "moisture_content",
    "water_density", "water_surface_tension", "solubility", "bond_radius",
    "normal_stiffness_per_area", "shear_stiffness_per_area", "set_threads", "get_threads",
]

#: ``(major, minor, patch)`` of the C ABI underneath (docs/embedding.md).
ABI_VERSION = (_native.abi_version() >> 16, (_native.abi_version() >> 8) & 255,
               _native.abi_version() & 255)

_METHODS = {"cubic": 0, "exact": 1}
_VALIDITIES = {"strict": 0, "permissive": 1}
_GEOMETRIES = {"laplace-young": 0, "toroid": 1}


def set_threads(n=None):
    """Threads of the array calls (``None``: back to ``HYGROBOND_THREADS`` or
    the number of cores). Results do not depend on it, only the time."""
    if n is None:
        n = _native.default_threads()
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"threads = {n!r} is out of range; valid: threads >= 1 (an integer)")
    _native.set_threads(int(n))


def get_threads():
    """Threads of the array calls that are given none."""
    return _native.get_threads()


def _threads(n):
    """A call's ``threads=``: ``None`` gives the module's count (0 natively)."""
    if n is None:
        return 0
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"threads = {n!r} is out of range; valid: threads >= 1 (an integer)")
    return int(n)


def _choice(name, value, choices):
    if value not in choices:
        raise ValueError(f"{name} = {value!r} is invalid; valid: {' or '.join(map(repr, choices))}")
    return choices[value]


def _vectorised(native, args, extra=(), bools=()):
    """Broadcast ``args`` to float64, call ``native`` on flat contiguous
    arrays, reshape; Python scalars if every argument was a scalar."""
    arrays = np.broadcast_arrays(*[np.asarray(a, dtype=np.float64) for a in args])
    shape = arrays[0].shape
    flat = [np.ascontiguousarray(a).reshape(-1) for a in arrays]
    outs = native(*flat, *extra)
    single = not isinstance(outs, (list, tuple))
    outs = [outs] if single else list(outs)
    for k in bools:
        outs[k] = outs[k] != 0.0
    outs = [o.reshape(shape) for o in outs]
    if shape == ():
        outs = [o.item() for o in outs]
    return outs[0] if single else outs


def _no_bridge_nan(bridge, *values):
    """NaN (JSON's null) where there is no bridge; scalars become None."""
    if isinstance(bridge, bool):
        return [v if bridge else None for v in values]
    return [np.where(bridge, v, np.nan) for v in values]


def bulk_state(saturation, porosity, contact_angle_deg=0.0, validity="strict"):
    """Mean filling angle (2) with C_delta (4) and the bulk dimensionless
    pressure F_pK (8) at a = 0, as ``hygrobond bridge``.

    Returns a dict with ``mean_filling_angle_deg``, ``f_pk``, ``extrapolated``.
    """
    v = _choice("validity", validity, _VALIDITIES)
    beta, f, ex = _vectorised(_native.bulk_state, (saturation, porosity, contact_angle_deg),
                              (v,), bools=(2,))
    return {"mean_filling_angle_deg": beta, "f_pk": f, "extrapolated": ex}


def toroidal_bridge(f_pk, gap_ratio, contact_angle_deg=0.0):
    """The stable exact toroidal bridge (6)-(8) at pressure F_pK and gap a/dp:
    filling angle, R1/dp, R2/dp, V/dp^3 and F/(pi gamma dp) (gorge method).

    Keys as ``hygrobond bridge --gap-ratio``: ``bridge``, ``beta_exact_deg``,
    ``r1_over_dp``, ``r2_over_dp``, ``volume_over_dp3``,
    ``force_over_pi_gamma_dp``; None/NaN past the rupture distance.
    """
    b, beta, r1, r2, vol, force = _vectorised(
        _native.toroidal_bridge, (f_pk, gap_ratio, contact_angle_deg), bools=(0,))
    beta, r1, r2, vol, force = _no_bridge_nan(b, beta, r1, r2, vol, force)
    return {"bridge": b, "beta_exact_deg": beta, "r1_over_dp": r1, "r2_over_dp": r2,
            "volume_over_dp3": vol, "force_over_pi_gamma_dp": force}


def toroidal_rupture(f_pk, contact_angle_deg=0.0):
    """Rupture point of the exact toroidal isobar F_pK: ``rupture_gap_ratio``
    (largest gap a bridge spans) and ``rupture_beta_deg``."""
    gap, beta = _vectorised(_native.toroidal_rupture, (f_pk, contact_angle_deg))
    return {"rupture_gap_ratio": gap, "rupture_beta_deg": beta}


def cubic_filling_angle(f_pk, gap_ratio, contact_angle_deg=0.0, validity="strict"):
    """Filling angle on the stable branch of the cubic (9)-(12) at F_pK and a/dp.

    Keys as ``hygrobond bridge --gap-ratio``: ``bridge_cubic``,
    ``beta_cubic_deg`` and ``r2_over_dp_cubic`` (neck radius (7) there; both
    None/NaN past the cubic's rupture), ``rupture_gap_ratio_cubic``,
    ``extrapolated``.
    """
    v = _choice("validity", validity, _VALIDITIES)
    b, beta, r2, rup, ex = _vectorised(_native.cubic_filling_angle,
                                       (f_pk, gap_ratio, contact_angle_deg), (v,), bools=(0, 4))
    beta, r2 = _no_bridge_nan(b, beta, r2)
    return {"bridge_cubic": b, "beta_cubic_deg": beta, "r2_over_dp_cubic": r2,
            "rupture_gap_ratio_cubic": rup, "extrapolated": ex}


def bridge_radii(filling_angle_deg, gap_ratio, contact_angle_deg=0.0):
    """Equations (6)-(7): meniscus radius R1/dp and neck radius R2/dp.
    Returns ``(r1_over_dp, r2_over_dp)``."""
    r1, r2 = _vectorised(_native.bridge_radii, (filling_angle_deg, gap_ratio, contact_angle_deg))
    return r1, r2


def two_sphere_bridge(gap_ratio, radius_ratio=1.0, contact_angle_deg=0.0, f_pk=None,
                      volume_over_dp3=None, geometry="laplace-young"):
    """The stable liquid bridge between two spheres, as ``hygrobond bridge
    --geometry GEOMETRY --radius-ratio Q --contact-angle-deg D (--f-pk F |
    --volume-over-dp3 V) --gap-ratio A --json`` (issue 14; docs/laplace-young.md).

    ``radius_ratio`` is Q = R_small/R_large (0.01-1); lengths are over the
    LARGER sphere's diameter dp, so ``gap_ratio`` = a/dp (negative: overlap).
    Give exactly one of ``f_pk`` (the pressure F_pK = p_K dp/gamma, the paper's
    (8) in the two-sphere geometry; 0-200) and ``volume_over_dp3`` (the liquid
    volume; ``geometry="laplace-young"`` only: F_pK is found on the stable
    branch). ``geometry`` is ``"laplace-young"`` (the exact axisymmetric
    meniscus: the Laplace-Young equation ``psi' = cos psi / rho + F_pK`` with
    its first integral, the force ``F/(pi gamma dp) = 2c``) or ``"toroid"``
    (the circular meniscus of Pietsch-Rumpf for two radii, the closed form
    that reduces to (6)-(8) at Q = 1).

    Returns the CLI's keys: ``bridge`` (False past the rupture distance, where
    the bridge's values are None/NaN), ``stable``, ``f_pk``,
    ``filling_angle_large_deg``, ``filling_angle_small_deg``,
    ``neck_radius_over_dp``, ``volume_over_dp3``, ``force_over_pi_gamma_dp``,
    ``rupture_gap_ratio`` (None/NaN on the volume route when no
    pressure-controlled rupture bridge has that volume), and the inputs
    ``radius_ratio``, ``contact_angle_deg``, ``gap_ratio``, ``geometry``.
    The numbers are the CLI's, bit for bit (the same compiled kernel).
    """
    g = _choice("geometry", geometry, _GEOMETRIES)
    if (f_pk is None) == (volume_over_dp3 is None):
        raise ValueError("f_pk and volume_over_dp3 exclude each other: give exactly one")
    if f_pk is not None:
        outs = _vectorised(_native.two_sphere_bridge,
                           (radius_ratio, contact_angle_deg, f_pk, gap_ratio), (g,),
                           bools=(0, 7))
    else:
        if geometry != "laplace-young":
            raise ValueError("volume_over_dp3 is implemented for geometry='laplace-young' only")
        outs = _vectorised(_native.laplace_young_bridge_for_volume,
                           (radius_ratio, contact_angle_deg, volume_over_dp3, gap_ratio),
                           bools=(0, 7))
    bridge, f, b_l, b_s, neck, vol, force, has_rupture, rupture = outs
    b_l, b_s, neck, vol, force = _no_bridge_nan(bridge, b_l, b_s, neck, vol, force)
    if volume_over_dp3 is not None:
        (f,) = _no_bridge_nan(bridge, f)
    (rupture,) = _no_bridge_nan(has_rupture, rupture)
    return {"geometry": geometry, "radius_ratio": radius_ratio,
            "contact_angle_deg": contact_angle_deg, "gap_ratio": gap_ratio,
            "bridge": bridge, "stable": bridge, "f_pk": f,
            "filling_angle_large_deg": b_l, "filling_angle_small_deg": b_s,
            "neck_radius_over_dp": neck, "volume_over_dp3": vol,
            "force_over_pi_gamma_dp": force, "rupture_gap_ratio": rupture}


def two_sphere_bond(*, saturation, porosity, gap_ratio, storage_time_h, t63_h,
                    contact_angle_deg=0.0, solubility=None, temperature_c=None,
                    geometry="toroid", radius_ratio=1.0, validity="strict"):
    """The bond model (2)-(14) for two unequal spheres (issue 14), as
    ``hygrobond bond --geometry GEOMETRY --radius-ratio Q --json`` (keywords
    named as its flags, ``validity="permissive"`` for ``--permissive``; every
    argument but the two choices broadcasts as a numpy array).

    The chain: the mean filling angle (2) with C_delta (4) and the bulk
    pressure F_pK (6)-(8) at a = 0 of equal spheres of the larger diameter
    dp; the stable bridge on that isobar at the gap ``gap_ratio`` = a/dp
    between the larger sphere and the smaller one of ``radius_ratio`` Q =
    R_small/R_large (0.01-1), with ``geometry`` ``"toroid"`` (the circular
    meniscus for two radii, (6)-(8) at Q = 1) or ``"laplace-young"`` (the
    exact axisymmetric meniscus); the bond radius (13)-(14)
    R_B = L R2 (1 - exp(-t/t63)) on its neck radius R2. ``solubility`` (g/g)
    and ``temperature_c`` (urea, Table 3) exclude each other; neither gives
    L = 1, (13). Lengths are over the larger diameter dp
    (docs/size-distribution.md; the C ABI's ``hb_two_sphere_bond`` takes SI
    radii and a reference diameter instead).

    Returns the CLI's keys: ``f_pk``, ``mean_filling_angle_deg``,
    ``rupture_gap_ratio``, ``solubility``, ``crystallisation_progress``,
    ``bridge`` (False past the rupture distance, where the pair's values are
    None/NaN), ``filling_angle_deg`` (the larger sphere's),
    ``filling_angle_large_deg``, ``filling_angle_small_deg``,
    ``liquid_bridge_radius_over_dp`` (R2/dp), ``bond_radius_over_dp``,
    ``volume_over_dp3``, ``extrapolated``, and the inputs. The numbers are
    the CLI's, bit for bit (the same compiled kernel).
    """
    if solubility is not None and temperature_c is not None:
        raise ValueError("solubility and temperature_c exclude each other: give one")
    g = _choice("geometry", geometry, _GEOMETRIES)
    v = _choice("validity", validity, _VALIDITIES)
    if temperature_c is not None:
        L = _vectorised(_native.solubility, (temperature_c,))  # Table 3, as solubility()
    else:
        L = 1.0 if solubility is None else solubility
    outs = _vectorised(_native.two_sphere_bond,
                       (saturation, porosity, contact_angle_deg, storage_time_h, t63_h, L,
                        radius_ratio, gap_ratio), (g, v), bools=(0, 1))
    bridge, extrapolated, f, beta_bar, progress, rupture, b_l, b_s, neck, rb, vol = outs
    b_l, b_s, neck, rb, vol = _no_bridge_nan(bridge, b_l, b_s, neck, rb, vol)
    return {"saturation": saturation, "porosity": porosity, "gap_ratio": gap_ratio,
            "storage_time_h": storage_time_h, "t63_h": t63_h, "geometry": geometry,
            "radius_ratio": radius_ratio, "contact_angle_deg": contact_angle_deg,
            "f_pk": f, "mean_filling_angle_deg": beta_bar, "rupture_gap_ratio": rupture,
            "solubility": L, "crystallisation_progress": progress, "bridge": bridge,
            "filling_angle_deg": b_l, "filling_angle_large_deg": b_l,
            "filling_angle_small_deg": b_s, "liquid_bridge_radius_over_dp": neck,
            "bond_radius_over_dp": rb, "volume_over_dp3": vol, "extrapolated": extrapolated,
            "validity": validity}


def laplace_young_table_bridge(gap_ratio, radius_ratio=1.0, contact_angle_deg=0.0, f_pk=2.0):
    """The stable Laplace-Young bridge between two spheres from the kernel's
    committed table (the fast path for DEM sizing, ``laplace_young::table::lookup``,
    about 1 us per pair; docs/laplace-young.md). The table's ranges:
    ``radius_ratio`` Q = R_small/R_large in [0.25, 1], ``contact_angle_deg``
    in [0, 40], ``f_pk`` (F_pK = p_K dp/gamma, (8)) in [0.1, 18],
    ``gap_ratio`` a/dp >= -0.01 (lengths over the larger sphere's diameter).

    Its filling angles are within 1e-5 rad of ``two_sphere_bridge``'s exact
    solve (measured worst 7.5e-6 rad); gaps within 1e-9 dp of the rupture
    distance are solved exactly (``exact`` True). The volume is not tabulated.

    Returns ``bridge`` (False past the rupture distance, where the bridge's
    values are None/NaN), ``exact``, ``filling_angle_large_deg``,
    ``filling_angle_small_deg``, ``neck_radius_over_dp``,
    ``force_over_pi_gamma_dp``, ``rupture_gap_ratio``, and the inputs.
    """
    bridge, exact, b_l, b_s, neck, force, rupture = _vectorised(
        _native.laplace_young_table_bridge, (radius_ratio, contact_angle_deg, f_pk, gap_ratio),
        bools=(0, 1))
    b_l, b_s, neck, force = _no_bridge_nan(bridge, b_l, b_s, neck, force)
    return {"radius_ratio": radius_ratio, "contact_angle_deg": contact_angle_deg,
            "f_pk": f_pk, "gap_ratio": gap_ratio, "bridge": bridge, "exact": exact,
            "filling_angle_large_deg": b_l, "filling_angle_small_deg": b_s,
            "neck_radius_over_dp": neck, "force_over_pi_gamma_dp": force,
            "rupture_gap_ratio": rupture}


def sorption_moisture_content(relative_humidity_pct):
    """Table 4: moisture content X (fraction) of urea at 25 °C from RH (%), 12-97 %."""
    return _vectorised(_native.sorption_moisture_content, (relative_humidity_pct,))


def saturation_from_moisture(moisture_content, porosity, particle_density_kg_m3,
                             liquid_density_kg_m3=None):
    """Equation (16): S = X (1 - eps)/eps rho_p/rho_l. Without
    ``liquid_density_kg_m3`` the IAPWS density of water at 25 °C (the
    isotherm's temperature) is used, as ``hygrobond moisture``."""
    if liquid_density_kg_m3 is None:
        liquid_density_kg_m3 = water_density(25.0)
    return _vectorised(_native.saturation_from_moisture,
                       (moisture_content, porosity, particle_density_kg_m3, liquid_density_kg_m3))


def saturation_from_volumes(liquid_volume_m3, porosity, total_volume_m3):
    """Equation (1): S = V_liquid / (eps V_total)."""
    return _vectorised(_native.saturation_from_volumes,
                       (liquid_volume_m3, porosity, total_volume_m3))


def moisture_content(liquid_mass_kg, dry_particle_mass_kg):
    """Equation (15): X = m_liquid / m_particle,dry."""
    return _vectorised(_native.moisture_content, (liquid_mass_kg, dry_particle_mass_kg))


def water_density(temperature_c):
    """Density of saturated liquid water (kg/m^3), IAPWS SR1-86(1992)."""
    return _vectorised(_native.water_density, (temperature_c,))


def water_surface_tension(temperature_c):
    """Surface tension of water (N/m), IAPWS R1-76(2014)."""
    return _vectorised(_native.water_surface_tension, (temperature_c,))


def solubility(temperature_c):
    """Table 3: solubility L (g/g) of urea in water at 0-100 °C (linear in ln L)."""
    return _vectorised(_native.solubility, (temperature_c,))


def bond_radius(liquid_bridge_radius, storage_time_h, t63_h, solubility=1.0):
    """Equation (14): R_B = L R2 (1 - exp(-t_storage/t63)); (13) for L = 1."""
    return _vectorised(_native.bond_radius,
                       (liquid_bridge_radius, storage_time_h, t63_h, solubility))


def normal_stiffness_per_area(youngs_modulus_pa, diameter_m):
    """Equations (17)-(18): bond normal stiffness k_N = E / dp (N/m^3)."""
    return _vectorised(_native.normal_stiffness_per_area, (youngs_modulus_pa, diameter_m))


def shear_stiffness_per_area(youngs_modulus_pa, bond_radius_m):
    """Equations (17), (19): bond shear stiffness k_T = E / (2 R_B) (N/m^3)."""
    return _vectorised(_native.shear_stiffness_per_area, (youngs_modulus_pa, bond_radius_m))


def _number(name, value):
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} = {value!r} is not a number") from None


class BondSizer:
    """The bond model (2)-(14) for one bulk state, sized once; ``pair`` and
    ``pairs`` size pairs at their gaps, as ``hygrobond bond`` (same keyword
    names as its flags, same result keys as ``hygrobond bond --json``).

    ``solubility`` (g/g) and ``temperature_c`` (urea, Table 3) exclude each
    other; neither gives L = 1, equation (13). ``method`` is ``"cubic"``
    (9)-(12) or ``"exact"`` (the exact toroid); ``validity`` ``"strict"`` or
    ``"permissive"`` (out-of-validity inputs computed, flagged ``extrapolated``).
    """

    def __init__(self, *, saturation, porosity, storage_time_h, t63_h, contact_angle_deg=0.0,
                 solubility=None, temperature_c=None, method="cubic", validity="strict"):
        if solubility is not None and temperature_c is not None:
            raise ValueError("solubility and temperature_c exclude each other: give one")
        m = _choice("method", method, _METHODS)
        v = _choice("validity", validity, _VALIDITIES)
        source = 1 if temperature_c is not None else 0
        self.saturation = _number("saturation", saturation)
        self.porosity = _number("porosity", porosity)
        self.storage_time_h = _number("storage_time_h", storage_time_h)
        self.t63_h = _number("t63_h", t63_h)
        self.contact_angle_deg = _number("contact_angle_deg", contact_angle_deg)
        self.method, self.validity = method, validity
        self._native = _native.NativeSizer(
            self.saturation, self.porosity, self.contact_angle_deg, self.storage_time_h,
            self.t63_h, 1.0 if solubility is None else _number("solubility", solubility),
            0.0 if temperature_c is None else _number("temperature_c", temperature_c),
            source, m, v)
        (self.f_pk, self.mean_filling_angle_deg, self.rupture_gap_ratio, self.solubility,
         self.crystallisation_progress, self.extrapolated) = self._native.info()

    def _bulk(self):
        return {
            "saturation": self.saturation, "porosity": self.porosity,
            "storage_time_h": self.storage_time_h, "t63_h": self.t63_h, "method": self.method,
            "f_pk": self.f_pk, "mean_filling_angle_deg": self.mean_filling_angle_deg,
            "rupture_gap_ratio": self.rupture_gap_ratio, "solubility": self.solubility,
            "crystallisation_progress": self.crystallisation_progress,
            "extrapolated": self.extrapolated, "validity": self.validity,
        }

    def pair(self, gap_ratio):
        """One pair at gap a/dp (negative: overlap): the dict of
        ``hygrobond bond --json`` (None past the rupture distance) plus
        ``liquid_volume_over_dp3``."""
        g = _number("gap_ratio", gap_ratio)
        bridge, beta, r2, rb, vol = self._native.pair(g)
        out = self._bulk()
        out.update({
            "gap_ratio": g, "bridge": bridge,
            "filling_angle_deg": beta if bridge else None,
            "liquid_bridge_radius_over_dp": r2 if bridge else None,
            "bond_radius_over_dp": rb if bridge else None,
            "liquid_volume_over_dp3": vol if bridge else None,
        })
        return out

    def pairs(self, gap_ratios, threads=None):
        """Many pairs: the keys of ``pair``, the per-pair ones as arrays of the
        shape of ``gap_ratios`` (NaN past the rupture distance, ``bridge`` a
        bool array), the bulk ones as scalars. ``threads``: at most this many
        threads (default ``get_threads()``); the results do not depend on it."""
        g = np.asarray(gap_ratios, dtype=np.float64)
        bridge, beta, r2, rb, vol = _vectorised(self._native.pairs, (g,), (_threads(threads),),
                                                bools=(0,))
        beta, r2, rb, vol = _no_bridge_nan(np.asarray(bridge), beta, r2, rb, vol)
        out = self._bulk()
        out.update({"gap_ratio": g, "bridge": np.asarray(bridge), "filling_angle_deg": beta,
                    "liquid_bridge_radius_over_dp": r2, "bond_radius_over_dp": rb,
                    "liquid_volume_over_dp3": vol})
        return out

    def bond_radii(self, gap_ratios, threads=None):
        """Bond radii R_B/dp at gaps a/dp, 0 past the rupture distance: the
        lean array call for a DEM code's bond creation. ``threads``: as in
        ``pairs``."""
        return _vectorised(self._native.bond_radii, (gap_ratios,), (_threads(threads),))

    def __repr__(self):
        return (f"BondSizer(saturation={self.saturation!r}, porosity={self.porosity!r}, "
                f"storage_time_h={self.storage_time_h!r}, t63_h={self.t63_h!r}, "
                f"contact_angle_deg={self.contact_angle_deg!r}, method={self.method!r}, "
                f"validity={self.validity!r})")
