#!/usr/bin/env python3
"""The test set of crates/bvp/tests/test_set.rs, run with scipy's solve_bvp.

An independent check of which problems scipy solves: the same problems and parameters, reduced
to first order, from a zero start on 11 uniform nodes, tol = the suite's tolerance (1e-6, 1e-9),
max_nodes = 100000 (scipy's default of 1000 is too small for the layers), bc_tol = tol, analytic
Jacobians (fun_jac), as a scipy user would call it. scipy reports success by status 0; the dense error is
measured with the same references (exact solutions, the Troesch first-integral quadrature, or for
Carrier's problem a Chebyshev verification started from scipy's answer) on the same kind of dense
grid, and a run counts as solved when every state entry satisfies |e| <= tol + tol |u| there
(scipy's tol bounds a residual, not the error). "unconfirmed": status 0, but no true solution
was found near the answer.

Run: python3 benches/peers/test_set_scipy.py   (needs numpy and scipy)
"""
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_bvp
from scipy.special import erf

GOLDEN = 0.3819660112501051


def dense_grid(a, b, layers):
    n = b - a
    xs = [a + n * (i + GOLDEN) / 997.0 for i in range(997)]
    for c in layers:
        for s in range(100):
            d = n * 10 ** (-0.5 - 6.5 * s / 100.0) * 0.9173
            for x in (c - d, c + d):
                if a < x < b:
                    xs.append(x)
    return np.array(sorted(xs))


def grid_reference(a, b, layers, exact):
    def ref():
        x = dense_grid(a, b, layers)
        return x, exact(x)
    return ref


def gauss_legendre01(n):
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1.0), 0.5 * w


class Troesch:
    """u'' = lam sinh(lam u), u(0)=0, u(1)=1 from its first integral (see reference.rs)."""
    PANELS = 400

    def __init__(self, lam):
        self.lam = lam
        lo, hi = -200.0, 10.0
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            self.s = math.exp(mid)
            if self.x_at(self.PANELS)[1][-1] > 1.0:
                lo = mid
            else:
                hi = mid
        self.s = math.exp(0.5 * (lo + hi))

    def x_at(self, panels):
        r, w = gauss_legendre01(10)
        te = math.asinh((2.0 / self.s) * math.sinh(self.lam / 2.0))
        h = te / panels
        t0 = np.arange(panels) * h
        tau = t0[:, None] + r[None, :] * h
        q = 0.5 * self.s * np.sinh(tau)
        inc = (w[None, :] * h / (self.lam * np.sqrt(1.0 + q * q))).sum(axis=1)
        return np.concatenate([[0.0], t0 + h]), np.concatenate([[0.0], np.cumsum(inc)])

    def reference(self):
        t, x = self.x_at(2 * self.PANELS)
        t, x = t[1::2], x[1::2]
        keep = (x > 0.0) & (x < 1.0)
        t, x = t[keep], x[keep]
        u = 2.0 / self.lam * np.arcsinh(0.5 * self.s * np.sinh(t))
        return x, np.vstack([u, self.s * np.cosh(t)])


