"""Fast solver: the whole parameter grid advanced at once by exact-part splitting.

Each step is a Strang splitting of the model into two exactly solvable parts:

- the velocity equation with the spool frozen, ``C_L dV/dT = s - V|V|/X^2``: with
  ``w = sV`` and ``k = |X|`` its solution is ``k tanh``-type for ``w >= 0`` (addition
  formula ``w = k (r + t)/(1 + r t)``, ``r = w0/k``, ``t = tanh(T/(C_L k))``) and
  ``k tan``-type for ``w < 0`` (just after the spool passed null). It relaxes to
  ``V = X`` at any step size, so the hydraulic lock (stiffness ``2|V|/(C_L X^2)``
  unbounded) needs no special step control;
- ``(Y, X)`` with ``V`` frozen: ``Y`` linear in time and ``X`` the exact solution of the
  first-order lag.

The frozen-spool relaxation misses the ``V = rho X`` slow manifold where ``C_L |X| < ~h``;
there (close to the lock) the step is the same splitting in ``u = V/X``: ``u`` with
``Y, X`` frozen (a Riccati equation whose stable root is ``rho``, exact) and ``(Y, X)``
with ``u`` frozen (linear, matrix exponential). At each crossing the acceleration gets the
exact one-sided limits ``rho^2 - 1`` and ``1 - 1/rho^2`` with ``rho`` from ``a = |Y_c|/tau``
(``X = V = 0`` at the crossing). Elsewhere ``|P|`` is taken at the step points and refined
by cubic Hermite interpolation with the analytic ``dP/dT``. ``Y`` has interior maxima only
at the crossings (``V`` has the sign of ``X``), where it is interpolated.

Every lane (one parameter set) has its own step: fixed (scaled with ``tau``) wherever
``|P|`` may reach its maximum, cut near a lock whose pressure limit may set G, and
elsewhere sized so that the state moves by a fraction ``eta`` of its amplitude; a lane
retires when settled.

Under ``"relief_clip"`` the sub-flows are the clipped ones (still exact); the splitting in
``u`` is used where the pressure is not clipped, with the valve input frozen at its limit
where that is saturated. The step is cut to ``1/16`` where ``|P| > 0.99`` while G is still
to find (the clip's onset), and to 3 fine steps wherever Delta Y is still to find after
``|P| = 1`` has set G.
"""

from __future__ import annotations

import numpy as np

from ..progress import Progress
from .model import check_parameters, initial_state, lock_ratio, pressure_rate
from .solve import SolverError, relief_open

# Relief clip: once |P| = 1 has set G, steps that may still set Delta Y are at most this
# many times the fine step (the state error of longer ones shows in Delta Y).
_CLIP_STEP_CAP = 3.0
# Relief clip: while G is still to find, a step starting with |P| above _ONSET_P is
# _ONSET_H times the fine step (where |P| grazes 1 the sub-flows' clip kinks make the
# splitting error in max|P| several times that of a smooth peak).
_ONSET_P = 0.99
_ONSET_H = 0.0625
# A step may set G only where |P| or the limit at a coming lock exceeds this fraction of the
# largest |P| so far (below it, the step is sized by the solution's own rate).
_QUIET = 0.8
# Approaching a lock, V/X counts as relaxed onto its slow manifold within this (relative).
_MANIFOLD_TOL = 1e-5


def _hermite(f0, f1, m0, m1, th):
    t2, t3 = th * th, th * th * th
    return ((2 * t3 - 3 * t2 + 1) * f0 + (t3 - 2 * t2 + th) * m0
            + (-2 * t3 + 3 * t2) * f1 + (t3 - t2) * m1)


def _hermite_top(f0, f1, d0, d1, h):
    """Largest (signed) value of the cubic Hermite interpolant on each step."""
    m0, m1 = h * d0, h * d1
    A = 6 * f0 + 3 * m0 - 6 * f1 + 3 * m1
    B = -6 * f0 - 4 * m0 + 6 * f1 - 2 * m1
    best = np.maximum(f0, f1)
    disc = np.sqrt(np.maximum(B * B - 4 * A * m0, 0.0))
    quad = np.abs(A) > 1e-14 * (np.abs(B) + np.abs(m0) + 1e-300)
    roots = (np.where(quad, (-B + disc) / (2 * A), -m0 / B),
             np.where(quad, (-B - disc) / (2 * A), np.nan))
    for th in roots:
        ok = np.isfinite(th) & (th > 0) & (th < 1)
        val = _hermite(f0, f1, m0, m1, np.where(ok, th, 0.0))
        best = np.where(ok & (val > best), val, best)
    return best


