"""Fifteen-DOF nonlinear planetary model with translational DOFs and a planet-tooth crack (thesis section 3.2.3).

Degrees of freedom (N = 3 gives 15; thesis eq 3.102 with its duplicate eta_2 removed, E-DY-3)::

    q = [x_s, y_s, theta_s, x_c, y_c, theta_c, (xi_n, eta_n, theta_n) for n = 1..N]

Sun and carrier translations and (total) rotations; planet radial and tangential
motion relative to its pin on the carrier, and its rotation relative to the
carrier. The ring is fixed.

Kinematics (eq 3.100, corrected E-DY-1): the planet centre is
``p_n = r_c + (R_c + xi_n) e_r(b_n) + eta_n e_t(b_n)``, ``b_n = theta_c + phi_n``.
Kinetic energy (eq 3.104, E-DY-2)::

    T = 1/2 m_s |r_s'|^2 + 1/2 I_s theta_s'^2 + 1/2 m_c |r_c'|^2 + 1/2 I_c theta_c'^2
        + sum_n 1/2 m_p |p_n'|^2 + 1/2 I_p (theta_c' + theta_n')^2.

With ``p_n' = J_n(q) q'`` the equations of motion follow in Kane's form, which
is Lagrange's for these holonomic coordinates:
``M(q) q'' + sum_n m_p J_n^T (J_n' q') + dV/dq + D q' = Q``, where
``M(q) = sum m J^T J + ...`` and ``J_n' q'`` holds the Coriolis and centripetal
accelerations ``(-2 b' eta' - b'^2 (R_c + xi)) e_r + (2 b' xi' - b'^2 eta) e_t``.
``tests/dynamics/test_planetary_nonlinear.py`` checks them against a
finite-difference Lagrangian.

Potential energy (eq 3.105) uses the mesh deflections of eqs 3.106/3.107 with the
planet angles by atan2 (E-DY-4)::

    delta_sn = w_n . (sin(a_s - psi_sn), cos(a_s - psi_sn)) + R_s (theta_s - theta_c) + R_p theta_n,
    w_n = r_s - r_c - xi_n e_r - eta_n e_t,      psi_sn = atan2(p_ny - y_s, p_nx - x_s),
    delta_rn = u_n . (sin(psi_rn + a_r), -cos(psi_rn + a_r)) - R_r theta_c - R_p theta_n,
    u_n = r_c + xi_n e_r + eta_n e_t,             psi_rn = atan2(p_ny, p_nx).

Damping is stiffness proportional on the deformations only (mesh deflections and
bearing deflections), so it never damps the rigid rotation: ``c = beta k``.

Time integration is the shared generalized-alpha loop (:func:`gearfault.dynamics.integrators.integrate`) over
this model's compiled residual kernel (:meth:`NonlinearPlanetaryModel.kernel`) and its analytic iteration
matrix ``S = beta' M + gamma' C_t + K_t`` (:func:`_iteration_matrix_into`: everything but the geometric and
centripetal stiffness and ``d(M a)/dq``, which slow Newton's contraction to about 1e-6 per correction), formed
anew every :data:`REFRESH_EVERY` steps and whenever convergence slows. The code evaluates the angles psi through
their sines and cosines (the unit vectors between centres), which is the same formula without atan2. The mesh
stiffness is the rotational model's (:class:`~gearfault.dynamics.mesh_excitation.PlanetaryMeshExcitation`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numba
import numpy as np
import scipy.linalg

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int, require_non_negative, require_positive
from gearfault.dynamics.integrators import (
    ITERATION_MATRIX_SIGNATURE,
    RESIDUAL_SIGNATURE,
    GeneralizedAlpha,
    ResidualKernel,
    TimeIntegration,
    integrate,
)
from gearfault.dynamics.lin_parker import LinParkerModel
from gearfault.dynamics.mesh_excitation import PlanetaryMeshExcitation, validate_planetary_model
from gearfault.gears.kinematics import KinematicsResult
from gearfault.gears.mesh_stiffness import ToothFault
from gearfault.gears.planetary import PlanetaryGearSet

# Parameter vector layout (floats):
# 0 m_s, 1 I_s, 2 m_c, 3 I_c, 4 m_p, 5 I_p, 6 R_s, 7 R_p, 8 R_r, 9 R_c, 10 a_s, 11 a_r,
# 12 k_s, 13 k_c, 14 k_p, 15 beta (stiffness-proportional damping), 16 table_dt, 17 N,
# 18 cos a_s, 19 sin a_s, 20 cos a_r, 21 sin a_r (derived, so that the kernels make no call for them)
_P_LEN = 22
#: Steps between refreshes of the analytic iteration matrix: the carrier turns and the mesh stiffness moves little
#: in 16 steps, so Newton needs about 1.75 corrections per step, against 1.0 with a refresh at every step, whose
#: cost (forming S and its LU) is about two corrections'.
REFRESH_EVERY = 16
#: Default generalized-alpha step [s]: the largest step of 5 us / 2^k whose acceleration output has <= 1 % RMS
#: error on every DOF against scipy's DOP853 (rtol 1e-9) after the start transient, on the thesis's
#: simulation gear set: 0.49 % at 1.25 us, 2.0 % at 2.5 us, 7.7 % at 5 us (the error falls as step^2).
#: ``tests/dynamics/test_planetary.py`` asserts it.
NONLINEAR_DEFAULT_STEP_S = 1.25e-6


@numba.njit(cache=True)
def _deflections(q, i, cb, sb, pr, grad_s, grad_r):  # pragma: no cover - compiled
    """delta_s, delta_r of planet i (at carrier-frame angle b, cos b = cb, sin b = sb) and their gradients.

    Only the entries a mesh touches are written: 0-5 and the planet's own three (``6 + 3 i`` on); a caller reads
    no others. The angles psi of eqs 3.106/3.107 enter only through their sine and cosine, which are the
    components of the unit vector between the centres: no atan2 and no trigonometric call.
    """
    rs, rp, rr, rc = pr[6], pr[7], pr[8], pr[9]
    ca, sa, cr, sr = pr[18], pr[19], pr[20], pr[21]
    xs, ys, xc, yc = q[0], q[1], q[3], q[4]
    o = 6 + 3 * i
    xi, eta = q[o], q[o + 1]
    px = xc + (rc + xi) * cb - eta * sb
    py = yc + (rc + xi) * sb + eta * cb
    # derivatives of p wrt theta_c, xi, eta
    dpx_t = -(rc + xi) * sb - eta * cb
    dpy_t = (rc + xi) * cb - eta * sb
    # ---- sun mesh: psi = angle of (dx, dy); sin(a_s - psi) and cos(a_s - psi) by the angle-difference rule
    wx = xs - xc - xi * cb + eta * sb
    wy = ys - yc - xi * sb - eta * cb
    dx = px - xs
    dy = py - ys
    r2 = dx * dx + dy * dy
    inv_r = 1.0 / math.sqrt(r2)
    cp, sp = dx * inv_r, dy * inv_r
    ds_x = sa * cp - ca * sp
    ds_y = ca * cp + sa * sp
    dd_x = -ds_y
    dd_y = ds_x
    wdd = (wx * dd_x + wy * dd_y) / r2
    delta_s = wx * ds_x + wy * ds_y + rs * (q[2] - q[5]) + rp * q[o + 2]
    # psi derivatives: dpsi = (dx dY - dy dX)/r2 with X = px - xs, Y = py - ys
    grad_s[0] = ds_x + wdd * dy
    grad_s[1] = ds_y - wdd * dx
    grad_s[2] = rs
    grad_s[3] = -ds_x - wdd * dy
    grad_s[4] = -ds_y + wdd * dx
    dw_t_x = xi * sb + eta * cb
    dw_t_y = -xi * cb + eta * sb
    grad_s[5] = dw_t_x * ds_x + dw_t_y * ds_y + wdd * (dx * dpy_t - dy * dpx_t) - rs
    grad_s[o] = -cb * ds_x - sb * ds_y + wdd * (dx * sb - dy * cb)
    grad_s[o + 1] = sb * ds_x - cb * ds_y + wdd * (dx * cb + dy * sb)
    grad_s[o + 2] = rp
    # ---- ring mesh (ring fixed at the origin): psi_r = angle of p, sin/cos(psi_r + a_r) by the angle-sum rule
    ux = xc + xi * cb - eta * sb
    uy = yc + xi * sb + eta * cb
    pr2 = px * px + py * py
    inv_p = 1.0 / math.sqrt(pr2)
    cq, sq = px * inv_p, py * inv_p
    dr_x = sq * cr + cq * sr
    dr_y = -(cq * cr - sq * sr)
    ddr_x = -dr_y
    ddr_y = dr_x
    udd = (ux * ddr_x + uy * ddr_y) / pr2
    delta_r = ux * dr_x + uy * dr_y - rr * q[5] - rp * q[o + 2]
    grad_r[0] = 0.0
    grad_r[1] = 0.0
    grad_r[2] = 0.0
    grad_r[3] = dr_x - udd * py
    grad_r[4] = dr_y + udd * px
    du_t_x = -xi * sb - eta * cb
    du_t_y = xi * cb - eta * sb
    grad_r[5] = du_t_x * dr_x + du_t_y * dr_y + udd * (px * dpy_t - py * dpx_t) - rr
    grad_r[o] = cb * dr_x + sb * dr_y + udd * (px * sb - py * cb)
    grad_r[o + 1] = -sb * dr_x + cb * dr_y + udd * (px * cb + py * sb)
    grad_r[o + 2] = -rp
    return delta_s, delta_r


@numba.njit(cache=True, inline="always")
def _table_index(tables, t, dt):  # pragma: no cover - compiled
    """(i0, i1, fr): the two table columns around t and the weight of the second, shared by every mesh's table."""
    p = tables.shape[1]
    x = t / dt
    i0 = int(math.floor(x))
    fr = x - i0
    i0 = i0 % p
    i1 = i0 + 1
    if i1 == p:
        i1 = 0
    return i0, i1, fr