def bratu_theta(lam):
    f = lambda t: t - math.sqrt(2 * lam) * math.cosh(t / 4)
    lo, hi = 0.0, 4 * 1.199678640257734
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) < 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def carrier_verified(eps, start, xs):
    """Carrier's problem verified by Chebyshev collocation with Newton from `start` (a callable),
    n = 64 .. 1024 until two successive n at which Newton converges agree to 1e-11 (as
    reference.rs); None if that never happens."""
    prev = None
    for n in (64, 128, 256, 512, 1024):
        x = np.cos(np.pi * np.arange(n + 1) / n)
        c = np.where((np.arange(n + 1) == 0) | (np.arange(n + 1) == n), 2.0, 1.0) * (-1.0) ** np.arange(n + 1)
        dx = x[:, None] - x[None, :]
        d = (c[:, None] / c[None, :]) / (dx + np.eye(n + 1))
        d -= np.diag(d.sum(axis=1))
        d2 = d @ d
        y = start(x).astype(float)
        converged = False
        for _ in range(40):
            f = eps * d2 @ y + 2 * (1 - x * x) * y + y * y - 1
            jac = eps * d2 + np.diag(2 * (1 - x * x) + 2 * y)
            f[0], f[-1] = y[0], y[-1]
            jac[0, :] = 0
            jac[-1, :] = 0
            jac[0, 0] = jac[-1, -1] = 1
            step = np.linalg.solve(jac, f)
            y = y - step
            if not np.all(np.isfinite(step)):
                break
            if converged:
                break  # one more step after convergence: at the rounding floor
            # Quadratic convergence: a step below 1e-10 leaves an error at the rounding floor
            # (which grows like n^2 and stalls a stricter test at large n).
            converged = np.max(np.abs(step)) < 1e-10 * max(1.0, np.max(np.abs(y)))
        if not (converged and np.all(np.isfinite(y))):
            prev = None  # not converged at this n (under-resolved): try the next
            continue
        w = 1.0 / c
        def interp(v, t):
            diff = t[:, None] - x[None, :]
            exact = diff == 0
            diff[exact] = 1.0
            k = w[None, :] / diff
            out = (k @ v) / k.sum(axis=1)
            rows, cols = np.nonzero(exact)
            out[rows] = v[cols]
            return out
        vals = np.vstack([interp(y, xs), interp(d @ y, xs)])
        if prev is not None:
            diff = np.max(np.abs(prev[0] - vals[0]))
            diff = max(diff, np.max(np.abs(prev[1] - vals[1]) / (1 + np.abs(vals[1]))))
            if diff < 1e-11:
                return vals
        prev = vals
    return None