def _hermite_bound(f_max, d0, d1, h):
    """Upper bound of ``|f|`` on the cubic Hermite interpolant of each step, from
    ``f_max = max(|f0|, |f1|)`` and the end slopes: its derivative weights are at most
    4/27 in size (0.15 and the factor cover the rounding of :func:`_hermite`)."""
    return (f_max + 0.15 * h * (np.abs(d0) + np.abs(d1))) * (1.0 + 1e-12)


def _hermite_max(f0, f1, d0, d1, h):
    """Largest ``|f|`` of the cubic Hermite interpolant on each step and its fraction."""
    m0, m1 = h * d0, h * d1
    A = 6 * f0 + 3 * m0 - 6 * f1 + 3 * m1
    B = -6 * f0 - 4 * m0 + 6 * f1 - 2 * m1
    C = m0
    best = np.maximum(np.abs(f0), np.abs(f1))
    theta = np.where(np.abs(f1) >= np.abs(f0), 1.0, 0.0)
    disc = np.sqrt(np.maximum(B * B - 4 * A * C, 0.0))
    quad = np.abs(A) > 1e-14 * (np.abs(B) + np.abs(C) + 1e-300)
    roots = (np.where(quad, (-B + disc) / (2 * A), -C / B),
             np.where(quad, (-B - disc) / (2 * A), np.nan))
    for th in roots:
        ok = np.isfinite(th) & (th > 0) & (th < 1)
        th = np.where(ok, th, 0.0)
        val = np.abs(_hermite(f0, f1, m0, m1, th))
        better = ok & (val > best)
        best = np.where(better, val, best)
        theta = np.where(better, th, theta)
    return best, theta


def _velocity_step(v, x, C_L, dt):
    """Exact solution of ``C_L dV/dT = s - V|V|/X^2`` with ``X`` frozen, after ``dt``."""
    s = np.sign(x)
    k = np.abs(x)
    w0 = s * v
    theta = dt / (C_L * k)
    neg = w0 < 0
    if not np.any(neg):
        t = np.tanh(theta)
        r = w0 / k
        return s * (k * (r + t) / (1.0 + r * t))
    # w < 0 first rises through 0 along k tan(atan(w0/k) + theta) ...
    phi0 = np.arctan(np.minimum(w0, 0.0) / k)
    rise = np.minimum(theta, -phi0)
    w_neg = k * np.tan(phi0 + rise)
    r = np.where(neg, 0.0, w0 / k)
    th = np.where(neg, theta - rise, theta)
    t = np.tanh(th)
    w_pos = k * (r + t) / (1.0 + r * t)
    w = np.where(neg & (theta < -phi0), w_neg, w_pos)
    return s * w


def _position_step(y, v, x, tau, R_f, h):
    """Exact step of ``Y' = V, tau X' = -Y - R_f V - X`` with ``V`` frozen."""
    # X' + X/tau = (c0 + c1 t)/tau with c0 = -Y - R_f V, c1 = -V.
    c0, c1 = -y - R_f * v, -v
    xp0 = c0 - c1 * tau
    e = np.exp(-h / tau)
    return y + v * h, c0 + c1 * (h - tau) + (x - xp0) * e


