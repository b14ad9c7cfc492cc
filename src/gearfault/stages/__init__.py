"""One function per workflow step: read inputs, compute, write one artefact.

The CLI (and so every Snakemake rule) calls these; a notebook user can too.
"""

from gearfault.stages.figures import run_figure_modes
from gearfault.stages.spur import run_spur_case, run_spur_comparison, run_spur_convergence, run_spur_stiffness
from gearfault.stages.verification import run_kinematics, run_mesh_phasing, run_modal_table

__all__ = [
    "run_figure_modes",
    "run_kinematics",
    "run_mesh_phasing",
    "run_modal_table",
    "run_spur_case",
    "run_spur_comparison",
    "run_spur_convergence",
    "run_spur_stiffness",
]