def cases():
    """(family, parameter, a, b, n_state, fun, jac, bc, reference) for every problem."""
    out = []

    def add(family, p, a, b, n, fun, jac, bc, ref):
        out.append((family, p, a, b, n, fun, jac, bc, ref))

    z = lambda x: np.zeros_like(x)
    o = lambda x: np.ones_like(x)

    for eps in [1e-1, 1e-2, 1e-3, 1e-4]:
        d = math.sqrt(eps)
        def ex(x, d=d):
            den = 1 - math.exp(-2 / d)
            e1, e2 = np.exp(-x / d), np.exp((x - 2) / d)
            return np.vstack([(e1 - e2) / den, (-e1 - e2) / (d * den)])
        add("reaction layer eps u'' = u", eps, 0, 1, 2,
            lambda x, y, eps=eps: np.vstack([y[1], y[0] / eps]),
            lambda x, y, eps=eps: np.array([[z(x), o(x)], [o(x) / eps, z(x)]]),
            lambda ya, yb: np.array([ya[0] - 1, yb[0]]),
            grid_reference(0, 1, [0.0], ex))
    for eps in [1e-1, 1e-2, 1e-3, 1e-4]:
        def ex(x, eps=eps):
            e, e0 = np.exp((x - 1) / eps), math.exp(-1 / eps)
            return np.vstack([(e - e0) / (1 - e0), e / (eps * (1 - e0))])
        add("convection layer eps u'' = u'", eps, 0, 1, 2,
            lambda x, y, eps=eps: np.vstack([y[1], y[1] / eps]),
            lambda x, y, eps=eps: np.array([[z(x), o(x)], [z(x), o(x) / eps]]),
            lambda ya, yb: np.array([ya[0], yb[0] - 1]),
            grid_reference(0, 1, [1.0], ex))
    pi = math.pi
    for eps in [1e-1, 1e-2, 1e-3, 1e-4]:
        s = math.sqrt(2 * eps)
        nrm = erf(1 / s)
        def ex(x, s=s, nrm=nrm):
            return np.vstack([np.cos(pi * x) + erf(x / s) / nrm,
                              -pi * np.sin(pi * x) + 2 / (math.sqrt(pi) * s) * np.exp(-(x / s) ** 2) / nrm])
        add("turning point (Hemker) eps u'' + x u' = f", eps, -1, 1, 2,
            lambda x, y, eps=eps: np.vstack([y[1], (-x * y[1] - eps * pi * pi * np.cos(pi * x) - pi * x * np.sin(pi * x)) / eps]),
            lambda x, y, eps=eps: np.array([[z(x), o(x)], [z(x), -x / eps]]),
            lambda ya, yb: np.array([ya[0] + 2, yb[0]]),
            grid_reference(-1, 1, [0.0], ex))
    for eps in [1e-1, 1e-2, 1e-3, 1e-4]:
        r = -(1 + eps) / eps
        def ex(x, r=r):
            a, b = np.exp(x - 1), np.exp(r * (1 + x))
            return np.vstack([a + b, a + r * b])
        ua, ub = ex(np.array([-1.0]))[0, 0], ex(np.array([1.0]))[0, 0]
        add("Cash 4 eps u'' + u' - (1+eps) u = 0", eps, -1, 1, 2,
            lambda x, y, eps=eps: np.vstack([y[1], ((1 + eps) * y[0] - y[1]) / eps]),
            lambda x, y, eps=eps: np.array([[z(x), o(x)], [(1 + eps) / eps * o(x), -o(x) / eps]]),
            lambda ya, yb, ua=ua, ub=ub: np.array([ya[0] - ua, yb[0] - ub]),
            grid_reference(-1, 1, [-1.0], ex))
    for eps in [1e-1, 1e-2, 1e-3, 1e-4]:
        s = math.sqrt(2 * eps)
        nrm = erf(1 / s)
        def ex(x, s=s, nrm=nrm):
            return np.vstack([1 + erf(x / s) / nrm, 2 / (math.sqrt(pi) * s) * np.exp(-(x / s) ** 2) / nrm])
        add("Cash 10 eps u'' + x u' = 0", eps, -1, 1, 2,
            lambda x, y, eps=eps: np.vstack([y[1], -x * y[1] / eps]),
            lambda x, y, eps=eps: np.array([[z(x), o(x)], [z(x), -x / eps]]),
            lambda ya, yb: np.array([ya[0], yb[0] - 2]),
            grid_reference(-1, 1, [0.0], ex))
    for eps in [1e-2, 1e-3, 1e-4]:
        w = 1 / math.sqrt(eps)
        add("oscillatory eps u'' + u = 0", eps, 0, 1, 2,
            lambda x, y, eps=eps: np.vstack([y[1], -y[0] / eps]),
            lambda x, y, eps=eps: np.array([[z(x), o(x)], [-o(x) / eps, z(x)]]),
            lambda ya, yb, w=w: np.array([ya[0] - 1, yb[0] - math.cos(w)]),
            grid_reference(0, 1, [], lambda x, w=w: np.vstack([np.cos(w * x), -w * np.sin(w * x)])))
    for eps in [1e-2, 1e-3, 1e-4]:
        d = math.sqrt(eps)
        def ex(x, d=d, eps=eps):
            a, b = np.exp(-x / d), np.exp((x - 1) / d)
            return np.vstack([a + b + x, (b - a) / d + 1, (a + b) / eps, (b - a) / (eps * d)])
        e0, e1 = ex(np.array([0.0])), ex(np.array([1.0]))
        add("fourth order eps u'''' = u''", eps, 0, 1, 4,
            lambda x, y, eps=eps: np.vstack([y[1], y[2], y[3], y[2] / eps]),
            lambda x, y, eps=eps: np.array([[z(x), o(x), z(x), z(x)], [z(x), z(x), o(x), z(x)],
                                            [z(x), z(x), z(x), o(x)], [z(x), z(x), o(x) / eps, z(x)]]),
            lambda ya, yb, e0=e0, e1=e1: np.array([ya[0] - e0[0, 0], ya[2] - e0[2, 0], yb[0] - e1[0, 0], yb[2] - e1[2, 0]]),
            grid_reference(0, 1, [0.0, 1.0], ex))
    for eps in [1e-2, 1e-3, 1e-4]:
        d = math.sqrt(eps)
        def ex(x, d=d):
            e = np.exp(-x / d)
            return np.vstack([e + x, 1 - e / d, 1 + x * x])
        def fun(x, y, d=d, eps=eps, ex=ex):
            s = ex(x)
            g1 = np.exp(-x / d) - s[0] * s[2]
            g2 = 2 * x + s[0]
            return np.vstack([y[1], (y[0] * y[2] + g1) / eps, -y[0] + g2])
        def jac(x, y, eps=eps):
            return np.array([[z(x), o(x), z(x)], [y[2] / eps, z(x), y[0] / eps], [-o(x), z(x), z(x)]])
        a0, b1 = ex(np.array([0.0]))[:, 0], ex(np.array([1.0]))[:, 0]
        add("(2,1) system eps u'' = uv + g, v' = -u + g", eps, 0, 1, 3, fun, jac,
            lambda ya, yb, a0=a0, b1=b1: np.array([ya[0] - a0[0], yb[0] - b1[0], ya[2] - a0[2]]),
            grid_reference(0, 1, [0.0], ex))
    for lam in [1.0, 2.0, 3.0, 3.4, 3.5, 3.51]:
        th = bratu_theta(lam)
        def ex(x, th=th):
            s = (x - 0.5) * th / 2
            return np.vstack([-2 * np.log(np.cosh(s) / math.cosh(th / 4)), -th * np.tanh(s)])
        add("Bratu u'' + lambda e^u = 0", lam, 0, 1, 2,
            lambda x, y, lam=lam: np.vstack([y[1], -lam * np.exp(y[0])]),
            lambda x, y, lam=lam: np.array([[z(x), o(x)], [-lam * np.exp(y[0]), z(x)]]),
            lambda ya, yb: np.array([ya[0], yb[0]]),
            grid_reference(0, 1, [], ex))
    for lam in [1.0, 5.0, 10.0, 15.0, 20.0]:
        add("Troesch u'' = lambda sinh(lambda u)", lam, 0, 1, 2,
            lambda x, y, lam=lam: np.vstack([y[1], lam * np.sinh(lam * y[0])]),
            lambda x, y, lam=lam: np.array([[z(x), o(x)], [lam * lam * np.cosh(lam * y[0]), z(x)]]),
            lambda ya, yb: np.array([ya[0], yb[0] - 1]),
            (lambda lam=lam: Troesch(lam).reference()))
    for eps in [1e-1, 1e-2, 1e-3, 1e-4]:
        def ex(x, eps=eps):
            e = np.exp(-x / eps)
            return np.vstack([1 + x + e, 1 - e / eps])
        def fun(x, y, eps=eps):
            e = np.exp(-x / eps)
            g = -(x + e) * e / eps
            return np.vstack([y[1], (y[0] - y[0] * y[1] + g) / eps])
        ua, ub = 2.0, 2.0 + math.exp(-1 / eps)
        add("nonlinear layer eps u'' + u u' - u = g", eps, 0, 1, 2, fun,
            lambda x, y, eps=eps: np.array([[z(x), o(x)], [(1 - y[1]) / eps, -y[0] / eps]]),
            lambda ya, yb, ua=ua, ub=ub: np.array([ya[0] - ua, yb[0] - ub]),
            grid_reference(0, 1, [0.0], ex))
    for eps in [1e-1, 1e-2, 1e-3]:
        a = 1 / math.sqrt(2 * eps)
        def ex(x, a=a):
            t = np.tanh(a * x)
            return np.vstack([t, a * (1 - t * t)])
        add("Allen-Cahn front eps u'' = u^3 - u", eps, -1, 1, 2,
            lambda x, y, eps=eps: np.vstack([y[1], (y[0] ** 3 - y[0]) / eps]),
            lambda x, y, eps=eps: np.array([[z(x), o(x)], [(3 * y[0] ** 2 - 1) / eps, z(x)]]),
            lambda ya, yb, a=a: np.array([ya[0] + math.tanh(a), yb[0] - math.tanh(a)]),
            grid_reference(-1, 1, [0.0], ex))
    for eps in [1e-1, 1e-2, 1e-3]:
        def ref(sol, eps=eps):
            xs = dense_grid(-1, 1, [-1.0, 1.0])
            return xs, carrier_verified(eps, lambda t: sol.sol(t)[0], xs)
        add("Carrier eps u'' + 2(1-x^2) u + u^2 = 1", eps, -1, 1, 2,
            lambda x, y, eps=eps: np.vstack([y[1], (1 - 2 * (1 - x * x) * y[0] - y[0] ** 2) / eps]),
            lambda x, y, eps=eps: np.array([[z(x), o(x)], [(-2 * (1 - x * x) - 2 * y[0]) / eps, z(x)]]),
            lambda ya, yb: np.array([ya[0], yb[0]]),
            ("verified", ref))
    return out