def _velocity_step_clipped(v, x, C_L, dt):
    """Exact solution of ``C_L dV/dT = clip(s - V|V|/X^2, -1, 1)`` with ``X`` frozen.

    In ``w = sV``, ``k = |X|`` the pressure is ``1 - w|w|/k^2``: clipped to 1 for ``w < 0``
    (``w`` rises linearly to 0) and to -1 for ``w > sqrt(2) k`` (falls linearly to
    ``sqrt(2) k``); from there on the unclipped ``tanh`` addition formula holds.
    """
    s = np.sign(x)
    k = np.abs(x)
    w0 = s * v
    w_top = np.sqrt(2.0) * k
    t_lin = np.where(w0 < 0, -w0, np.maximum(w0 - w_top, 0.0)) * C_L
    lin = dt <= t_lin
    w_lin = np.where(w0 < 0, w0 + dt / C_L, w0 - dt / C_L)
    start = np.where(w0 < 0, 0.0, np.minimum(w0, w_top))
    r = start / k
    t = np.tanh((dt - t_lin) / (C_L * k))
    w_rel = k * (r + t) / (1.0 + r * t)
    return s * np.where(lin, w_lin, w_rel)


def _position_step_clipped(y, v, x, tau, R_f, h):
    """Exact step of ``Y' = V, tau X' = clip(-Y - R_f V, -1, 1) - X`` with ``V`` frozen.

    ``Z = c0 + c1 t`` is linear in time, so the clipped input is linear or constant on at
    most three pieces, split where ``Z`` crosses -1 and 1; each piece is the exact lag.
    """
    c0, c1 = -y - R_f * v, -v
    cross = [np.where(c1 != 0, (b - c0) / c1, np.inf) for b in (-1.0, 1.0)]
    cuts = [np.clip(np.where(np.isfinite(c), c, h), 0.0, h) for c in cross]
    b1, b2 = np.minimum(*cuts), np.maximum(*cuts)
    for ta, tb in ((0.0, b1), (b1, b2), (b2, h)):
        dt = tb - ta
        z_mid = c0 + c1 * (0.5 * (ta + tb))
        clipped = np.abs(z_mid) > 1.0
        a = np.where(clipped, np.sign(z_mid), c0 + c1 * ta)
        b = np.where(clipped, 0.0, c1)
        x = a + b * (dt - tau) + (x - a + b * tau) * np.exp(-dt / tau)
    return y + v * h, x


def _ratio_step(y, u, x, tau, C_L, R_f, dt):
    """Exact flow of ``u = V/X`` with ``Y, X`` frozen: ``C_L|X| u' = 1 - b0 u - k u^2``.

    ``b0 = C_L (-sY - |X|)/tau`` and ``k = 1 - C_L R_f |X|/tau`` (the velocity feedback
    makes ``d|X|/dT`` depend on ``u``); used near the lock, where ``k > 0``. Its stable
    root is the slow manifold: ``rho`` approaching the lock, ``1/rho`` leaving it.
    With the valve input saturated at ``Z = zc`` (+-1) the same flow holds with ``Y = -zc``
    and ``R_f = 0`` (``tau dX/dT = zc - X`` does not depend on ``u``).
    """
    k_abs = np.abs(x)
    b0 = C_L * (-np.sign(x) * y - k_abs) / tau
    kq = 1.0 - C_L * R_f * k_abs / tau
    delta = np.sqrt(b0 * b0 + 4.0 * kq)
    up = (-b0 + delta) / (2.0 * kq)
    um = (-b0 - delta) / (2.0 * kq)
    g = (u - up) / (u - um) * np.exp(-delta * dt / (C_L * k_abs))
    return (up - um * g) / (1.0 - g)


def _on_manifold(y, u, x, tau, C_L, R_f, tol: float = _MANIFOLD_TOL):
    """Whether ``u = V/X`` is within ``tol`` (relative) of the stable root of
    :func:`_ratio_step` at the current ``Y, X`` (the slow manifold of the lock)."""
    b0 = C_L * (-np.sign(x) * y - np.abs(x)) / tau
    kq = 1.0 - C_L * R_f * np.abs(x) / tau
    up = (-b0 + np.sqrt(b0 * b0 + 4.0 * kq)) / (2.0 * kq)
    return np.abs(u - up) <= tol * up