@numba.njit(cache=True)
def _table(tables, j, t, dt):  # pragma: no cover - compiled
    p = tables.shape[1]
    x = t / dt
    i0 = int(math.floor(x))
    fr = x - i0
    i0 = i0 % p
    return tables[j, i0] * (1.0 - fr) + tables[j, (i0 + 1) % p] * fr


@numba.njit(cache=True)
def _residual_into(q, v, a, t, pr, phis, tables, force, out, gs, gr):  # pragma: no cover - compiled
    """out = M(q) a + h(q, v) + dV/dq + D v - force, with gs and gr as scratch (n each)."""
    n = q.shape[0]
    npl = phis.shape[0]
    ms, i_s, mc, i_c, mp, i_p = pr[0], pr[1], pr[2], pr[3], pr[4], pr[5]
    rc = pr[9]
    ks, kc, kp, beta, dt = pr[12], pr[13], pr[14], pr[15], pr[16]
    for k in range(n):
        out[k] = -force[k]
    # sun and carrier inertia + bearings
    out[0] += ms * a[0] + ks * q[0] + beta * ks * v[0]
    out[1] += ms * a[1] + ks * q[1] + beta * ks * v[1]
    out[2] += i_s * a[2]
    out[3] += mc * a[3] + kc * q[3] + beta * kc * v[3]
    out[4] += mc * a[4] + kc * q[4] + beta * kc * v[4]
    out[5] += i_c * a[5]
    thd = v[5]
    thdd = a[5]
    i0, i1, fr = _table_index(tables, t, dt)
    for i in range(npl):
        o = 6 + 3 * i
        b = q[5] + phis[i]
        cb, sb = math.cos(b), math.sin(b)
        xi, eta = q[o], q[o + 1]
        xid, etad = v[o], v[o + 1]
        # planet centre acceleration in the rotating (e_r, e_t) frame, plus the carrier's
        ar = a[o] - 2.0 * thd * etad - thd * thd * (rc + xi) - thdd * eta
        at = a[o + 1] + 2.0 * thd * xid - thd * thd * eta + thdd * (rc + xi)
        ax = a[3] + ar * cb - at * sb
        ay = a[4] + ar * sb + at * cb
        fx, fy = mp * ax, mp * ay
        # J^T (m a): columns x_c, y_c, theta_c, xi, eta
        out[3] += fx
        out[4] += fy
        fr_ = fx * cb + fy * sb  # radial component
        ft_ = -fx * sb + fy * cb  # tangential component
        out[5] += ft_ * (rc + xi) - fr_ * eta
        out[o] += fr_ + kp * xi + beta * kp * xid
        out[o + 1] += ft_ + kp * eta + beta * kp * etad
        # planet rotation: I_p (theta_c'' + theta_n'')
        rot = i_p * (a[5] + a[o + 2])
        out[5] += rot
        out[o + 2] += rot
        # meshes: the gradients are nonzero on DOFs 0-5 and the planet's own three only
        d_s, d_r = _deflections(q, i, cb, sb, pr, gs, gr)
        k_s = tables[i, i0] * (1.0 - fr) + tables[i, i1] * fr
        k_r = tables[npl + i, i0] * (1.0 - fr) + tables[npl + i, i1] * fr
        vs = 0.0
        vr = 0.0
        for k in range(6):
            vs += gs[k] * v[k]
            vr += gr[k] * v[k]
        for k in range(o, o + 3):
            vs += gs[k] * v[k]
            vr += gr[k] * v[k]
        fs = k_s * d_s + beta * k_s * vs
        fr2 = k_r * d_r + beta * k_r * vr
        for k in range(6):
            out[k] += fs * gs[k] + fr2 * gr[k]
        for k in range(o, o + 3):
            out[k] += fs * gs[k] + fr2 * gr[k]


