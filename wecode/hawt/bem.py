"""Section 3.10.1.3: rotor performance by blade element momentum theory, (3.117)-(3.136).

Element relations of the book (Methods 1 and 2, the Prandtl tip loss factor, the local thrust
coefficient with the high-induction branch, the power coefficient sum) as small vectorised
functions, and :class:`Rotor`, which solves every element at every operating point at once.

The production solver (``method="bracketed"``, alias ``2``) solves one residual in the angle of
the relative wind φ for every element, the way CCBlade does (Ning 2014): for a trial φ the angle of attack, the
airfoil coefficients, the tip loss factor and the induction factors follow from the book's
Method 2 update formulas (3.128)-(3.133), and

.. math::

    R(\\varphi) = \\frac{\\sin\\varphi}{1-a(\\varphi)}
                 - \\frac{\\cos\\varphi}{\\lambda_r\\,(1 + a'(\\varphi))}

is zero exactly when (3.127) holds, i.e. at a fixed point of the book's iteration.  With
:math:`a = k/(1+k)`, :math:`k = \\sigma' C_l\\cos\\varphi/(4F\\sin^2\\varphi)` and
:math:`1/(1+a') = 1 - \\sigma' C_l/(4F\\cos\\varphi)` the residual is written without any
division by :math:`1-a` or :math:`\\cos\\varphi`, so it is finite on all of (0, π/2].

R can have more than one root.  As φ → 0 the pure momentum relation (3.131) drives a → 1 and
R → +∞, so below the physical root R turns negative and comes back: a second, spurious root
with a close to 1 (the turbulent-wake state that momentum theory cannot describe).  A naive
solver that brackets from small φ finds it.  The solver scans a grid of φ over (0, π/2] for
every element (R = A(φ) − B(φ)/λ_r with A, B tabulated once per element and blade pitch, so
the scan of a whole sweep is one comparison per grid point), tries the sign changes of the
momentum branch and of the high-thrust branch from the **largest φ** down (the root of least induction; at
φ = π/2, a = 0 and R = 1 > 0), refines each by a safeguarded regula falsi (Illinois), and
accepts it only if the residual is zero to tolerance there (a sign change at a jump is not a
root) and the branch's condition holds.  Of the two branches the solution of larger φ is
taken.  Elements with no windmill solution are tried in the propeller brake range
(−π/4, 0) and then in (π/2, π); elements with no root at all are flagged in ``converged``.

The high-thrust relation is Buhl's (2005) form of (3.132) by default (identical at F = 1, and
continuous with momentum theory for every F); ``high_induction="book"`` uses (3.132) as
printed, whose branches do not meet for F < 0.96 (see the errata).

The residual and every element output come from one kernel,
``element_state`` of the private module ``_bem_kernel``; the methods live in ``_bem_solve``,
which solves sweeps in blocks of operating points so that
memory stays flat.  :meth:`Rotor.operating_point` gives the dimensional outputs.

References
----------
Manwell, J. F., McGowan, J. G., Rogers, A. L. (2009) *Wind Energy Explained*, 2nd ed., Wiley,
Section 3.10.1.3.

Ning, S. A. (2014) A simple solution method for the blade element momentum equations with
guaranteed convergence. *Wind Energy* 17, 1327-1345.
"""
from __future__ import annotations

import dataclasses
import warnings

import numpy as np

from . import _bem_solve
from .._errors import NoSolutionError
from .._validation import (as_float_array, check_flag, check_not_empty, check_positive,
                           check_range, scalar_or_array)
from ..constants import AIR_DENSITY
from ._bem_kernel import HIGH_THRUST_SWITCH, Options
from ._checks import MAX_TSR, check_angle_deg, check_blades, check_tsr
from .elements import (local_solidity, required_lift_coefficient, relative_wind_angle_deg,  # noqa: F401
                       tip_loss_factor, axial_induction_final, initial_axial_induction,
                       initial_angular_induction, relative_wind_angle_from_induction,
                       angle_of_attack_deg, local_thrust_coefficient, axial_induction,
                       axial_induction_high_thrust, angular_induction, power_coefficient,
                       equal_element_local_speed_ratio_step, power_coefficient_equal_elements)
