"""One function per workflow step: read inputs, compute, write one artefact.

The CLI (and so every Snakemake rule) calls these; a notebook user can too.
"""

from gearfault.stages.figures import run_figure_modes
from gearfault.stages.verification import run_kinematics, run_mesh_phasing, run_modal_table

__all__ = ["run_figure_modes", "run_kinematics", "run_mesh_phasing", "run_modal_table"]
