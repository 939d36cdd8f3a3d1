"""Benchmark: ``wecode.hawt.Rotor`` against CCBlade (WISDEM 4.2.9), side by side in one process.

CCBlade is what a user would otherwise pick for a blade element momentum analysis.  Both
solve the same problem: the same element radii, chords, twists and blade count, the same
tabulated polars (given to CCBlade through :class:`LinearPolar`, a linear interpolation in α,
as ``wecode.Airfoil`` does), Prandtl tip loss without hub loss, drag in the induction and
Buhl's high-induction relation (CCBlade's model; ``induction_drag=True`` in wecode).

Two cases, 141 tip speed ratios each:

(a) the 20-element Section 3.10 design rotor with one S809 table (λ 1-15);
(b) the NREL Phase VI rotor with its element-wise FAST tables (21 elements, 9 tables, the
    tested pitch, λ 1.5-15 at 71.9 rpm).

CCBlade is installed by ``make benchmarks`` (``pip install --no-deps wisdem==4.2.9``) and
imported as ``wisdem.ccblade.ccblade`` through a stub ``wisdem`` package, so that WISDEM's
own ``__init__`` (which needs the whole of WISDEM's dependencies) does not run.

``run()`` also reports the flat-memory and linear-cost figures of issue 12: the extra memory
of a 100 000-point Phase VI λ × pitch map (growth of the peak resident set, and the
tracemalloc peak of a tenth of it), and the time per element-point at 100 000 points over that
at 1 000.  Times are process (CPU) times, best of repeated runs: on a shared machine they are
far less noisy than wall-clock times, and both solvers are single-threaded.
"""
from __future__ import annotations

import importlib.util
import pathlib
import resource
import statistics
import sys
import time
import tracemalloc
import types
import warnings

import numpy as np

import wecode
from wecode.hawt.figures import example_design

REQUIRED_RATIO = 20.0
RPM = 71.9


def load_ccblade():
    """``wisdem.ccblade.ccblade`` without running ``wisdem/__init__.py``; None if absent."""
    if "wisdem.ccblade.ccblade" in sys.modules:
        return sys.modules["wisdem.ccblade.ccblade"]
    spec = importlib.util.find_spec("wisdem") if "wisdem" not in sys.modules else None
    if spec is None and "wisdem" not in sys.modules:
        return None
    if "wisdem" not in sys.modules:
        stub = types.ModuleType("wisdem")
        stub.__path__ = list(spec.submodule_search_locations)
        sys.modules["wisdem"] = stub
    try:
        import wisdem.ccblade.ccblade as ccb
    except ImportError:
        return None
    return ccb


class LinearPolar:
    """A wecode table as a CCBlade airfoil: linear interpolation in α (radians in)."""

    def __init__(self, foil):
        self.alpha = np.radians(foil.alpha_deg)
        self.cl = np.asarray(foil.cl(foil.alpha_deg), float)
        self.cd = np.asarray(foil.cd(foil.alpha_deg), float)
        d = np.diff(self.alpha)
        self.dcl = np.append(np.diff(self.cl) / d, 0.0)
        self.dcd = np.append(np.diff(self.cd) / d, 0.0)

    def evaluate(self, alpha, Re, return_cm=False):
        return float(np.interp(alpha, self.alpha, self.cl)), float(np.interp(alpha, self.alpha,
                                                                            self.cd))

    def derivatives(self, alpha, Re):
        j = int(np.clip(np.searchsorted(self.alpha, alpha) - 1, 0, self.alpha.size - 1))
        return self.dcl[j], 0.0, self.dcd[j], 0.0


def _ccblade_rotor(ccb, rotor, pitch_twist_sign=-1.0):
    """CCBlade with the rotor's geometry and polars (CCBlade's twist is wecode's θ_p,i)."""
    polars = {}
    af = [polars.setdefault(id(rotor.airfoils.foil(i)), LinearPolar(rotor.airfoils.foil(i)))
          for i in range(rotor.n_elements)]
    return ccb.CCBlade(rotor.r, rotor.chord, rotor.twist_deg, af, rotor.hub_radius,
                       rotor.radius, B=int(rotor.blades), rho=1.225, precone=0.0, tilt=0.0,
                       yaw=0.0, shearExp=0.0, hubHt=80.0, nSector=1, tiploss=True,
                       hubloss=False, wakerotation=True, usecd=True)


def _best(f, repeats):
    times = []
    out = None
    for _ in range(repeats):
        t0 = time.process_time()
        out = f()
        times.append(time.process_time() - t0)
    return min(times), statistics.median(times), out