def _linear_step(y, x, u, tau, R_f, h):
    """Exact step of ``Y' = u X, tau X' = -Y - (1 + R_f u) X`` with ``u`` frozen."""
    m = -0.5 * (1.0 + R_f * u) / tau
    q2 = m * m - u / tau
    qa = np.sqrt(np.abs(q2))
    qh = qa * h
    # cosh/sinh of q h for real q (q2 >= 0), cos/sin of |q| h for imaginary q
    real = q2 >= 0
    c = np.where(real, np.cosh(qh), np.cos(qh))
    small = qh < 1e-8
    sh = np.where(small, h, np.where(real, np.sinh(qh), np.sin(qh)) / np.where(small, 1.0, qa))
    e = np.exp(m * h)
    # exp(Mh) = e^{mh} [c I + sh (M - m I)],  M = [[0, u], [-1/tau, -(1 + R_f u)/tau]]
    return (e * ((c - sh * m) * y + sh * u * x),
            e * (-sh / tau * y + (c + sh * (-(1.0 + R_f * u) / tau - m)) * x))


def _linear_step_saturated(y, x, u, tau, zc, h):
    """Exact step of ``Y' = u X, tau X' = zc - X`` (valve input saturated at ``zc``) with
    ``u`` frozen."""
    lag = -tau * np.expm1(-h / tau)  # integral of exp(-t/tau) over the step
    return y + u * (zc * h + (x - zc) * lag), zc + (x - zc) * np.exp(-h / tau)


def _pressure_rate(y, v, x, p, s, tau, C_L, R_f, clip: bool):
    """``dP/dT`` at the state ``(Y, V, X)`` with load pressure ``p`` on branch ``s``."""
    z = -y - R_f * v
    if clip:
        z = np.clip(z, -1.0, 1.0)
    return pressure_rate(v, x, p / C_L, (z - x) / tau, s, clip)


def _v_split_clipped(y, v, x, tau, C_L, R_f, h):
    """:func:`_v_split` of the ``"relief_clip"`` model (clipped sub-flows)."""
    vh = _velocity_step_clipped(v, x, C_L, 0.5 * h)
    y1, x1 = _position_step_clipped(y, vh, x, tau, R_f, h)
    return vh, y1, x1, _velocity_step_clipped(vh, x1, C_L, 0.5 * h)


def _v_split(y, v, x, tau, C_L, R_f, h):
    """Strang step in (V | Y, X): returns V at the half step and the new Y, X, V."""
    vh = _velocity_step(v, x, C_L, 0.5 * h)
    y1, x1 = _position_step(y, vh, x, tau, R_f, h)
    return vh, y1, x1, _velocity_step(vh, x1, C_L, 0.5 * h)


def _u_split(y, v, x, tau, C_L, R_f, h):
    """Strang step in (u | Y, X) with u = V/X: same returns as :func:`_v_split`."""
    u_h = _ratio_step(y, v / x, x, tau, C_L, R_f, 0.5 * h)
    y1, x1 = _linear_step(y, x, u_h, tau, R_f, h)
    u1 = _ratio_step(y1, u_h, x1, tau, C_L, R_f, 0.5 * h)
    return u_h * x, y1, x1, u1 * x1


def _u_split_saturated(y, v, x, tau, C_L, zc, h):
    """:func:`_u_split` with the valve input saturated at ``Z = zc`` (+-1) over the step."""
    u_h = _ratio_step(-zc, v / x, x, tau, C_L, 0.0, 0.5 * h)
    y1, x1 = _linear_step_saturated(y, x, u_h, tau, zc, h)
    u1 = _ratio_step(-zc, u_h, x1, tau, C_L, 0.0, 0.5 * h)
    return u_h * x, y1, x1, u1 * x1