from ..airfoils import Airfoil, LinearAirfoil, check_airfoil

__all__ = ["local_solidity", "required_lift_coefficient", "relative_wind_angle_deg",
           "tip_loss_factor", "axial_induction_final", "initial_axial_induction",
           "initial_angular_induction", "relative_wind_angle_from_induction", "angle_of_attack_deg",
           "local_thrust_coefficient", "axial_induction", "axial_induction_high_thrust",
           "angular_induction", "power_coefficient", "equal_element_local_speed_ratio_step",
           "power_coefficient_equal_elements", "Rotor", "BEMSolution", "OperatingPoint", "HIGH_THRUST_SWITCH",
           "BEMConvergenceError", "MAX_TSR",
           "method1_graphical_solution"]



# ------------------------------------------------------------------ the rotor

class _Airfoils:
    """The airfoils of a rotor's elements, grouped by object (the solver's airfoil interface).

    ``groups`` lists (airfoil, element indices) once per distinct object; calling the object
    gives C_l and C_d at angles of attack α [deg] of given elements.  Tables
    (:class:`~wecode.Airfoil`) of all groups are joined into one, shifted apart in α, so that
    every element is looked up by one ``numpy.interp`` each for C_l and C_d; linear airfoils
    are evaluated in closed form; any other object through its own ``cl``/``cd``.
    """

    def __init__(self, airfoil, n):
        items = list(airfoil) if isinstance(airfoil, (list, tuple)) else [airfoil] * n
        if len(items) != n:
            raise ValueError(f"airfoil must be one object or one per element ({n}), "
                             f"got {len(items)}")
        for a in items:
            check_airfoil(a, "airfoil")
        self._items = items
        uniq = {}
        for i, a in enumerate(items):
            uniq.setdefault(id(a), (a, []))[1].append(i)
        self.groups = [(a, np.array(idx)) for a, idx in uniq.values()]
        self.group_of = np.empty(n, int)
        for g, (_, idx) in enumerate(self.groups):
            self.group_of[idx] = g
        self._table = self._joined_table()

    def _joined_table(self):
        """(α, C_l, C_d, per-element shift, lower and upper α) of all groups, or None."""
        if len(self.groups) == 1 or not all(type(a) is Airfoil for a, _ in self.groups):
            return None
        xs, cls, cds, shift, lo, hi = [], [], [], [], [], []
        offset = 0.0
        for a, _ in self.groups:
            off = offset - a.alpha_deg[0]
            xs.append(a.alpha_deg + off)
            cls.append(a._cl)
            cds.append(a._cd)
            shift.append(off)
            lo.append(a.alpha_deg[0])
            hi.append(a.alpha_deg[-1])
            offset = xs[-1][-1] + 1.0
        g = self.group_of
        return (np.concatenate(xs), np.concatenate(cls), np.concatenate(cds),
                np.array(shift)[g], np.array(lo)[g], np.array(hi)[g])

    def foil(self, i):
        """The airfoil of element ``i``."""
        return self._items[i]

    def linear_groups(self):
        """``groups``, after checking that every airfoil is a :class:`LinearAirfoil`."""
        if not all(isinstance(a, LinearAirfoil) for a, _ in self.groups):
            raise ValueError("method='simplified' needs LinearAirfoil airfoils")
        return self.groups

    def design_lift_coefficients(self):
        """C_l at each element's design point [-], NaN where it has none."""
        out = np.empty(self.group_of.size)
        for a, idx in self.groups:
            out[idx] = _design_lift_coefficient(a)
        return out

    @staticmethod
    def _eval(a, alpha):
        if type(a) is Airfoil:
            return np.interp(alpha, a.alpha_deg, a._cl), np.interp(alpha, a.alpha_deg, a._cd)
        if type(a) is LinearAirfoil:
            return (a.cl0 + a.cl_alpha_per_deg * alpha,
                    a.cd0 + a.cd_alpha1 * alpha + a.cd_alpha2 * alpha**2)
        return np.asarray(a.cl(alpha), float), np.asarray(a.cd(alpha), float)

    def __call__(self, alpha_deg, el):
        """C_l, C_d at ``alpha_deg`` [deg] of the elements ``el`` (broadcast against it)."""
        alpha_deg = np.asarray(alpha_deg, float)
        if len(self.groups) == 1:
            return self._eval(self.groups[0][0], alpha_deg)
        el = np.broadcast_to(el, alpha_deg.shape)
        if self._table is not None:
            x, cl, cd, shift, lo, hi = self._table
            a = np.minimum(np.maximum(alpha_deg, lo[el]), hi[el]) + shift[el]
            return np.interp(a, x, cl), np.interp(a, x, cd)
        cl = np.empty_like(alpha_deg)
        cd = np.empty_like(alpha_deg)
        g_of = self.group_of[el]
        for g, (a, _) in enumerate(self.groups):
            m = g_of == g
            if m.any():
                cl[m], cd[m] = self._eval(a, alpha_deg[m])
        return cl, cd