@numba.njit(cache=True)
def _iteration_matrix_into(q, v, t, pr, phis, tables, bp, gp, s, gs, gr):  # pragma: no cover - compiled
    """s = bp M(q) + gp C(q, v) + K(q, t): the residual's tangent, less three terms that are small at any step.

    Exact: M(q); the damping of bearings and meshes; the Coriolis and centripetal terms' velocity derivatives
    (gyroscopic, the largest term after M at the default step); the bearings' and meshes' stiffness
    ``k g g^T``. Left out: the geometric stiffness ``f dg/dq`` (mesh force over centre distance, about 1e-6 of
    ``bp M``), ``d(M a)/dq`` and the centripetal stiffness ``m_p theta_c'^2``. They slow Newton's convergence by
    that ratio and do not move its fixed point, which is the residual's zero.
    """
    n = q.shape[0]
    npl = phis.shape[0]
    ms, i_s, mc, i_c, mp, i_p = pr[0], pr[1], pr[2], pr[3], pr[4], pr[5]
    rc = pr[9]
    ks, kc, kp, beta, dt = pr[12], pr[13], pr[14], pr[15], pr[16]
    for r in range(n):
        for c in range(n):
            s[r, c] = 0.0
    cks = 1.0 + gp * beta
    s[0, 0] = bp * ms + cks * ks
    s[1, 1] = bp * ms + cks * ks
    s[2, 2] = bp * i_s
    s[3, 3] = bp * mc + cks * kc
    s[4, 4] = bp * mc + cks * kc
    s[5, 5] = bp * i_c
    thd = v[5]
    i0, i1, fr = _table_index(tables, t, dt)
    for i in range(npl):
        o = 6 + 3 * i
        b = q[5] + phis[i]
        cb, sb = math.cos(b), math.sin(b)
        xi, eta = q[o], q[o + 1]
        xid, etad = v[o], v[o + 1]
        # mass: m_p J^T J over (x_c, y_c, theta_c, xi, eta) and the planet inertia over (theta_c, theta_n)
        j5x = -(rc + xi) * sb - eta * cb
        j5y = (rc + xi) * cb - eta * sb
        bm = bp * mp
        s[3, 3] += bm
        s[4, 4] += bm
        s[3, 5] += bm * j5x
        s[5, 3] += bm * j5x
        s[4, 5] += bm * j5y
        s[5, 4] += bm * j5y
        s[5, 5] += bm * (j5x * j5x + j5y * j5y) + bp * i_p
        s[3, o] += bm * cb
        s[o, 3] += bm * cb
        s[3, o + 1] -= bm * sb
        s[o + 1, 3] -= bm * sb
        s[4, o] += bm * sb
        s[o, 4] += bm * sb
        s[4, o + 1] += bm * cb
        s[o + 1, 4] += bm * cb
        # J_5 . e_r = -eta, J_5 . e_t = R_c + xi
        s[5, o] -= bm * eta
        s[o, 5] -= bm * eta
        s[5, o + 1] += bm * (rc + xi)
        s[o + 1, 5] += bm * (rc + xi)
        s[o, o] += bm + cks * kp
        s[o + 1, o + 1] += bm + cks * kp
        s[5, o + 2] += bp * i_p
        s[o + 2, 5] += bp * i_p
        s[o + 2, o + 2] += bp * i_p
        # gyroscopic: d(a_r)/dv and d(a_t)/dv on (theta_c, xi, eta), through the rows of J^T:
        # theta_c with (dar5, dat5); xi with (0, 2 theta_c'); eta with (-2 theta_c', 0)
        gm = gp * mp
        dar5 = -2.0 * etad - 2.0 * thd * (rc + xi)
        dat5 = 2.0 * xid - 2.0 * thd * eta
        _gyro_column(s, 5, o, gm * dar5, gm * dat5, cb, sb, rc + xi, eta)
        _gyro_column(s, o, o, 0.0, 2.0 * gm * thd, cb, sb, rc + xi, eta)
        _gyro_column(s, o + 1, o, -2.0 * gm * thd, 0.0, cb, sb, rc + xi, eta)
        # meshes: (1 + gp beta) k g g^T on the nine DOFs a mesh touches (0-5 and o..o+2)
        _deflections(q, i, cb, sb, pr, gs, gr)
        cs = cks * (tables[i, i0] * (1.0 - fr) + tables[i, i1] * fr)
        cr = cks * (tables[npl + i, i0] * (1.0 - fr) + tables[npl + i, i1] * fr)
        for a in range(o + 3):
            if 6 <= a < o:
                continue
            fa = cs * gs[a]
            ga = cr * gr[a]
            for c in range(6):
                s[a, c] += fa * gs[c] + ga * gr[c]
            for c in range(o, o + 3):
                s[a, c] += fa * gs[c] + ga * gr[c]