def _advance(y, v, x, t, bp, tb, my, mz, nl, ns, amp, sx, pc, z, ta, cl, rf, h0, clip: bool,
             eta: float, lock_resolution: float, tail_amplitude: float, t_max: float) -> list:
    """One step of every running lane.

    The arguments are :func:`solve_fast`'s working state (state, time, largest ``|P|`` and
    its time, largest ``Y`` and ``|Z|``, lock and step counts), then :func:`_at_state` of
    the state, the lane parameters and the options; returns the new working state followed
    by :func:`_at_state` of the new state.
    """
    xd = (z - x) / ta
    if clip:
        p_free = np.abs(pc) < 1.0
        pc = np.clip(pc, -1.0, 1.0)
        xd = (np.clip(z, -1.0, 1.0) - x) / ta
    rate = np.sqrt(v * v + (pc / cl) ** 2 + xd * xd)
    # Quiet: |P| and the limit at a coming lock are clearly below the largest |P| so far,
    # so no step can set G; there the step follows the solution's own rate.
    rho = lock_ratio(cl, np.abs(xd))
    p_lock = rho * rho - 1.0
    if clip:  # the relief valve opens at a lock whose limit exceeds 1
        p_free &= p_lock < 1.0
        p_lock = np.minimum(p_lock, 1.0)
    # ... and no lock is coming with a new largest Y (a Delta Y candidate).
    overshoot = (sx * xd < 0) & (y > 0) & (y > 0.5 * my)
    bq = _QUIET * bp
    quiet = (((np.abs(pc) < bq) & (p_lock < bq) & ~overshoot) | (amp < tail_amplitude))
    if clip:  # |P| = 1 reached: G = 1/C_L is final, only Delta Y still to find
        g_final = bp >= 1.0
        quiet_g = quiet | (amp < tail_amplitude)
        quiet |= g_final & ~overshoot
    h = np.where(quiet, np.maximum(h0, eta * amp / rate), h0)
    if clip:  # Delta Y still to find: steps of at most _CLIP_STEP_CAP h0
        h = np.where(g_final & ~quiet_g, np.minimum(h, _CLIP_STEP_CAP * h0), h)
        h = np.where(~g_final & (np.abs(pc) > _ONSET_P), h0 * _ONSET_H, h)
    # The splitting in u = V/X keeps the slow manifold of the lock exact; it needs
    # k = 1 - C_L R_f |X| / tau > 0 (else its Riccati part is unstable), so lanes
    # far from the lock with strong velocity feedback use the splitting in V.
    # Under the relief clip the u-splitting only where the pressure is not clipped (nor
    # likely to be within the step: u moves from its start towards the stable root, near
    # rho < sqrt 2 as p_lock < 1); where the valve input is saturated, with it frozen at
    # its limit zc (then k = 1 whatever R_f: the ratio flow of Y = -zc without velocity
    # feedback).
    ulane = (cl * rf * np.abs(x) < 0.5 * ta) & (x != 0)
    if clip:
        zc = np.where(np.abs(z) >= 1.0, np.sign(z), 0.0)
        ulane = (ulane | (zc != 0)) & (x != 0) & p_free
        y_r, rf_r = np.where(zc != 0, -zc, y), np.where(zc != 0, 0.0, rf)
    else:
        y_r, rf_r = y, rf
    # Resolve the |P| peak just before a lock that may set G.
    # (the velocity relaxes at the rate 2 rho / (C_L |X|) there)
    h_lock = lock_resolution * cl * np.abs(x) / rho
    # Once V/X has relaxed onto the slow manifold (u-splitting lanes), nothing is left
    # to resolve: the step only halves the distance to the lock.
    near = (p_lock > bq) & (h_lock < h)
    j = np.flatnonzero(near & ulane)
    if j.size:
        relaxed = _on_manifold(y_r[j], v[j] / x[j], x[j], ta[j], cl[j], rf_r[j])
        h_lock[j] = np.where(relaxed, np.maximum(h_lock[j], 0.5 * np.abs(x[j] / xd[j])),
                             h_lock[j])
        near[j] = h_lock[j] < h[j]
    if clip:
        near &= ~g_final
    h = np.where(near, np.maximum(h_lock, 1e-4 * h0), h)
    h = np.where(np.isfinite(h), h, 0.0)
    h = np.minimum(h, np.maximum(t_max - t, 0.0))
    if clip:  # the valve input frozen at zc (in R_f's place) where that is saturated
        groups = ((ulane & (zc == 0), _u_split, rf), (ulane & (zc != 0), _u_split_saturated, zc),
                  (~ulane, _v_split_clipped, rf))
    else:
        groups = ((ulane, _u_split, rf), (~ulane, _v_split, rf))
    vh, y1, x1, v1 = _split_step(y, v, x, ta, cl, h, groups)
    amp1, s1, p1_free, z1 = _at_state(y1, v1, x1, rf)
    crossed = s1 != sx
    # |P| at the step points (dP/dT below, for the Hermite refinement).
    p0 = pc  # clipped above under the relief clip
    p1 = np.clip(p1_free, -1.0, 1.0) if clip else p1_free
    # Refine only where the step resolves the velocity relaxation (C_L|X| >> h).
    far = ~crossed & (cl * np.minimum(np.abs(x), np.abs(x1)) > 5.0 * h)
    pm = np.maximum(np.abs(p0), np.abs(p1))
    th = np.where(np.abs(p1) >= np.abs(p0), 1.0, 0.0)
    j = _lanes(far & ~quiet)  # in a quiet step no interior peak can set G
    if j is not None:
        d0 = _pressure_rate(y[j], v[j], x[j], p0[j], sx[j], ta[j], cl[j], rf[j], clip)
        d1 = _pressure_rate(y1[j], v1[j], x1[j], p1[j], s1[j], ta[j], cl[j], rf[j], clip)
        # Only where the interpolant may exceed the largest |P| so far does its maximum
        # matter (elsewhere neither it nor its time is kept).
        k = _hermite_bound(pm[j], d0, d1, h[j]) > bp[j]
        if k.any():
            if not k.all():
                j = np.flatnonzero(k) if isinstance(j, slice) else j[k]
                d0, d1 = d0[k], d1[k]
            pm[j], th[j] = _hermite_max(p0[j], p1[j], d0, d1, h[j])
    if clip:
        pm = np.minimum(pm, 1.0)
    # V has the sign of X, so Y has interior maxima only at the crossings (added below);
    # with the relief valve open V keeps its sign through a crossing: maxima at V = 0.
    ym = np.maximum(y, y1)
    if clip:
        turn = np.flatnonzero((v > 0) & (v1 <= 0))
        if turn.size:
            ym[turn] = np.maximum(ym[turn], _hermite_top(y[turn], y1[turn], v[turn],
                                                         v1[turn], h[turn]))
    c = np.flatnonzero(crossed)
    if c.size:
        frac = x[c] / (x[c] - x1[c])
        yc = _hermite(y[c], y1[c], h[c] * v[c], h[c] * v1[c], frac)
        # at X = V = 0 the spool moves at |Z|/tau = |Y|/tau (clipped at 1/tau)
        rho = lock_ratio(cl[c], (np.minimum(np.abs(yc), 1.0) if clip else np.abs(yc)) / ta[c])
        p_lim = rho * rho - 1.0
        nl = nl.copy()
        if clip:  # a lock only where the relief valve shuts before X = 0 (from the
            # state at the step's start; where it stays open |P| = 1 sets pm already)
            shut = ~relief_open(v[c] / x[c], cl[c] * np.abs(xd[c]), p_lim)
            nl[c] += shut
            p_lim = np.where(shut, p_lim, 0.0)
        else:
            nl[c] += 1
        th[c] = np.where(p_lim >= pm[c], frac, th[c])
        pm[c] = np.maximum(pm[c], p_lim)
        ym[c] = np.maximum(ym[c], yc)
    better = pm > bp
    return [y1, v1, x1, t + h, np.where(better, pm, bp), np.where(better, t + th * h, tb),
            np.maximum(my, ym), np.maximum(mz, np.abs(z1)), nl, ns + 1, amp1, s1, p1_free, z1]