def _design_lift_coefficient(foil):
    """C_l at the airfoil's design point, NaN where it has none (no lift, or no method)."""
    design_point = getattr(foil, "design_point", None)
    if design_point is None:
        return np.nan
    try:
        cl = float(design_point().cl)
    except ValueError:          # no table point with C_l > 0: a section without lift
        return np.nan
    return cl if cl > 0 else np.nan


@dataclasses.dataclass(frozen=True)
class BEMSolution:
    """Element solution of a rotor at one or several operating points.

    Element arrays have shape (n_operating_points, n_elements), or (n_elements,) when a
    single tip speed ratio and pitch were given; ``cp``, ``cp_3_134``, ``ct`` and
    ``unconverged_elements`` have one value per operating point (Python numbers for a single
    one).  An element that did not converge (or that only the propeller brake state solves)
    has ``converged`` False and NaN in every field; the rotor sums of its operating point are
    NaN, and ``unconverged_elements`` counts such elements.
    """

    tsr: np.ndarray            #: tip speed ratio λ [-]
    pitch_deg: np.ndarray      #: blade (tip) pitch θ_p,0 [deg]
    r: np.ndarray              #: element radii [m]
    local_tsr: np.ndarray      #: λ_r [-]
    solidity: np.ndarray       #: σ' [-]
    a: np.ndarray              #: axial induction factor [-]
    a_prime: np.ndarray        #: angular induction factor [-]
    phi_deg: np.ndarray        #: angle of the relative wind [deg]
    alpha_deg: np.ndarray      #: angle of attack [deg]
    cl: np.ndarray             #: lift coefficient [-]
    cd: np.ndarray             #: drag coefficient [-]
    F: np.ndarray              #: tip loss factor [-]
    ct_local: np.ndarray       #: local thrust coefficient (3.130) [-]
    converged: np.ndarray      #: True where the element equations are satisfied to tolerance
    high_induction: np.ndarray  #: True where the high-thrust relation is used ((3.132) or Buhl's)
    propeller_brake: np.ndarray  #: True where only a propeller brake state (φ < 0, a > 1) solves the element (flagged)
    element_method: np.ndarray  #: method that solved each element (1 or 2; 2 where Method 1 gave a > 0.4)
    c_normal: np.ndarray       #: force coefficient normal to the rotor plane, C_l cosφ + C_d sinφ (0 where F = 0)
    c_tangential: np.ndarray   #: force coefficient tangential (torque direction), C_l sinφ − C_d cosφ (0 where F = 0)
    w: np.ndarray              #: relative wind speed over the free-stream speed, U_rel/U [-]
    cp: np.ndarray             #: power coefficient from the blade element torque, P/(½ρπR²U³) [-]
    cp_3_134: np.ndarray       #: power coefficient by the book's sum (3.134); elements not in the momentum state by their torque [-]
    ct: np.ndarray             #: rotor thrust coefficient from the blade element thrust, T/(½ρπR²U²) [-]
    unconverged_elements: np.ndarray  #: number of flagged elements at each operating point

    @classmethod
    def from_fields(cls, fields, r, scalar):
        """The solution from the solver's arrays; one operating point's values if ``scalar``."""
        if scalar:
            fields = {k: (v[0] if v.ndim == 2 else v[0].item()) for k, v in fields.items()}
        return cls(r=r, **fields)