def _case(ccb, rotor, tsr, pitch, repeats, cc_stride):
    """Time wecode and CCBlade on one C_P–λ curve; compare the axial induction."""
    omega = RPM * np.pi / 30.0
    U = omega * rotor.radius / tsr
    t_we, m_we, sol = _best(lambda: rotor.cp(tsr, pitch, induction_drag=True), repeats)
    result = {"we_us_per_element_point": t_we / (tsr.size * rotor.n_elements) * 1e6}
    if ccb is None:
        return result
    cc = _ccblade_rotor(ccb, rotor)
    sub = slice(None, None, cc_stride)

    def run_cc():
        return cc.evaluate(U[sub], np.full(U[sub].size, RPM), np.full(U[sub].size, pitch),
                           coefficients=True)

    t_cc, m_cc, _ = _best(run_cc, max(1, repeats // 3))
    n_cc = U[sub].size
    # same element solution: a of both where both converge at λ = 5
    j = int(np.argmin(np.abs(tsr - 5.0)))
    loads = cc.distributedAeroLoads(U[j], RPM, pitch, 0.0)[0]
    mine = rotor.solve(tsr[j], pitch, induction_drag=True)
    inner = mine.F > 0
    result.update(ratio=(t_cc / n_cc) / (t_we / tsr.size),
                  ratio_of_medians=(m_cc / n_cc) / (m_we / tsr.size),
                  ccblade_us_per_element_point=t_cc / (n_cc * rotor.n_elements) * 1e6,
                  max_abs_a_difference=float(np.max(np.abs(loads["a"][inner] - mine.a[inner]))))
    return result


def memory_and_scaling(points=100_000, small=1_000):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)     # the flagged points, counted
        return _memory_and_scaling(points, small)


def _memory_and_scaling(points, small):
    """Extra memory of a ``points``-point Phase VI λ × pitch map (tracemalloc peak, MB) and
    the time per element-point at ``points`` over that at ``small`` points."""
    rotor = wecode.hawt.nrel_phase_vi()

    def grid(n):
        n_p = max(1, int(round(np.sqrt(n / 10))))
        T, P = np.meshgrid(np.linspace(1.5, 15.0, n // n_p), np.linspace(-5.0, 20.0, n_p))
        return T.ravel(), P.ravel()

    ts, ps = grid(small)
    rotor.cp(ts[:50], ps[:50])                      # warm up
    t_small, _, _ = _best(lambda: rotor.cp(ts, ps), 3)
    tb, pb = grid(points)
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    t0 = time.process_time()
    cp = rotor.cp(tb, pb)
    t_big = time.process_time() - t0
    rss1 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    # points with a flagged element (propeller brake state, no root) are NaN, never silent
    flagged = int(np.count_nonzero(np.isnan(cp)))
    assert flagged < 1e-3 * cp.size
    # tracemalloc on a tenth of the map: numpy's own allocations, peak over the call
    tracemalloc.start()
    rotor.cp(tb[::10], pb[::10])
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return {"map_points": int(tb.size), "map_flagged_points": flagged, "map_seconds": t_big,
            "map_peak_rss_growth_MB": (rss1 - rss0) / 1e3,
            "map_tenth_tracemalloc_peak_MB": peak / 1e6,
            "us_per_element_point_1000": t_small / (ts.size * rotor.n_elements) * 1e6,
            "us_per_element_point_100000": t_big / (tb.size * rotor.n_elements) * 1e6,
            "scaling_ratio": (t_big / tb.size) / (t_small / ts.size)}


def run(n_tsr=141, repeats=5, cc_stride=1, memory=True):
    """Both CCBlade ratios (when CCBlade is installed) and the memory and scaling figures.

    ``ratio`` is the smaller of the two CCBlade ratios (CCBlade time per operating point over
    wecode's, best of repeated runs); without CCBlade it is NaN and ``ccblade`` is False.
    """
    ccb = load_ccblade()
    d = example_design()
    a = _case(ccb, d.rotor, np.round(np.linspace(1.0, 15.0, n_tsr), 10), d.pitch_deg,
              repeats, cc_stride)
    b = _case(ccb, wecode.hawt.nrel_phase_vi(), np.round(np.linspace(1.5, 15.0, n_tsr), 10), 0.0,
              repeats, cc_stride)
    out = {"name": "bem_vs_ccblade", "required_ratio": REQUIRED_RATIO,
           "baseline": "CCBlade (WISDEM 4.2.9; the smaller of cases a and b)",
           "ccblade": ccb is not None,
           "ratio": min(a.get("ratio", np.nan), b.get("ratio", np.nan))}
    out.update({f"a_{k}": v for k, v in a.items()})
    out.update({f"b_{k}": v for k, v in b.items()})
    if memory:
        out.update(memory_and_scaling())
    return out


if __name__ == "__main__":
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))
    for k, v in run().items():
        print(f"{k}: {v}")