def _split_step(y, v, x, tau, C_L, h, groups):
    """One step of every lane through its own splitting only: ``groups`` holds
    ``(mask, step, arg)``, ``step(y, v, x, tau, C_L, arg, h)`` on the lanes of ``mask``
    (``arg``: ``R_f``, or the saturated valve input). Returns V at the half step and the
    new Y, X, V."""
    out = tuple(np.empty_like(y) for _ in range(4))
    for mask, step, arg in groups:
        j = _lanes(mask)
        if j is None:
            continue
        part = step(y[j], v[j], x[j], tau[j], C_L[j], arg[j], h[j])
        if isinstance(j, slice):  # every lane in this group: no scatter
            return part
        for whole, lanes in zip(out, part, strict=True):
            whole[j] = lanes
    return out


def _at_state(y, v, x, R_f):
    """Amplitude ``sqrt(Y^2 + V^2 + X^2)``, ``sgn X``, unclipped ``P`` and ``Z`` at a state
    (each step's end state is the next one's start: computed once)."""
    sx = np.sign(x)
    return np.sqrt(y * y + v * v + x * x), sx, sx - v * np.abs(v) / (x * x), -y - R_f * v


def _lanes(mask):
    """Indices of the lanes in ``mask``, a slice of all when all are (no gather), None when
    none is."""
    j = np.flatnonzero(mask)
    return None if j.size == 0 else slice(None) if j.size == mask.size else j