@numba.njit(cache=True, inline="always")
def _gyro_column(s, col, o, dar, dat, cb, sb, lever, eta):  # pragma: no cover - compiled
    """Add the velocity derivative (dar, dat) of a planet's (radial, tangential) force, times m_p, to column col."""
    s[3, col] += cb * dar - sb * dat
    s[4, col] += sb * dar + cb * dat
    s[5, col] += dat * lever - dar * eta
    s[o, col] += dar
    s[o + 1, col] += dat


@numba.njit(cache=True)
def _residual(q, v, a, t, pr, phis, tables, force, out):  # pragma: no cover - compiled
    """out = M(q) a + h(q, v) + dV/dq + D v - force."""
    n = q.shape[0]
    _residual_into(q, v, a, t, pr, phis, tables, force, out, np.empty(n), np.empty(n))


@numba.njit(RESIDUAL_SIGNATURE, cache=True)
def _residual_kernel(q, v, a, t, params, arrays, tables, work, out):  # pragma: no cover - compiled
    """:func:`_residual` in the step loop's signature: params = [parameter vector, planet angles, forces]."""
    n = q.shape[0]
    npl = int(params[17])
    _residual_into(
        q,
        v,
        a,
        t,
        params[:_P_LEN],
        params[_P_LEN : _P_LEN + npl],
        tables,
        params[_P_LEN + npl : _P_LEN + npl + n],
        out,
        work[:n],
        work[n : 2 * n],
    )


@numba.njit(ITERATION_MATRIX_SIGNATURE, cache=True)
def _iteration_matrix_kernel(q, v, a, t, params, arrays, tables, work, bp, gp, s):  # pragma: no cover - compiled
    """:func:`_iteration_matrix_into` in the step loop's signature (``params`` as :func:`_residual_kernel`'s)."""
    n = q.shape[0]
    npl = int(params[17])
    _iteration_matrix_into(
        q, v, t, params[:_P_LEN], params[_P_LEN : _P_LEN + npl], tables, bp, gp, s, work[:n], work[n : 2 * n]
    )


@numba.njit(cache=True)
def _potential(q, t, pr, phis, tables):  # pragma: no cover - compiled
    """V(q, t): mesh and bearing strain energy (J)."""
    n = q.shape[0]
    npl = phis.shape[0]
    gs = np.empty(n)
    gr = np.empty(n)
    v = 0.5 * pr[12] * (q[0] ** 2 + q[1] ** 2) + 0.5 * pr[13] * (q[3] ** 2 + q[4] ** 2)
    for i in range(npl):
        o = 6 + 3 * i
        v += 0.5 * pr[14] * (q[o] ** 2 + q[o + 1] ** 2)
        b = q[5] + phis[i]
        d_s, d_r = _deflections(q, i, math.cos(b), math.sin(b), pr, gs, gr)
        v += 0.5 * _table(tables, i, t, pr[16]) * d_s**2 + 0.5 * _table(tables, npl + i, t, pr[16]) * d_r**2
    return v


