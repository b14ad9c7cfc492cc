"""One function per workflow step: read inputs, compute, write one artefact.

The CLI (and so every Snakemake rule) calls these; a notebook user can too.
"""

from __future__ import annotations

from gearfault.core.lazy import lazy_exports

# Lazy (PEP 562): a workflow job imports the one stage module it runs, not every stage and matplotlib with it
# (that cost 2.7 s per job).
_EXPORTS = {
    "run_figure_modes": "gearfault.stages.figures",
    "run_kinematics": "gearfault.stages.verification",
    "run_mesh_phasing": "gearfault.stages.verification",
    "run_modal_table": "gearfault.stages.verification",
    "run_spur_case": "gearfault.stages.spur",
    "run_spur_comparison": "gearfault.stages.spur",
    "run_spur_convergence": "gearfault.stages.spur",
    "run_spur_stiffness": "gearfault.stages.spur",
}
__all__, __getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
