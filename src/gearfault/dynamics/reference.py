"""Published natural frequencies of the Lin & Parker (1999) example system (Hz).

Source: Lin, J. & Parker, R. G. (1999), "Analytical characterization of the
unique properties of planetary gear free vibration", J. Vib. Acoust. 121,
316-321, Table 2 (N = 3, 4, 5), at zero carrier speed. The N = 3 column is
reprinted as the "Reference [50]" column of thesis Table 3.2; the thesis's own
"Computed" column is kept for comparison (docs/ERRATA.md E-LP-2).
"""

from __future__ import annotations

#: {n_planets: {mode type: frequencies in Hz}}; each frequency listed once (multiplicity by type).
LIN_PARKER_1999_TABLE_2: dict[int, dict[str, tuple[float, ...]]] = {
    3: {
        "rotational": (0.0, 1475.7, 1930.3, 2658.3, 7462.8, 11775.3),
        "translational": (743.2, 1102.4, 1896.0, 2276.4, 6986.3, 9647.9),
        "planet": (),
    },
    4: {
        "rotational": (0.0, 1536.6, 1970.6, 2625.7, 7773.6, 13071.1),
        "translational": (727.0, 1091.0, 1892.8, 2342.5, 7189.9, 10437.6),
        "planet": (1808.2, 5963.8, 6981.7),
    },
    5: {
        "rotational": (0.0, 1567.4, 2006.1, 2614.8, 8065.4, 14253.1),
        "translational": (710.0, 1072.0, 1888.1, 2425.3, 7382.4, 11172.3),
        "planet": (1808.2, 5963.8, 6981.7),
    },
}

#: Thesis Table 3.2, "Computed" column (N = 3): not reproducible (E-LP-2).
THESIS_TABLE_3_2_COMPUTED: dict[str, tuple[float, ...]] = {
    "rotational": (0.0, 1476.3, 1930.4, 2663.6, 7463.6, 11775.3),
    "translational": (743.17, 1102.4, 1896.0, 2276.4, 6986.3, 9647.9),
}