@dataclasses.dataclass(frozen=True)
class OperatingPoint:
    """Dimensional outputs of a rotor at wind speeds, rotor speeds and pitches.

    Every field is shaped like the broadcast inputs of :meth:`Rotor.operating_point`
    (Python floats, and a bool, for scalar inputs).
    """

    wind_speed: np.ndarray       #: free-stream speed U [m/s]
    rotor_speed_rpm: np.ndarray  #: rotor speed [rpm]
    pitch_deg: np.ndarray        #: blade pitch θ_p,0 [deg]
    air_density: np.ndarray      #: ρ [kg/m³]
    tsr: np.ndarray              #: tip speed ratio λ = ΩR/U [-]
    torque: np.ndarray           #: low-speed shaft torque Q = P/Ω [N·m]
    power: np.ndarray            #: rotor power P = C_P ½ρπR²U³ [W]
    thrust: np.ndarray           #: rotor thrust T = C_T ½ρπR²U² [N]
    cp: np.ndarray               #: power coefficient from the blade element torque [-] (as BEMSolution.cp)
    ct: np.ndarray               #: rotor thrust coefficient (blade element thrust) [-] (as BEMSolution.ct)
    cp_3_134: np.ndarray         #: power coefficient by the book's sum (3.134) [-]
    converged: np.ndarray        #: True where every element converged
    unconverged_elements: np.ndarray  #: number of elements that did not converge

    @classmethod
    def from_solution(cls, rotor, u, n, p, rho, lam, out):
        """The operating points from the solver's ``cp``, ``ct``, ``cp_3_134`` and
        ``unconverged_elements`` (NaN outputs where an element was flagged)."""
        shape = u.shape
        q = 0.5 * rho * u**2 * np.pi * rotor.radius**2
        cp, ct = out["cp"].reshape(shape), out["ct"].reshape(shape)
        power = cp * q * u
        bad = out["unconverged_elements"].reshape(shape)
        vals = dict(wind_speed=u, rotor_speed_rpm=n, pitch_deg=p, air_density=rho, tsr=lam,
                    torque=power / (n * np.pi / 30.0), power=power, thrust=ct * q, cp=cp, ct=ct,
                    cp_3_134=out["cp_3_134"].reshape(shape))
        vals = {k: scalar_or_array(v) for k, v in vals.items()}
        if shape:
            return cls(**vals, converged=bad == 0, unconverged_elements=bad)
        return cls(**vals, converged=bool(bad == 0), unconverged_elements=int(bad))

    def to_frame(self):
        """One row per operating point (flattened), as a :class:`pandas.DataFrame`.

        Columns ``wind_speed_ms``, ``rotor_speed_rpm``, ``pitch_deg``, ``air_density``,
        ``tsr``, ``cp``, ``cp_3_134``, ``ct``, ``power_W``, ``torque_Nm``, ``thrust_N``,
        ``converged``, ``unconverged_elements``; ``frame.attrs["shape"]`` is the input shape.
        """
        import pandas as pd
        cols = dict(wind_speed_ms=self.wind_speed, rotor_speed_rpm=self.rotor_speed_rpm,
                    pitch_deg=self.pitch_deg, air_density=self.air_density, tsr=self.tsr,
                    cp=self.cp, cp_3_134=self.cp_3_134, ct=self.ct, power_W=self.power,
                    torque_Nm=self.torque, thrust_N=self.thrust, converged=self.converged,
                    unconverged_elements=self.unconverged_elements)
        frame = pd.DataFrame({k: np.ravel(v) for k, v in cols.items()})
        frame.attrs["shape"] = np.shape(self.wind_speed)
        return frame


def _check_flags(**flags):
    """``ValueError`` naming a switch (``tip_loss``, ``induction_drag``) that is not a bool."""
    for name, value in flags.items():
        check_flag(name, value)


