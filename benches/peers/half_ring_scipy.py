#!/usr/bin/env python3
"""scipy's solve_bvp on the half-ring problem of crates/bvp/benches/half_ring.rs.

Dodge's Eq. 6 on [0, pi] (one sixth-order equation, reduced to first order for scipy: six
unknowns) and the coupled Eq. 5 form m = (4, 2) (also six unknowns), each with its six separated
conditions (MATH.md section 5), the paper's model at 400 rpm: the groups of the first case of
data/reference/dodge-public-dense.json. Error: max_theta |z - z_ref| / max_theta |z_ref| over the
998 dense reference angles (none but 0 and pi a mesh point), the measure of the Rust bench.
Time per solve: timeit, best and median of repeats. For each form the script scans scipy's tol
and reports, for target errors 1e-8 and 1e-10, the fastest tol that meets the target.

Run: python3 benches/peers/half_ring_scipy.py [--json]   (needs numpy and scipy)
"""
import json
import math
import os
import sys
import timeit

import numpy as np
from scipy.integrate import solve_bvp

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REFERENCE = os.path.join(ROOT, "data", "reference", "dodge-public-dense.json")
TARGETS = (1e-8, 1e-10)
TOLS = (1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 3e-9, 1e-9, 3e-10, 1e-10)
MAX_NODES = 100000


def load_case():
    with open(REFERENCE) as f:
        c = json.load(f)["cases"][0]
    num = lambda v: float(v)
    return {
        "alpha2": num(c["alpha2"]), "wbar2": num(c["wbar2"]), "kbar": num(c["kbar"]),
        "pstar": num(c["pstar"]),
        "theta": np.array([float(t) for t in c["theta"]]),
        "z": np.array([float(t) for t in c["z_complete_ring"]]),
    }


def coefficients(c):
    """Eq. 5a and Eq. 6 coefficients (MATH.md sections 2 and 3), as in half_ring.rs."""
    al, w, k = c["alpha2"], c["wbar2"], c["kbar"]
    a1 = 2 + w / al
    a2 = 1 + (1 + k - w) / al
    a3 = (1 - 2 * w) / al
    a4 = w / al
    a5 = (w - 1) / al
    return dict(a1=a1, a2=a2, a3=a3, a4=a4, a5=a5,
                h1=a1 - a4 / a5, h2=a2 - a4 * a1 / a5 + a3 * a3 / a5,
                h3=a4 * a2 / a5, h4=a4 * a4 / a5)


def eq6(c, k):
    """y = (z, z', ..., z^V); z^VI = -H1 z^IV - H2 z'' + H3 z - H4."""
    p = c["pstar"]

    def fun(x, y):
        return np.vstack([y[1], y[2], y[3], y[4], y[5],
                          -k["h1"] * y[4] - k["h2"] * y[2] + k["h3"] * y[0] - k["h4"]])

    jac = np.zeros((6, 6))
    for i in range(5):
        jac[i, i + 1] = 1
    jac[5, 0], jac[5, 2], jac[5, 4] = k["h3"], -k["h2"], -k["h1"]

    def fun_jac(x, y):
        return np.repeat(jac[:, :, None], x.size, axis=2)

    def bc(ya, yb):
        return np.array([ya[1], ya[3] - p, ya[5] + k["a1"] * p, yb[1], yb[3], yb[5]])

    return fun, fun_jac, bc


def coupled(c, k):
    """y = (z, z', z'', z''', psi, psi'); z'''' = -A1 z'' - A2 z - A3 psi' + A4,
    psi'' = (A4 psi + A3 z') / A5; z even and psi odd: z'(0) = 0, z'''(0) = P*, psi(0) = 0,
    z'(pi) = z'''(pi) = psi(pi) = 0."""
    p = c["pstar"]

    def fun(x, y):
        return np.vstack([y[1], y[2], y[3],
                          -k["a1"] * y[2] - k["a2"] * y[0] - k["a3"] * y[5] + k["a4"],
                          y[5], (k["a4"] * y[4] + k["a3"] * y[1]) / k["a5"]])

    jac = np.zeros((6, 6))
    jac[0, 1] = jac[1, 2] = jac[2, 3] = jac[4, 5] = 1
    jac[3, 2], jac[3, 0], jac[3, 5] = -k["a1"], -k["a2"], -k["a3"]
    jac[5, 4], jac[5, 1] = k["a4"] / k["a5"], k["a3"] / k["a5"]

    def fun_jac(x, y):
        return np.repeat(jac[:, :, None], x.size, axis=2)

    def bc(ya, yb):
        return np.array([ya[1], ya[3] - p, ya[4], yb[1], yb[3], yb[4]])

    return fun, fun_jac, bc


def solve(form, tol):
    fun, fun_jac, bc = form
    x0 = np.linspace(0, math.pi, 11)
    y0 = np.zeros((6, x0.size))
    return solve_bvp(fun, bc, x0, y0, fun_jac=fun_jac, tol=tol, max_nodes=MAX_NODES)


def max_error(sol, c):
    scale = np.max(np.abs(c["z"]))
    return float(np.max(np.abs(sol.sol(c["theta"])[0] - c["z"])) / scale)


def time_solve(form, tol, budget=1.0):
    """Best and median seconds per solve over repeats of about `budget` seconds in all."""
    t = timeit.Timer(lambda: solve(form, tol))
    number, once = t.autorange()
    per = once / number
    repeats = max(5, min(50, int(budget / max(once, 1e-9))))
    runs = [r / number for r in t.repeat(repeat=repeats, number=number)]
    return min(runs), float(np.median(runs)), per


def main():
    c = load_case()
    k = coefficients(c)
    forms = {"eq6": eq6(c, k), "coupled": coupled(c, k)}
    results = []
    for name, form in forms.items():
        for tol in TOLS:
            sol = solve(form, tol)
            if sol.status != 0:
                print(f"scipy {name} tol={tol:.0e}: status {sol.status} ({sol.message})")
                continue
            err = max_error(sol, c)
            results.append(dict(form=name, tol=tol, nodes=int(sol.x.size), max_error=err))
            print(f"scipy {name} tol={tol:.0e} nodes={sol.x.size} max_error={err:.2e}")
            sys.stdout.flush()
    best = []
    for name, form in forms.items():
        for target in TARGETS:
            ok = [r for r in results if r["form"] == name and r["max_error"] <= target]
            if not ok:
                print(f"scipy {name} target {target:.0e}: not reached by any tol down to {TOLS[-1]:.0e}")
                continue
            # The loosest tolerance meeting the target is the cheapest (fewest nodes).
            r = max(ok, key=lambda r: r["tol"])
            b, med, _ = time_solve(form, r["tol"])
            row = dict(r, target=target, best_seconds=b, median_seconds=med)
            best.append(row)
            print(f"scipy {name} target={target:.0e} tol={r['tol']:.0e} nodes={r['nodes']} "
                  f"max_error={r['max_error']:.2e} best={1e6 * b:.0f}us median={1e6 * med:.0f}us")
    if "--json" in sys.argv:
        print("JSON " + json.dumps(best))


if __name__ == "__main__":
    main()