def main():
    rows = []
    print(f"{'problem':<44} {'param':>8} {'tol':>6} {'result':>8} {'nodes':>7} {'max error':>10} {'e/tol':>8}  time")
    for family, p, a, b, n, fun, jac, bc, ref in cases():
        verified = isinstance(ref, tuple)
        if not verified:
            xr, yr = ref()
        for tol in (1e-6, 1e-9):
            x0 = np.linspace(a, b, 11)
            y0 = np.zeros((n, x0.size))
            t = time.perf_counter()
            try:
                sol = solve_bvp(fun, bc, x0, y0, fun_jac=jac, tol=tol, max_nodes=100000, bc_tol=tol)
                ok = sol.status == 0 and np.all(np.isfinite(sol.y))
                msg = "" if ok else sol.message
            except Exception as exc:  # scipy raises on singular Jacobians
                ok, msg, sol = False, f"{type(exc).__name__}: {exc}", None
            dt = time.perf_counter() - t
            status0 = ok
            if ok and verified:
                xr, yr = ref[1](sol)
                if yr is None:
                    ok = False
                    msg = "status 0, but not confirmed: Chebyshev Newton from it settles on no solution"
            if ok:
                y = sol.sol(xr)
                e = np.abs(y - yr)
                ratio = float(np.max(e / (tol + tol * np.abs(yr))))
                err = float(np.max(e))
                within = ratio <= 1.0
                label = "solved" if within else "WRONG"
                print(f"{family:<44} {p:>8.3g} {tol:>6.0e} {label:>8} {sol.x.size:>7} {err:>10.2e} {ratio:>8.2f}  {1e3 * dt:.1f} ms")
            else:
                ratio, err, within = float('nan'), float('nan'), False
                label = "unconfirmed" if status0 else "refused"
                print(f"{family:<44} {p:>8.3g} {tol:>6.0e} {label:>8} {'-':>7} {'-':>10} {'-':>8}  {1e3 * dt:.1f} ms  {msg}")
            rows.append((family, p, tol, status0, within, ok))
            sys.stdout.flush()
    status0 = sum(r[3] for r in rows)
    within = sum(r[4] for r in rows)
    confirmed = sum(r[5] for r in rows)
    print(f"test set: scipy solve_bvp solves {within} of {len(rows)} runs within |e| <= tol + tol |u| "
          f"on the dense grid; status 0 on {status0} (of these {confirmed - within} above tolerance, "
          f"{status0 - confirmed} unconfirmed)")


if __name__ == "__main__":
    main()
