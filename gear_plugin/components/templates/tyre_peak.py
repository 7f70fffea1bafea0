"""Template of a tyre's steady braking force and peak braking coefficient: filled and run interpreted or compiled.

Not a module: ``antiskid_efficiency`` fills the placeholder line below (gear_plugin.jit.codegen) with
the tyre slots ``tyre_evaluate(p, x0, x1, fz, vx, vy, omega, radius)`` and ``tyre_rates(...)`` (the
wheel station's): compiled, a model's kernels over its parameter vector ``p``; interpreted,
``_station_interpreted``'s calls of the tyre object ``p``'s methods. Up to two tyre states (as the
wheel station). Straight running throughout (vy = 0).
"""
import math

__SLOTS__

NEWTON_STEPS = 8        # at most; the brush and LuGre state equations are affine in x: one step solves them
NEWTON_TOL = 1e-9       # residual relative to the first one's
GOLDEN = 0.5 * (math.sqrt(5.0) - 1.0)
SLIP_TOL = 1e-6         # width of the final slip interval of the peak search, -


def steady_fx(p, n_states, x0, x1, fz, vx, omega, radius):
    """fx (N) at the steady state of the tyre states (dx/dt = 0 at these inputs), from (x0, x1): Newton's
    method, the Jacobian by forward differences (step 1e-7·max(1, |x_i|)), solved by Cramer's rule."""
    first = -1.0
    for _ in range(NEWTON_STEPS if n_states > 0 else 0):
        d0, d1 = tyre_rates(p, x0, x1, fz, vx, 0.0, omega, radius)
        size = abs(d0) if n_states == 1 else max(abs(d0), abs(d1))
        if first < 0.0:
            first = size
        if size <= NEWTON_TOL * first:
            break
        h0 = 1e-7 * max(1.0, abs(x0))
        e0, e1 = tyre_rates(p, x0 + h0, x1, fz, vx, 0.0, omega, radius)
        j00, j10 = (e0 - d0) / h0, (e1 - d1) / h0
        if n_states == 1:
            x0 = x0 - d0 / j00
            continue
        h1 = 1e-7 * max(1.0, abs(x1))
        f0, f1 = tyre_rates(p, x0, x1 + h1, fz, vx, 0.0, omega, radius)
        j01, j11 = (f0 - d0) / h1, (f1 - d1) / h1
        det = j00 * j11 - j01 * j10
        x0, x1 = x0 - (j11 * d0 - j01 * d1) / det, x1 - (j00 * d1 - j10 * d0) / det
    return tyre_evaluate(p, x0, x1, fz, vx, 0.0, omega, radius)[0]


def slip_mu(p, n_states, x0, x1, fz, v, radius, lam):
    """Steady braking coefficient −fx_ss/fz at slip ratio lam (ω = (1 + lam)·v/R), -."""
    return -steady_fx(p, n_states, x0, x1, fz, v, (1.0 + lam) * v / radius, radius) / fz


def peak_mu(p, n_states, x0, x1, fz, v, radius, grid):
    """max over slip of :func:`slip_mu`: the best point of ``grid`` (slip ratios from near 0 down to
    −1), refined by a golden-section search between its neighbours down to SLIP_TOL wide."""
    best, i = -math.inf, 0
    for k in range(grid.size):
        m = slip_mu(p, n_states, x0, x1, fz, v, radius, grid[k])
        if m > best:
            best, i = m, k
    a, b = grid[min(i + 1, grid.size - 1)], grid[max(i - 1, 0)]   # the grid runs downwards: a < b
    c, d = b - GOLDEN * (b - a), a + GOLDEN * (b - a)
    mc, md = slip_mu(p, n_states, x0, x1, fz, v, radius, c), slip_mu(p, n_states, x0, x1, fz, v, radius, d)
    while b - a > SLIP_TOL:
        if mc > md:
            b, d, md = d, c, mc
            c = b - GOLDEN * (b - a)
            mc = slip_mu(p, n_states, x0, x1, fz, v, radius, c)
        else:
            a, c, mc = c, d, md
            d = a + GOLDEN * (b - a)
            md = slip_mu(p, n_states, x0, x1, fz, v, radius, d)
    return max(best, mc, md)