@numba.njit(cache=True)
def _mass_matrix(q, pr, phis):  # pragma: no cover - compiled
    """M(q) = diag(sun, carrier) + sum_n m_p J_n^T J_n + I_p (e_c + e_n)(e_c + e_n)^T."""
    n = q.shape[0]
    m = np.zeros((n, n))
    m[0, 0] = m[1, 1] = pr[0]
    m[2, 2] = pr[1]
    m[3, 3] = m[4, 4] = pr[2]
    m[5, 5] = pr[3]
    mp, ip, rc = pr[4], pr[5], pr[9]
    jx = np.zeros(n)
    jy = np.zeros(n)
    for i in range(phis.shape[0]):
        o = 6 + 3 * i
        b = q[5] + phis[i]
        cb, sb = math.cos(b), math.sin(b)
        xi, eta = q[o], q[o + 1]
        for k in range(n):
            jx[k] = 0.0
            jy[k] = 0.0
        jx[3] = 1.0
        jy[4] = 1.0
        jx[5] = -(rc + xi) * sb - eta * cb
        jy[5] = (rc + xi) * cb - eta * sb
        jx[o] = cb
        jy[o] = sb
        jx[o + 1] = -sb
        jy[o + 1] = cb
        for r in (3, 4, 5, o, o + 1):
            for c in (3, 4, 5, o, o + 1):
                m[r, c] += mp * (jx[r] * jx[c] + jy[r] * jy[c])
        m[5, 5] += ip
        m[5, o + 2] += ip
        m[o + 2, 5] += ip
        m[o + 2, o + 2] += ip
    return m


@numba.njit(cache=True)
def _first_order_rhs(t, y, pr, phis, tables, force):  # pragma: no cover - compiled
    """y' for y = [q, v]: v and M(q)^-1 (f - N(q, v, t)), for scipy's solve_ivp."""
    n = y.shape[0] // 2
    q = y[:n].copy()
    v = y[n:].copy()
    r = np.empty(n)
    _residual(q, v, np.zeros(n), t, pr, phis, tables, force, r)
    m = _mass_matrix(q, pr, phis)
    out = np.empty(2 * n)
    out[:n] = v
    out[n:] = np.linalg.solve(m, -r)
    return out