def _check_rotor_inputs(radius, blades, r, chord, twist_deg, hub_radius):
    R = float(check_positive("radius", radius))
    b = float(check_blades(blades))
    h = float(check_range("hub_radius", hub_radius, 0.0, R, high_inclusive=False))
    rr = check_range("r", r, h, R, low_inclusive=False).ravel()
    if rr.size < 1:
        raise ValueError("r must have at least one element")
    if np.any(np.diff(rr) <= 0):
        raise ValueError("r must be strictly increasing")
    c = check_positive("chord", chord).ravel()
    tw = check_angle_deg("twist_deg", twist_deg).ravel()
    c = np.broadcast_to(c, rr.shape).astype(float) if c.size == 1 else c
    tw = np.broadcast_to(tw, rr.shape).astype(float) if tw.size == 1 else tw
    if c.size != rr.size or tw.size != rr.size:
        raise ValueError(f"arrays must have the same length: r has {rr.size}, chord has "
                         f"{c.size}, twist_deg has {tw.size}")
    return R, b, h, rr, c, tw


def _element_widths(r, radius, hub_radius):
    """Widths of the elements centred on ``r``: edges halfway between neighbours."""
    if r.size == 1:
        return np.array([radius - hub_radius])
    mid = 0.5 * (r[1:] + r[:-1])
    first = max(hub_radius, r[0] - (mid[0] - r[0]))
    last = min(radius, r[-1] + (r[-1] - mid[-1]))
    edges = np.concatenate([[first], mid, [last]])
    return np.diff(edges)


