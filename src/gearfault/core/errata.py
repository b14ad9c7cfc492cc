"""Registry of the thesis misprints gearfault corrects (see docs/ERRATA.md).

Each artefact lists, in its ``errata`` attribute, the entries that changed one
of its numbers. The identifiers are anchors in docs/ERRATA.md.
"""

from __future__ import annotations

ERRATA: dict[str, str] = {
    "E-LP-1": "Table 3.1: stiffnesses are N/m (not N/mm), k_ru = 1e9 N/m acts on u = r theta, and the "
    "required carrier bearing k_c = 1e8 N/m is missing.",
    "E-LP-2": "Table 3.2 'Computed' column (1476.3, 2663.6, ...) is not reproducible; gearfault compares "
    "with Lin & Parker's published column (to 0.1 %).",
    "E-MP-1": "Eq 3.63 prints B1P1 = M1P1 + M1B1; the numbers require M1P1 - M1B1.",
    "E-MP-2": "Table 3.6 gamma_rs = -0.2811 follows only from the sun's base pitch and the wrong sign; the "
    "planet-consistent geometry gives +0.3264, confirmed by an independent tooth-angle formula.",
    "E-MP-3": "Table 3.5 calls 97.8 mm the ring 'root' radius; it is the ring tip (inner) radius. The "
    "internal contact length of eq 3.8 is +a sin(alpha), not -R_c sin(alpha).",
    "E-MP-4": "Table 3.5 planet base tooth thickness 5.7072 mm equals the planet base pitch (zero tooth "
    "space); a standard planet has 4.7165 mm, which gives gamma_rs = 0.5.",
    "E-MP-5": "28/36/100 with 3 equally spaced planets violates the assembly condition ((Z_s+Z_r)/N = 128/3), "
    "so gamma_rs differs per planet and 'gamma_rn = gamma_sn' does not hold.",
    "E-MP-6": "Eqs 3.71/3.72 print psi_n = pi/p, n = 0..3; Table 3.6 uses psi_n = 2 pi (n-1)/N, n = 1..N.",
    "E-DY-5": "Eq 3.14 lacks the shaft term +k_t2 (theta_2 - theta_L); it is included.",
    "E-DY-6": "Eqs 3.19/3.20 shift rows 3-4 of K and C one column left (non-symmetric); symmetric matrices are used.",
    "E-DY-7": "Eq '30.23' (K_d) has -c_m r2 r1 in row 3; the correct entry is -c_m r2^2.",
    "E-DY-8": "Eq 3.44 writes +y2 - y1, opposite to the mesh deflection of eqs 3.13-3.17; one sign is used throughout.",
    "E-DY-9": "Table 3.3 'mass 36 N / 80 N' are weights: m = 3.67 / 8.15 kg.",
    "E-DY-10": "Eqs 3.39/3.40: the contact time is t_mesh = CR T (not CR theta) and the angular pitch is 2 pi/z (not z/m).",
    "E-DY-12": "Eq 3.48 K_theta/d^2 cos(alpha): the crack compliance is d^2 cos^2(alpha)/K_theta.",
    "E-DY-1": "Eq 3.4 writes (R_c + eta) for the planet coordinates; eq 3.100 (-eta sin, +eta cos) is used.",
    "E-DY-2": "Eq 3.11 has I_i (theta_c' + theta_i') theta_i'^2; the kinetic energy is I_p (theta_c' + theta_i')^2.",
    "E-DY-3": "Eqs 3.10/3.102 list 15 DOFs for an '18-DOF' model and eta_2 twice; the DOF vector is made consistent.",
    "E-DY-4": "Eq 3.101 psi = (y - y_s)/(x - x_s) is an angle's tangent; atan2 is used.",
    "E-DY-11": "Eq 3.74 (theta_s - theta_c)/(N (f_s - f_c)) is dimensionally wrong; the sun-fault period is 1/(N (f_s - f_c)).",
    "E-DY-13": "Three damping descriptions (stiffness, mass, constant modal ratio); one model is chosen, stated and configurable.",
    "E-DY-14": "Eq 3.137 a0 = -M^-1 N omits f(0); a0 = M^-1 (f(0) - N).",
    "E-DY-15": "Eqs 3.93/3.94 alpha_m = alpha_f = 1/2 is rho_inf = 1 (no numerical dissipation); rho_inf = 0.8 by default.",
    "E-DY-16": "Eqs 3.83-3.92: Chung & Hulbert's acceleration variable is q'' at t + (alpha_m - alpha_f) h (a "
    "first-order error in an acceleration output); the Arnold & Bruels form gives q''(t) itself.",
    "E-K-1": "Section 3.2.2.7: mesh frequency 600 Hz at a 360 rpm sun; 28/36/100 with a fixed ring gives "
    "131.25 Hz (600 = Z_r f_sun).",
    "E-K-2": "Table 4.2: sun 23.33 Hz and planet 17 Hz are inconsistent with carrier 6 Hz / mesh 438.09 Hz "
    "(17 Hz is a planet speed relative to the carrier at another speed).",
    "E-K-3": "Section 7.2: f_p = 24.18 Hz and f_p/f_c = 4.04 are a sign error; relative to the carrier the "
    "planet turns at 18.19 Hz, and f_p/f_c = Z_r/Z_p = 3.04.",
    "E-K-4": "Table 4.1: Z_s + 2 Z_p = 71 != Z_r = 73, so the rig's gears must be profile shifted.",
    "E-K-5": "Table 4.1 pitch radii 22.85 / 23 / 149 mm are mutually inconsistent; gearfault assumes module 2 mm.",
    "E-SG-1": "Sections 4.2/7.1: a one-revolution carrier TSA keeps only ~9 % of a planet-tooth fault's energy; "
    "the hunting-period TSA (24 revolutions) and McFadden planet separation are given beside it.",
    "E-TS-1": "Eq 6.5: the model PSD is sigma^2[t] T_s / |A(e^{j 2 pi f T_s}, t)|^2 (the square and T_s were missing).",
    "E-TS-2": "Eq 5.19: BIC uses e^2/sigma^2 (not sigma^4), counts every parameter (na pa + ps) and the "
    "samples used N'; the printed form is not scale invariant and is reported only for comparison.",
    "E-TS-3": (
        "Eqs 5.20-5.21: APD divides by sum_t |a_k^in[t]| (absolute value), the variance term has no index k, and the "
        "AR part is averaged over the na lags (the printed sum drops the whole variance basis first; variant: "
        "fstar.apd_ar_deviation = sum)."
    ),
    "E-TS-4": "Eq 7.1 basis (half-period harmonics) is not orthogonal as section 5.1.1 says; it is used as "
    "printed ('thesis' family) and a periodic Fourier family is offered.",
    "E-TS-5": "Section 7.1.1 FS-TAR(32)[7,11] after a (32, 9) BIC minimum: read as 7 AR and 11 variance "
    "functions kept by APD out of 13; the kept indices are recorded. The grid's models are read as "
    "FS-TAR(na)[pa, pa], one subspace order for the AR and the variance (fstar.ps_grid = pa).",
    "E-TS-6": "Eqs 5.7/5.16 sigma_w^2 = E{e^2}: the innovations variance is time dependent, sigma_w^2[t].",
    "E-TS-7": "RSS/SSS '0.1 %' is a ratio of 1e-3; stored as a ratio, the percent form labelled.",
    "E-TS-8": "Sign convention x[t] + sum a_i[t] x[t-i] = w[t]; statsmodels AutoReg parameters are -a.",
}


def errata_attr(*ids: str) -> str:
    """Text for an artefact's ``errata`` attribute: one ``ID: summary`` line per entry.

    Parameters
    ----------
    *ids : str
        Keys of :data:`ERRATA`, in the order the lines should have.

    Returns
    -------
    str
        One line per id, ``"<id>: <summary> (docs/ERRATA.md#<id in lower case>)"``, joined by newlines; empty
        for no ids.

    Raises
    ------
    KeyError
        When an id is not in :data:`ERRATA` (the message lists the unknown ones).
    """
    unknown = [i for i in ids if i not in ERRATA]
    if unknown:
        raise KeyError(f"unknown errata ids {unknown}")
    return "\n".join(f"{i}: {ERRATA[i]} (docs/ERRATA.md#{i.lower()})" for i in ids)