@dataclass(frozen=True)
class NonlinearPlanetaryModel:
    """The 15-DOF model (see the module docstring).

    The speed, the faults and the fields from ``faulty_planet`` on define its mesh excitation
    (:class:`PlanetaryMeshExcitation`, :attr:`excitation`), in the geometric stiffness form.

    Parameters
    ----------
    gearset : PlanetaryGearSet
        Geometry (base radii, planet-centre radius = sun-planet centre distance).
    params : LinParkerModel
        Masses, I/r**2 (converted with the base radii and R_c), mean mesh stiffnesses,
        bearing stiffnesses k_s (sun), k_c (carrier), k_p (planets), pressure angles.
    sun_speed_hz : float
        Nominal sun speed [Hz] (> 0); the rigid rotation the model starts from.
    input_torque_n_m : float
        Driving torque on theta_s [N m] (>= 0), balanced on theta_c.
    damping_ratio : float
        zeta [-] (>= 0) of the stiffness-proportional damping beta = 2 zeta / (2 pi f_ref).
    damping_reference_hz : float
        f_ref [Hz] (> 0), the frequency at which that damping has the ratio zeta.
    sun_fault : ToothCrack, SurfaceDamage or MissingTooth, optional
        Sun-tooth fault of the mesh excitation.
    planet_fault : ToothCrack, SurfaceDamage or MissingTooth, optional
        Planet-tooth fault (on the flank that meshes with the sun) of planet ``faulty_planet``.
    faulty_planet : int
        Index, from 0, of the faulty planet.
    points_per_mesh : int
        Resolution of the mesh-stiffness tables per mesh period (>= 16).
    face_width_m : float
        Face width [m] that shapes the tooth stiffness.
    constant_mesh_stiffness : bool
        Hold every mesh at its mean stiffness (for validations and :meth:`natural_frequencies_hz`).

    Raises
    ------
    InputError
        If a speed, torque or damping value is out of its range above, or
        :func:`~gearfault.dynamics.mesh_excitation.validate_planetary_model` refuses the model.
    """

    gearset: PlanetaryGearSet
    params: LinParkerModel
    sun_speed_hz: float = 6.0
    input_torque_n_m: float = 100.0
    damping_ratio: float = 0.02
    damping_reference_hz: float = 3000.0
    sun_fault: ToothFault | None = None
    planet_fault: ToothFault | None = None
    faulty_planet: int = 0
    points_per_mesh: int = 64
    face_width_m: float = 0.02
    constant_mesh_stiffness: bool = False

    def __post_init__(self) -> None:
        require_positive(self.sun_speed_hz, "sun_speed_hz")
        require_non_negative(self.input_torque_n_m, "input_torque_n_m")
        require_non_negative(self.damping_ratio, "damping_ratio")
        require_positive(self.damping_reference_hz, "damping_reference_hz")
        validate_planetary_model(self)

    @cached_property
    def excitation(self) -> PlanetaryMeshExcitation:
        """The phased mesh-stiffness excitation (the rotational model's), constant if ``constant_mesh_stiffness``."""
        return PlanetaryMeshExcitation.of_model(self, constant=self.constant_mesh_stiffness)

    @property
    def kin(self) -> KinematicsResult:
        """Kinematics at the model's sun speed."""
        return self.excitation.kin

    # ------------------------------------------------------------------ geometry
    @property
    def n_dof(self) -> int:
        """6 + 3 N."""
        return 6 + 3 * self.gearset.n_planets

    @property
    def dof_labels(self) -> tuple[str, ...]:
        """Labels in DOF order."""
        lab = ["sun.x", "sun.y", "sun.theta", "carrier.x", "carrier.y", "carrier.theta"]
        for n in range(1, self.gearset.n_planets + 1):
            lab += [f"planet{n}.xi", f"planet{n}.eta", f"planet{n}.theta"]
        return tuple(lab)

    def radii(self) -> tuple[float, float, float, float]:
        """R_s, R_p, R_r (base radii) and R_c (planet-centre radius) (m).

        Returns
        -------
        r_sun, r_planet, r_ring, r_centre : float
            Sun, planet and ring base radii and the planet-centre radius (sun-planet centre distance) [m].
        """
        g = self.gearset
        return g.base_radius_sun_m, g.base_radius_planet_m, g.base_radius_ring_m, g.centre_distance_sun_planet_m

    def nominal_speeds_rad_s(self) -> tuple[float, float, float]:
        """Rigid-body speeds (sun, carrier, planet relative to carrier) consistent with the radii (rad/s).

        Returns
        -------
        w_sun, w_carrier, w_planet : float
            Sun speed 2 pi f_s, carrier speed ``w_s R_s / (R_s + R_r)`` and planet speed relative to the carrier
            ``-R_r w_c / R_p`` [rad/s].
        """
        rs, rp, rr, _ = self.radii()
        k = self.kin
        ws = 2 * math.pi * k.sun_speed_hz
        wc = ws * rs / (rs + rr)
        wp = -rr * wc / rp
        return ws, wc, wp

    def parameter_vector(self, *, beta: float | None = None, dt: float = 1.0) -> FloatArray:
        """Packed parameters for the compiled kernel.

        Parameters
        ----------
        beta : float, optional
            Stiffness-proportional damping coefficient [s]; default ``2 zeta / (2 pi f_ref)`` from the model.
        dt : float
            Time step of the mesh-stiffness tables the kernel will read [s]; the default 1.0 is a placeholder for
            uses that read no table (the mass matrix).

        Returns
        -------
        ndarray, shape (22,)
            m_s, I_s, m_c, I_c, m_p, I_p, R_s, R_p, R_r, R_c, a_s, a_r, k_s, k_c, k_p, beta, dt, N (SI: [kg],
            [kg m^2], [m], [rad], [N/m], [s]; the moments of inertia are the params' I/r**2 times r**2), then
            cos a_s, sin a_s, cos a_r, sin a_r [-].
        """
        p = self.params
        rs, rp, rr, rc = self.radii()
        if beta is None:
            beta = 2 * self.damping_ratio / (2 * math.pi * self.damping_reference_hz)
        return np.array(
            [
                p.mass_sun_kg,
                p.inertia_sun_kg * rs**2,
                p.mass_carrier_kg,
                p.inertia_carrier_kg * rc**2,
                p.mass_planet_kg,
                p.inertia_planet_kg * rp**2,
                rs,
                rp,
                rr,
                rc,
                p.pressure_angle_sun_rad,
                p.pressure_angle_ring_rad,
                p.bearing_stiffness_sun_n_m,
                p.bearing_stiffness_carrier_n_m,
                p.bearing_stiffness_planet_n_m,
                beta,
                dt,
                float(self.gearset.n_planets),
                math.cos(p.pressure_angle_sun_rad),
                math.sin(p.pressure_angle_sun_rad),
                math.cos(p.pressure_angle_ring_rad),
                math.sin(p.pressure_angle_ring_rad),
            ]
        )

    def forces(self) -> FloatArray:
        """Generalised forces: sun torque on theta_s, balancing carrier torque on theta_c.

        Returns
        -------
        ndarray, shape (n_dof,)
            T on theta_s and ``-T (R_s + R_r) / R_s`` on theta_c [N m], zero elsewhere.
        """
        rs, _, rr, _ = self.radii()
        ws, _, _ = self.nominal_speeds_rad_s()
        t = self.input_torque_n_m * (1 if ws > 0 else -1)
        f = np.zeros(self.n_dof)
        f[2] = t
        f[5] = -t * (rs + rr) / rs
        return f

    def tables(self) -> tuple[FloatArray, float]:
        """Mesh-stiffness tables (the excitation's, read-only) and their time step (s).

        Returns
        -------
        tables : ndarray, shape (2 N, p)
            :attr:`PlanetaryMeshExcitation.tables`, sun meshes then ring meshes [N/m].
        dt : float
            Their time step [s].
        """
        return self.excitation.tables

    def residual(
        self,
        q: FloatArray,
        v: FloatArray,
        a: FloatArray,
        t: float,
        *,
        beta: float | None = None,
        include_force: bool = True,
    ) -> FloatArray:
        """M(q) a + h(q, v) + dV/dq + D v - f (numpy-callable wrapper of the compiled residual).

        Parameters
        ----------
        q, v, a : ndarray, shape (n_dof,)
            Coordinates ([m] for translations, [rad] for rotations), their rates and second derivatives.
        t : float
            Time [s], for the mesh-stiffness tables.
        beta : float, optional
            Stiffness-proportional damping coefficient [s]; the model's by default.
        include_force : bool
            Subtract the generalised forces f (else f = 0).

        Returns
        -------
        ndarray, shape (n_dof,)
            The residual, a generalised force per DOF ([N] on translations, [N m] on rotations).
        """
        tab, dt = self.tables()
        out = np.empty(self.n_dof)
        f = self.forces() if include_force else np.zeros(self.n_dof)
        _residual(
            np.asarray(q, float),
            np.asarray(v, float),
            np.asarray(a, float),
            float(t),
            self.parameter_vector(beta=beta, dt=dt),
            np.asarray(self.gearset.planet_angles, float),
            tab,
            f,
            out,
        )
        return out

    def mass_matrix(self, q: FloatArray) -> FloatArray:
        """M(q) (kg, kg m, kg m**2 entries).

        Parameters
        ----------
        q : ndarray, shape (n_dof,)
            Coordinates; M depends on the carrier angle and the planets' radial and tangential positions.

        Returns
        -------
        ndarray, shape (n_dof, n_dof)
            The symmetric mass matrix: [kg] between translations, [kg m] across, [kg m^2] between rotations.
        """
        return _mass_matrix(
            np.asarray(q, float), self.parameter_vector(), np.asarray(self.gearset.planet_angles, float)
        )

    def first_order_rhs(self) -> tuple[object, FloatArray]:
        """``(f, y0)`` with ``f(t, y)`` the compiled first-order right-hand side, for scipy's solve_ivp.

        Returns
        -------
        rhs : callable ``rhs(t, y) -> ndarray, shape (2 n_dof,)``
            ``y' = [v, M(q)^-1 (f - N(q, v, t))]`` for ``y = [q, v]`` at the time t [s].
        y0 : ndarray, shape (2 n_dof,)
            :meth:`initial_state` (static deflection included) as ``[q0, v0]``.
        """
        tab, dt = self.tables()
        pr = self.parameter_vector(dt=dt)
        phis = np.asarray(self.gearset.planet_angles, float)
        force = self.forces()
        q0, v0 = self.initial_state()

        def rhs(t: float, y: FloatArray) -> FloatArray:
            return _first_order_rhs(float(t), np.asarray(y, float), pr, phis, tab, force)

        return rhs, np.concatenate([q0, v0])

    def kinetic_energy(self, q: FloatArray, v: FloatArray) -> float:
        """T = 1/2 v^T M(q) v (J).

        Parameters
        ----------
        q, v : ndarray, shape (n_dof,)
            Coordinates ([m], [rad]) and their rates ([m/s], [rad/s]).

        Returns
        -------
        float
            The kinetic energy [J].
        """
        return 0.5 * float(v @ self.mass_matrix(q) @ v)

    def potential_energy(self, q: FloatArray, t: float = 0.0) -> float:
        """V(q, t) (J).

        Parameters
        ----------
        q : ndarray, shape (n_dof,)
            Coordinates ([m], [rad]).
        t : float
            Time [s], for the mesh stiffnesses.

        Returns
        -------
        float
            Strain energy of the meshes and bearings [J].
        """
        tab, dt = self.tables()
        return float(
            _potential(
                np.asarray(q, float),
                float(t),
                self.parameter_vector(dt=dt),
                np.asarray(self.gearset.planet_angles, float),
                tab,
            )
        )

    def linearised_stiffness(self, *, t: float = 0.0, eps: float = 1e-9) -> FloatArray:
        """dN/dq at rest (q = 0, no speed, no load), by central differences.

        Parameters
        ----------
        t : float
            Time [s] at which the mesh stiffnesses are read.
        eps : float
            Difference step of every coordinate (in [m] or [rad]).

        Returns
        -------
        ndarray, shape (n_dof, n_dof)
            The tangent stiffness, without damping: [N/m] between translations, [N m/rad] between rotations,
            [N/rad] across.
        """
        n = self.n_dof
        z = np.zeros(n)
        k = np.empty((n, n))
        for c in range(n):
            e = np.zeros(n)
            e[c] = eps
            k[:, c] = (
                self.residual(e, z, z, t, beta=0.0, include_force=False)
                - self.residual(-e, z, z, t, beta=0.0, include_force=False)
            ) / (2 * eps)
        return k

    def natural_frequencies_hz(self) -> FloatArray:
        """Frequencies of the linearisation at rest with mean mesh stiffness (Hz).

        Returns
        -------
        ndarray, shape (n_dof,)
            Undamped natural frequencies of :meth:`linearised_stiffness` (symmetrised) and M(0), ascending [Hz].
        """
        mean = NonlinearPlanetaryModel(**{**self._init_kwargs(), "constant_mesh_stiffness": True})
        k = mean.linearised_stiffness()
        m = mean.mass_matrix(np.zeros(self.n_dof))
        lam = scipy.linalg.eigh(0.5 * (k + k.T), m, eigvals_only=True)
        return np.sqrt(np.clip(lam, 0, None)) / (2 * math.pi)

    def _init_kwargs(self) -> dict:
        return {
            f: getattr(self, f)
            for f in (
                "gearset",
                "params",
                "sun_speed_hz",
                "input_torque_n_m",
                "damping_ratio",
                "damping_reference_hz",
                "sun_fault",
                "planet_fault",
                "faulty_planet",
                "points_per_mesh",
                "face_width_m",
                "constant_mesh_stiffness",
            )
        }

    def initial_state(self, *, static: bool = True) -> tuple[FloatArray, FloatArray]:
        """Nominal rigid rotation plus (optionally) the static deflection under the torques, carrier angle held.

        Parameters
        ----------
        static : bool
            Add the static deflection (Newton on the residual at rest in the rotating frame).

        Returns
        -------
        q, v : ndarray, shape (n_dof,)
            Copies (the model keeps its own).
        """
        q, v = self._static_state if static else self._rigid_state
        return q.copy(), v.copy()

    @cached_property
    def _rigid_state(self) -> tuple[FloatArray, FloatArray]:
        n = self.n_dof
        ws, wc, wp = self.nominal_speeds_rad_s()
        v = np.zeros(n)
        v[2], v[5] = ws, wc
        for i in range(self.gearset.n_planets):
            v[8 + 3 * i] = wp
        return np.zeros(n), v

    @cached_property
    def _static_state(self) -> tuple[FloatArray, FloatArray]:
        n = self.n_dof
        q, v = (x.copy() for x in self._rigid_state)
        free = [k for k in range(n) if k != 5]
        for _ in range(30):
            r = self.residual(q, v, np.zeros(n), 0.0, beta=0.0)
            if np.max(np.abs(r[free])) < 1e-9 * max(1.0, np.max(np.abs(self.forces()))):
                break
            jac = np.empty((n, n))
            for c in range(n):
                e = np.zeros(n)
                h = 1e-9 if c not in (2, 5) and (c - 8) % 3 != 0 else 1e-8
                e[c] = h
                jac[:, c] = (self.residual(q + e, v, np.zeros(n), 0.0, beta=0.0) - r) / h
            q[free] -= np.linalg.solve(jac[np.ix_(free, free)], r[free])
        return q, v

    def kernel(self) -> ResidualKernel:
        """The model's compiled residual and its data for :func:`~gearfault.dynamics.integrators.integrate`.

        Returns
        -------
        ResidualKernel
            With the analytic iteration matrix (:func:`_iteration_matrix_into`) formed anew at every step, so that
            each step is one or two Newton corrections; the finite-difference steps (1e-8 rad, 1e-10 m) serve
            the tests that check that matrix. The Newton step test weights rotations by R_c.
        """
        tab, dt = self.tables()
        labels = self.dof_labels
        params = np.concatenate(
            [self.parameter_vector(dt=dt), np.asarray(self.gearset.planet_angles, float), self.forces()]
        )
        return ResidualKernel(
            _residual_kernel,
            params,
            np.zeros((1, 1)),
            np.array(tab),
            eps=np.array([1e-8 if lab.endswith("theta") else 1e-10 for lab in labels]),
            eps_weight=np.array([self.radii()[3] if lab.endswith("theta") else 1.0 for lab in labels]),
            force_scale=max(1.0, float(np.max(np.abs(self.forces())))),
            iteration_matrix=_iteration_matrix_kernel,
            work_size=2 * self.n_dof,
            refresh_every=REFRESH_EVERY,
        )

    def simulate(
        self,
        *,
        duration_s: float,
        method: GeneralizedAlpha | None = None,
        output_every: int = 1,
        static_start: bool = True,
        perturbation: tuple[FloatArray, FloatArray] | None = None,
    ) -> TimeIntegration:
        """Integrate with generalized-alpha (Arnold & Bruels) and Newton iterations.

        Parameters
        ----------
        duration_s : float
            Simulated time [s]; at least one mesh period.
        method : GeneralizedAlpha, optional
            Spectral radius, step, Newton tolerance (relative to the largest generalised force, at least 1) and
            iterations per step; the default is rho_inf = 0.8, a step of :data:`NONLINEAR_DEFAULT_STEP_S`
            (1.25 us) and a tolerance of 1e-7.
        output_every : int
            Keep every n-th step.
        static_start : bool
            Start from the static deflection under the torques (else from the rigid rotation).
        perturbation : (dq, dv), optional
            Added to the initial state.

        Returns
        -------
        TimeIntegration
            With the Newton iterations per step and the iteration-matrix refreshes as statistics.

        Raises
        ------
        InputError
            If ``duration_s`` is not positive or is shorter than one mesh period, or ``output_every`` is not an
            integer >= 1.
        ConvergenceError
            If a step's Newton iteration does not converge (:func:`~gearfault.dynamics.integrators.integrate`).
        """
        ga = method if method is not None else GeneralizedAlpha(step_s=NONLINEAR_DEFAULT_STEP_S)
        mesh_period = self.kin.mesh_period_s
        if require_positive(duration_s, "duration_s") < mesh_period:
            raise InputError(f"duration_s = {duration_s:g} s: shorter than one mesh period ({mesh_period:.4g} s)")
        require_int(output_every, "output_every", minimum=1)
        kernel = self.kernel()
        q0, v0 = self.initial_state(static=static_start)
        if perturbation is not None:
            q0 = q0 + np.asarray(perturbation[0], float)
            v0 = v0 + np.asarray(perturbation[1], float)
        r0 = np.empty(self.n_dof)
        _residual_kernel(
            q0,
            v0,
            np.zeros(self.n_dof),
            0.0,
            kernel.params,
            kernel.arrays,
            kernel.tables,
            np.zeros(kernel.work_size),
            r0,
        )
        a0 = np.linalg.solve(self.mass_matrix(q0), -r0)  # M a0 = f - N(q0, v0): eq 3.137 corrected (E-DY-14)
        return integrate(
            kernel, q0, v0, a0, method=ga, n_steps=round(duration_s / ga.step_s), output_every=output_every
        )


def lin_parker_clamped_ring(params: LinParkerModel) -> tuple[FloatArray, FloatArray]:
    """Lin & Parker M and K with the ring's three DOFs removed (a fixed ring), for validation.

    Parameters
    ----------
    params : LinParkerModel
        The Lin & Parker model.

    Returns
    -------
    m : ndarray, shape (n_dof - 3, n_dof - 3)
        Its mass matrix without the ring rows and columns [kg].
    k : ndarray, shape (n_dof - 3, n_dof - 3)
        Its stiffness matrix without them [N/m].
    """
    m, k = params.mass_matrix(), params.stiffness_matrix()
    keep = [i for i in range(params.n_dof) if i not in (3, 4, 5)]
    return m[np.ix_(keep, keep)], k[np.ix_(keep, keep)]