class Rotor:
    """A horizontal axis rotor for blade element momentum analysis.

    Parameters
    ----------
    radius : float
        Rotor (tip) radius R [m], > 0.
    blades : int
        Number of blades B, ≥ 1.
    r : array_like
        Element (midpoint) radii [m], strictly increasing, in (hub_radius, R].
    chord : array_like
        Chord of each element [m], > 0.
    twist_deg : array_like
        Twist θ_T of each element relative to the tip [deg]; the section pitch is
        θ_p,i = θ_T,i + θ_p,0 with the blade pitch θ_p,0 given at solve time.
    airfoil : Airfoil or LinearAirfoil or sequence
        One airfoil for all elements, or one per element.  Any object with
        ``cl(alpha_deg)`` and ``cd(alpha_deg)`` works.
    hub_radius : float, default 0
        Radius where the blade starts [m]; the first element's inner edge is not placed below it.
    dr : array_like, optional
        Element widths [m] for the sums (default: edges halfway between the radii, the first
        and last element symmetric about their radius, clipped to [hub_radius, R]).

    Examples
    --------
    >>> import numpy as np, wecode
    >>> foil = wecode.LinearAirfoil(0.368, 0.0942, 0.00994, 0.000259, 0.0001055)
    >>> r = np.linspace(0.75, 4.75, 9)
    >>> rotor = wecode.hawt.Rotor(5.0, 3, r, 0.3, 10 * (1 - r / 5), foil)
    >>> bool(0 < rotor.cp(7.0) < 16 / 27)
    True
    """

    def __init__(self, radius, blades, r, chord, twist_deg, airfoil, hub_radius=0.0, dr=None):
        (self.radius, self.blades, self.hub_radius, self.r, self.chord,
         self.twist_deg) = _check_rotor_inputs(radius, blades, r, chord, twist_deg, hub_radius)
        self.n_elements = self.r.size
        self.airfoils = _Airfoils(airfoil, self.n_elements)
        self.airfoil = airfoil
        if dr is None:
            self.dr = _element_widths(self.r, self.radius, self.hub_radius)
        else:
            self.dr = check_positive("dr", dr).ravel()
            if self.dr.size != self.n_elements:
                raise ValueError(f"arrays must have the same length: r has {self.n_elements}, "
                                 f"dr has {self.dr.size}")
        self.r_over_R = self.r / self.radius
        self.solidity = local_solidity(self.blades, self.chord, self.r)

    def __repr__(self) -> str:
        return (f"Rotor(R={self.radius:g} m, B={self.blades:g}, {self.n_elements} elements, "
                f"r = {self.r[0]:g}..{self.r[-1]:g} m)")

    # -------------------------------------------------------------- operating points
    def _operating_points(self, tsr, pitch_deg):
        lam = check_not_empty("tsr", check_tsr("tsr", tsr))
        pitch = check_not_empty("pitch_deg", check_angle_deg("pitch_deg", pitch_deg))
        scalar = lam.ndim == 0 and pitch.ndim == 0
        try:
            lam, pitch = np.broadcast_arrays(np.atleast_1d(lam), np.atleast_1d(pitch))
        except ValueError:
            raise ValueError("tsr and pitch_deg must broadcast to one shape") from None
        return lam.ravel().astype(float), pitch.ravel().astype(float), scalar

    # -------------------------------------------------------------- solving
    def solve(self, tsr, pitch_deg=0.0, *, method="bracketed", tip_loss=True,
              induction_drag=False, high_induction_model="buhl", max_iter=None,
              relaxation=None) -> BEMSolution:
        """Solve every element at every operating point.

        Parameters
        ----------
        tsr : float or array_like
            Tip speed ratio(s) λ [-], > 0.
        pitch_deg : float or array_like, default 0
            Blade pitch θ_p,0 [deg] (broadcast against ``tsr``).
        method : {"bracketed", "method1", "fixed_point", "simplified"}, default "bracketed"
            ``"bracketed"`` (alias ``2``): the robust bracketed solve of the Method 2
            equations (3.127)-(3.133); ``"method1"`` (alias ``1``): Method 1,
            (3.117)-(3.123), elements with a > 0.4 re-solved by the bracketed Method 2
            (``BEMSolution.method`` says which); ``"fixed_point"``: the book's Method 2
            iteration itself (the reference; elements where it does not converge are
            flagged); ``"simplified"``: Section 3.11 (needs :class:`LinearAirfoil` airfoils),
            with the same hand-over to Method 2 as Method 1.
        tip_loss : bool, default True
            Include the Prandtl tip loss factor (3.120)/(3.128); F = 1 otherwise.
        induction_drag : bool, default False
            Include drag in the induction (C_l cosφ + C_d sinφ and C_l sinφ − C_d cosφ in
            place of C_l cosφ and C_l sinφ in (3.131) and (3.133)), as CCBlade and AeroDyn
            do.  The book neglects it (and Method 1 and the simplified method cannot take it).
        high_induction_model : {"buhl", "book"}, default "buhl"
            The turbulent-wake (high thrust) relation.  "buhl": Buhl's (2005)
            :math:`C_T = 8/9 + (4F - 40/9)a + (50/9 - 4F)a^2` for a > 0.4, which at F = 1 is
            (3.132) of the book to its printed digits and joins momentum theory smoothly at
            a = 0.4 for every F (Ning 2014).  "book": (3.132) as printed, where
            C_T,r > 0.96.  For F < 0.96 its branches do not meet, and heavily loaded tip
            elements may have no windmill-state solution; the solver then falls back to the
            propeller brake state (``propeller_brake``) or flags the element.
        max_iter : int, optional
            Iterations of ``method="fixed_point"`` (default 2000); only for that method.
        relaxation : float, optional
            Under-relaxation of ``method="fixed_point"`` in (0, 1] (default 1); only for it.

        Returns
        -------
        BEMSolution

        Raises
        ------
        ValueError
            Bad operating points, or an unknown or inapplicable option (named), before any
            solving.
        """
        _check_flags(tip_loss=tip_loss, induction_drag=induction_drag)
        name, extra = _bem_solve.check_options(self, method, induction_drag,
                                               high_induction_model, max_iter, relaxation)
        lam, pitch, scalar = self._operating_points(tsr, pitch_deg)
        opts = Options(bool(tip_loss), bool(induction_drag), high_induction_model)
        out = _bem_solve.solve(self, lam, pitch, name, opts, **extra)
        return BEMSolution.from_fields(out, self.r, scalar)

    def cp(self, tsr, pitch_deg=0.0, *, method="bracketed", tip_loss=True, induction_drag=False,
           formula="torque", high_induction_model="buhl", errors="flag"):
        """Power coefficient at each tip speed ratio (and pitch).

        Solved in blocks of operating points, keeping only C_P, so that memory stays flat
        for sweeps of any size.

        Parameters
        ----------
        tsr, pitch_deg, method, tip_loss, induction_drag, high_induction_model
            As for :meth:`solve`.
        formula : {"torque", "3.134"}
            The blade element torque (default, ``BEMSolution.cp``),
            :math:`C_P = (B\\lambda/\\pi R^3)\\sum_i w_i^2 c_i C_{t,i} r_i\\,\\Delta r_i`,
            or the book's sum (3.134) (``BEMSolution.cp_3_134``).  They are equal where drag
            is left out of the induction and no element is in the high-induction state.
        errors : {"flag", "raise"}, default "flag"
            At an operating point with an element that did not converge: NaN and a
            ``RuntimeWarning`` saying how many points ("flag"), or
            :class:`BEMConvergenceError` ("raise").

        Returns
        -------
        numpy.ndarray or float
            C_P [-]; NaN (flagged) where an element did not converge.
        """
        field = {"3.134": "cp_3_134", "torque": "cp"}.get(formula)
        if field is None:
            raise ValueError(f"formula must be 'torque' or '3.134', got {formula!r}")
        if errors not in ("flag", "raise"):
            raise ValueError(f"errors must be 'flag' or 'raise', got {errors!r}")
        _check_flags(tip_loss=tip_loss, induction_drag=induction_drag)
        name, extra = _bem_solve.check_options(self, method, induction_drag,
                                               high_induction_model, None, None)
        lam, pitch, scalar = self._operating_points(tsr, pitch_deg)
        opts = Options(bool(tip_loss), bool(induction_drag), high_induction_model)
        out = _bem_solve.solve(self, lam, pitch, name, opts, fields=(field,), **extra)[field]
        _report_unconverged(out, errors)
        return float(out[0]) if scalar else out

    # -------------------------------------------------------------- dimensional outputs
    def operating_point(self, wind_speed, rotor_speed_rpm, pitch_deg=0.0,
                        air_density=AIR_DENSITY, *, method="bracketed", tip_loss=True,
                        induction_drag=False, high_induction_model="buhl") -> "OperatingPoint":
        r"""Torque, power and thrust at wind speeds and rotor speeds: the rotor's outputs.

        .. math:: \lambda &= \frac{\Omega R}{U}, \quad Q = \frac{P}{\Omega}, \\
                  P &= C_P\,\tfrac12\rho\pi R^2U^3, \\
                  T &= C_T\,\tfrac12\rho\pi R^2U^2

        with C_P from the blade element torque,
        :math:`Q = B\sum_i \tfrac12\rho W_i^2 c_i (C_l\sin\varphi - C_d\cos\varphi)_i r_i
        \Delta r_i` (``BEMSolution.cp``), and C_T from the blade element thrust.

        Parameters
        ----------
        wind_speed : array_like
            Free-stream speed U [m/s], > 0.
        rotor_speed_rpm : array_like
            Rotor speed [rpm], > 0 (broadcast against ``wind_speed``).
        pitch_deg : array_like, default 0
            Blade pitch θ_p,0 [deg] (broadcast too).
        air_density : array_like, default ``wecode.constants.AIR_DENSITY``
            ρ [kg/m³], > 0 (broadcast too).
        method, tip_loss, high_induction_model
            As for :meth:`solve`.
        induction_drag : bool, default False
            Drag left out of the induction, as in the book and in FAST/AeroDyn's Phase VI
            model (the one default of every dimensional output).

        Returns
        -------
        OperatingPoint
            Shaped like the broadcast inputs; Python floats for scalar inputs.
        """
        u = check_not_empty("wind_speed", check_positive("wind_speed", wind_speed))
        n = check_not_empty("rotor_speed_rpm", check_positive("rotor_speed_rpm", rotor_speed_rpm))
        rho = check_not_empty("air_density", check_positive("air_density", air_density))
        p = check_not_empty("pitch_deg", check_angle_deg("pitch_deg", pitch_deg))
        try:
            u, n, p, rho = np.broadcast_arrays(u, n, p, rho)
        except ValueError:
            raise ValueError("wind_speed, rotor_speed_rpm, pitch_deg and air_density must "
                             "broadcast to one shape") from None
        omega = n * np.pi / 30.0
        lam = omega * self.radius / u
        check_tsr("tip speed ratio ΩR/U", lam)
        _check_flags(tip_loss=tip_loss, induction_drag=induction_drag)
        name, extra = _bem_solve.check_options(self, method, induction_drag,
                                               high_induction_model, None, None)
        opts = Options(bool(tip_loss), bool(induction_drag), high_induction_model)
        out = _bem_solve.solve(self, lam.ravel(), p.ravel().astype(float), name, opts,
                               fields=("cp", "cp_3_134", "ct", "unconverged_elements"), **extra)
        return OperatingPoint.from_solution(self, u, n, p, rho, lam, out)

    def torque(self, wind_speed, rotor_speed_rpm, pitch_deg=0.0, air_density=AIR_DENSITY,
               **options):
        """Low-speed shaft torque Q [N·m]: ``operating_point(...).torque`` (same arguments)."""
        return self.operating_point(wind_speed, rotor_speed_rpm, pitch_deg, air_density,
                                    **options).torque

    def power(self, wind_speed, rotor_speed_rpm, pitch_deg=0.0, air_density=AIR_DENSITY,
              **options):
        """Rotor power P [W]: ``operating_point(...).power`` (same arguments)."""
        return self.operating_point(wind_speed, rotor_speed_rpm, pitch_deg, air_density,
                                    **options).power

    def operating_points(self, wind_speed, rotor_speed_rpm, pitch_deg=0.0,
                         air_density=AIR_DENSITY, **options):
        """``operating_point(...).to_frame()``: one row per operating point."""
        return self.operating_point(wind_speed, rotor_speed_rpm, pitch_deg, air_density,
                                    **options).to_frame()