def solve_fast(tau, C_L, R_f, treatment: str = "as_written", h_rel: float = 2.5e-3,
               h_tau_floor: float = 0.3, eta: float = 5e-2, lock_resolution: float = 0.05,
               amp_stop: float = 1e-6, tail_amplitude: float = 1e-2, t_max: float = 2000.0,
               max_iter: int = 1_000_000, initial=None, delta_y_stop=None,
               progress: Progress | None = None) -> dict[str, np.ndarray]:
    """Solve the braking transient of eq (19) for every parameter set at once.

    Parameters
    ----------
    tau, C_L, R_f : array_like
        Parameter sets (broadcast together), constraints as :class:`.model.SoftServo`.
    treatment : str
        ``"as_written"`` or ``"relief_clip"`` (P and Z clipped to [-1, 1], see the module
        docstring). Measured against :func:`.solve.solve_reference` (BDF, rtol 1e-10) by
        benchmarks/hydraulic_sweep.py with the default settings: as written, worst
        relative G error 1.5e-5 and worst absolute Delta Y error 6.3e-6 on 60 random
        cases of the Table 1 grid; under ``"relief_clip"`` 9.1e-6 and 2.7e-5 there, and
        1.6e-5 and 2.0e-5 on its 16 hard cases (the valve input saturated at a lock, the
        relief valve open through ``X = 0``, ``max|P|`` grazing 1, the valve
        re-saturating, a limit cycle).
    h_rel : float
        Step wherever G may be set, ``h_rel * min(1, max(tau, h_tau_floor)) *
        max(1, tau)**0.5``; the error is second order in it.
    h_tau_floor : float
        Below this ``tau`` the step no longer shrinks with ``tau`` (the spool lag is solved
        exactly; on a sample of the Table 1 grid the relative G error at ``tau`` 0.1 - 0.2
        is below 3e-6 with the floor 0.3, against up to 4e-5 at larger ``tau``).
    eta : float
        Step where it may not (``|P|`` and the limit at a coming lock below 0.8 of the
        largest ``|P|`` so far, or amplitude below ``tail_amplitude``): ``eta`` times
        amplitude over rate of change, never shorter than the other.
    lock_resolution : float
        Approaching a lock whose one-sided limit ``rho^2 - 1`` (from the current ``a``)
        exceeds 0.8 of the largest ``|P|`` so far, the step is cut to
        ``lock_resolution * C_L |X| / rho`` so the sharp peak of ``|P|`` just before the
        crossing is resolved (``C_L |X| / rho`` is the velocity's relaxation time there);
        once ``V/X`` is within 1e-5 of its slow manifold (lanes split in ``u = V/X``),
        where the splitting is exact, the step need only halve the distance to the lock.
    amp_stop, tail_amplitude, t_max : float
        Stop below the amplitude ``amp_stop`` (``sqrt(Y^2 + V^2 + X^2)``); tail below
        ``tail_amplitude``; time limit.
    max_iter : int
        Iteration limit; exceeding it raises :class:`.solve.SolverError`.
    initial : (Y, V, X) array_like, optional
        Initial states (broadcast against the parameters); default eq (19). ``X`` must not
        be 0 and ``V`` must not have the opposite sign of ``X``.
    delta_y_stop : array_like, optional
        Per lane (broadcast): stop the lane as soon as its largest ``Y`` exceeds this. Its
        ``delta_Y`` is then only a lower bound, ``settled`` False, but ``delta_Y >
        delta_y_stop`` is decided exactly as by the whole run (for bisections on
        ``delta_Y``, where that comparison is all that is used).
    progress : Progress, optional
        Advanced by the number of lanes as they finish (a progress line every ~10 s).

    Returns
    -------
    dict of ndarray
        ``tau, C_L, R_f, G, delta_Y, T_G, max_abs_P, valid, max_abs_Z, n_locks, T_end,
        settled, n_steps`` per lane (fields as :class:`.solve.Outcome`).
    """
    clip = treatment == "relief_clip"
    tau, C_L, R_f = (np.array(a, dtype=float).ravel() for a in np.broadcast_arrays(tau, C_L, R_f))
    check_parameters(tau, C_L, R_f, treatment)
    n = tau.size
    if initial is None:
        Y, V, X = (np.asarray(a, dtype=float).copy() for a in initial_state(R_f))
    else:
        Y, V, X = (np.broadcast_to(np.asarray(a, dtype=float), (n,)).copy() for a in initial)
        if np.any(X == 0) or np.any(V * X < 0):
            raise ValueError("parameter initial invalid; allowed: X != 0 and V of the sign "
                             "of X (or 0)")
    T = np.zeros(n)
    H0 = h_rel * np.clip(tau, h_tau_floor, 1.0) * np.sqrt(np.maximum(1.0, tau))
    best_p, t_best = np.zeros(n), np.zeros(n)
    max_y, max_z = Y.copy(), np.abs(-Y - R_f * V)
    n_locks, n_steps = np.zeros(n, dtype=int), np.zeros(n, dtype=int)
    settled = np.zeros(n, dtype=bool)
    # Every lane's record, and the working copies of the lanes still running (only those:
    # a lane that finishes is written back and dropped at once, so no step is masked).
    record = (Y, V, X, T, best_p, t_best, max_y, max_z, n_locks, n_steps)
    lanes = [a.copy() for a in record] + list(_at_state(Y, V, X, R_f))
    stop = np.full(n, np.inf) if delta_y_stop is None else np.broadcast_to(
        np.asarray(delta_y_stop, dtype=float), (n,))
    params = [tau, C_L, R_f, H0, stop]
    idx = np.arange(n)
    # Divisions by X = 0 and overflows of masked-out branches are expected and discarded.
    with np.errstate(all="ignore"):
        for _ in range(max_iter):
            if idx.size == 0:
                break
            lanes = _advance(*lanes, *params[:4], clip, eta, lock_resolution, tail_amplitude,
                             t_max)
            t, amp = lanes[3], lanes[10]
            if not np.all(np.isfinite(amp)):
                i = int(np.flatnonzero(~np.isfinite(amp))[0])
                raise SolverError(f"solve_fast: non-finite state for tau={params[0][i]}, "
                                  f"C_L={params[1][i]}, R_f={params[2][i]} at "
                                  f"T={t[i]:.6g}")
            done = amp < amp_stop
            finished = done | (t >= t_max) | (lanes[6] > params[4])  # largest Y > its stop
            if finished.any():
                if progress is not None:
                    progress.advance(int(np.count_nonzero(finished)))
                settled[idx[done]] = True
                for whole, part in zip(record, lanes[:len(record)], strict=True):
                    whole[idx[finished]] = part[finished]
                keep = ~finished
                idx = idx[keep]
                lanes = [a[keep] for a in lanes]
                params = [a[keep] for a in params]
        else:
            bad = idx[:5]
            raise SolverError(f"solve_fast: {idx.size} lanes unfinished after "
                              f"max_iter={max_iter}, e.g. (tau, C_L, R_f) = "
                              f"{[(float(tau[i]), float(C_L[i]), float(R_f[i])) for i in bad]}")
    return {"tau": tau, "C_L": C_L, "R_f": R_f, "G": best_p / C_L,
            "delta_Y": np.maximum(max_y, 0.0), "T_G": t_best, "max_abs_P": best_p,
            "valid": best_p <= 1.0, "max_abs_Z": max_z, "n_locks": n_locks, "T_end": T,
            "settled": settled, "n_steps": n_steps}