class BEMConvergenceError(NoSolutionError):
    """An operating point of a BEM sweep has an element without a solution (``errors="raise"``)."""


def _report_unconverged(values, errors):
    """Flag (warn) or raise for the NaN operating points of a rotor sum."""
    bad = int(np.count_nonzero(np.isnan(values)))
    if not bad:
        return
    msg = (f"{bad} of {values.size} operating points have an element that did not converge "
           "(C_P is NaN there; Rotor.solve(...).converged says which)")
    if errors == "raise":
        raise BEMConvergenceError(msg)
    warnings.warn(msg, RuntimeWarning, stacklevel=4)   # past cp and its keyword wrapper


def method1_graphical_solution(rotor: Rotor, element: int, tsr, pitch_deg=0.0, tip_loss=True,
                               alpha_deg=None):
    """Data of the graphical solution of Method 1 for one element (Figure 3.30).

    Parameters
    ----------
    rotor : Rotor
    element : int
        Index of the element, 0 to ``rotor.n_elements - 1``.
    tsr : float
        Tip speed ratio λ, > 0.
    pitch_deg : float
        Blade pitch θ_p,0 [deg].
    tip_loss : bool
        With F from the converged solution (held fixed along the curve).
    alpha_deg : array_like, optional
        Angles of attack for the curves (default −5° to 20°).

    Returns
    -------
    dict
        ``alpha_deg``, ``cl_airfoil`` (the airfoil's C_l), ``cl_required`` ((3.117) with
        (3.119) and the converged F), and the solution ``alpha_i``, ``cl_i``, ``a_i``, ``F``.
    """
    alpha = np.linspace(-5.0, 20.0, 501) if alpha_deg is None else as_float_array(
        "alpha_deg", alpha_deg)
    i = int(check_range("element", element, 0, rotor.n_elements - 1))
    if i != element:
        raise ValueError(f"element must be an integer index, got {element!r}")
    sol = rotor.solve(float(tsr), pitch_deg, method="method1", tip_loss=tip_loss)
    lr = float(sol.local_tsr[i])
    theta = rotor.twist_deg[i] + float(pitch_deg)
    phi = np.radians(relative_wind_angle_deg(alpha, rotor.twist_deg[i], pitch_deg))  # (3.119)
    foil = rotor.airfoils.foil(i)
    req = required_lift_coefficient(phi, lr, rotor.solidity[i], float(sol.F[i]))
    return dict(alpha_deg=alpha, cl_airfoil=np.asarray(foil.cl(alpha)), cl_required=req,
                alpha_i=float(sol.alpha_deg[i]), cl_i=float(sol.cl[i]), a_i=float(sol.a[i]),
                F=float(sol.F[i]), local_tsr=lr, section_pitch_deg=theta,
                method=int(sol.element_method[i]))
