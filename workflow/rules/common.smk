# Config validation and target-path helpers. No science here.
import json
import sys
from pathlib import Path

from gearfault.core.canonical import canonical_json
from gearfault.core.errors import ConfigError
from gearfault.io.config import check_manifest_headers, load_yaml, validate_config

try:
    # Snakemake has already read the config files; read them again as the CLI does, which refuses anchors and
    # aliases, keys given twice and nesting too deep, naming the file and line
    for _configfile in workflow.configfiles:
        load_yaml(_configfile)
    # A job's own Snakemake process (a cluster job starts two) skips building the models: the process that
    # planned the DAG built them from the same config.
    CFG = validate_config(config, source="workflow config", build_models=workflow.is_main_process)
    if workflow.is_main_process and CFG["measured"]["source"] == "recordings":
        # what the recordings' headers say (channels, one sampling rate for all), before any job runs
        check_manifest_headers(CFG["measured"], source="workflow config")
except ConfigError as exc:
    raise WorkflowError(f"gearfault: {exc}") from None

# Every rule runs the `gearfault` command of the environment that runs Snakemake
# (the project's .venv): put its bin folder first on PATH for the shell jobs.
shell.prefix(f'set -euo pipefail; export PATH="{Path(sys.executable).parent}:$PATH"; ')
FIG_EXT = CFG["figures"]["format"]


def params_file(text):
    """A job's parameters as a file named by their content: ``.snakemake/gearfault/params/<sha256>.json``.

    The rules pass it as ``--params-file``, so a failed job's command (which Snakemake prints) is one short line,
    not kilobytes of JSON; the name changes exactly when the content does, so Snakemake's params trigger still
    reruns a job whose parameters changed. Written once, atomically (by whichever process plans the DAG first)."""
    import hashlib
    import os
    import tempfile

    folder = Path(".snakemake") / "gearfault" / "params"
    path = folder / f"{hashlib.sha256(text.encode()).hexdigest()[:20]}.json"
    if not path.is_file():
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=".json")
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
        os.replace(tmp, path)
    return str(path)


def stage_params(stage, *, gearsets=True):
    """The config a stage depends on, as canonical JSON (Snakemake reruns the stage when it changes)."""
    part = {stage: CFG[stage]}
    if not gearsets:
        part["gearsets"] = {}
    if gearsets:
        part["gearsets"] = {name: CFG["gearsets"][name] for name in CFG[stage]["gearsets"]}
    return canonical_json(part)


def planetary_params():
    """The planetary stage depends on its own section and on the gear set it simulates."""
    name = CFG["planetary"]["gearset"]
    part = {"planetary": CFG["planetary"], "gearsets": {name: CFG["gearsets"][name]}}
    return canonical_json(part)


def measured_params(prefix=""):
    """The measured-data stages depend on their section and on the gear set; under ``results/comparison/<rig>/``
    the same chain runs on the other synthetic rig."""
    name = CFG["measured"]["gearset"]
    measured = CFG["measured"]
    if prefix:
        measured = {**measured, "source": "synthetic", "rig": prefix.split("/")[1]}
    part = {"measured": measured, "gearsets": {name: CFG["gearsets"][name]}}
    return canonical_json(part)


def condition_params(prefix="", condition=None, detection=False):
    """A condition's own jobs depend on the measured section without the other conditions (only its own manifest
    entry), so adding a recording reruns its jobs and the tables over all conditions, nothing else."""
    part = json.loads(measured_params(prefix))
    m = part["measured"]
    m["conditions"] = [condition]
    m["recordings"] = {condition: m["recordings"][condition]} if condition in (m.get("recordings") or {}) else {}
    m["reference_condition"] = None
    m["reference_conditions"] = None
    if detection:
        part["detection"] = CFG["detection"]
    return canonical_json(part)


def calibration_params(prefix=""):
    """The calibration depends on the healthy conditions' entries alone."""
    part = json.loads(measured_params(prefix))
    m = part["measured"]
    healthy = healthy_conditions()
    m["conditions"] = healthy
    m["recordings"] = {c: e for c, e in (m.get("recordings") or {}).items() if c in healthy}
    m["reference_condition"] = None
    m["reference_conditions"] = healthy
    part["detection"] = CFG["detection"]
    return canonical_json(part)


def detection_params(prefix=""):
    """The calibrated detection's tables read the measured section, its gear set and the detection section."""
    part = json.loads(measured_params(prefix))
    part["detection"] = CFG["detection"]
    return canonical_json(part)


def trend_params(prefix=""):
    """The trend reads the detection's parameters and the figure settings."""
    part = json.loads(detection_params(prefix))
    part["figures"] = CFG["figures"]
    return canonical_json(part)


def dated():
    """Whether every assessed recording has a date in the manifest (then the DAG draws the trend)."""
    manifest = CFG["measured"]["recordings"]
    return bool(assessed_conditions()) and all(manifest.get(c, {}).get("date") for c in assessed_conditions())


def compare_rigs():
    """The synthetic rigs the reproduction sets beside the measured chain's data: ``measured.compare_rigs``, or by
    default the other synthetic rig (none for recordings)."""
    m = CFG["measured"]
    if m["compare_rigs"] is not None:
        return [r for r in m["compare_rigs"] if not (m["source"] == "synthetic" and r == m["rig"])]
    if m["source"] != "synthetic":
        return []
    return [r for r in ("dynamic", "analytic") if r != m["rig"]]


def comparison_targets():
    """The FS-TAR chain on each comparison rig, for the reproduction table."""
    conds = CFG["measured"]["conditions"]
    targets = []
    for rig in compare_rigs():
        pre = f"results/comparison/{rig}/"
        for kind in ("order_grid", "model", "psd"):
            targets += expand(f"{pre}fstar/{{condition}}_{kind}.nc", condition=conds)
        if faulty_conditions():
            targets += expand(f"{pre}diagnosis/{{condition}}_distance.nc", condition=faulty_conditions())
            targets += [f"{pre}diagnosis/localization.nc"]
    return targets


def fstar_params(*keys):
    """An FS-TAR stage depends on its own keys of `fstar` and on the gear set (the TSA input carries the rest)."""
    name = CFG["measured"]["gearset"]
    part = {
        "fstar": {k: CFG["fstar"][k] for k in keys},
        "measured": {"gearset": name},
        "gearsets": {name: CFG["gearsets"][name]},
    }
    return canonical_json(part)


# gearfault.stages.plan and gearfault.io.schemas, not the stages: parsing this file (every run, and twice per cluster
# job) then costs numpy and the config schema, not xarray and scipy (~1.5 s less per parse).
from gearfault.io import schemas as _schemas  # noqa: E402
from gearfault.stages import plan as _plan  # noqa: E402

# Each rule also takes its artefact's schema version as a parameter, so that bumping the version when an artefact's
# content changes makes Snakemake rerun that rule (the params rerun trigger), not only new checkouts.
SCHEMA = {
    "kinematics": _schemas.SCHEMA_KINEMATICS,
    "modal_table": _schemas.SCHEMA_MODAL,
    "mesh_phasing": _schemas.SCHEMA_PHASING,
    "spur_stiffness": _schemas.SCHEMA_SPUR_STIFFNESS,
    "spur_case": _schemas.SCHEMA_SPUR_CASE,
    "spur_convergence": _schemas.SCHEMA_SPUR_CONVERGENCE,
    "spur_comparison": _schemas.SCHEMA_SPUR_COMPARISON,
    "planetary_case": _schemas.SCHEMA_PLANETARY_CASE,
    "planetary_sidebands": _schemas.SCHEMA_PLANETARY_SIDEBANDS,
    "planetary_validation": _schemas.SCHEMA_PLANETARY_VALIDATION,
    "rig": _schemas.SCHEMA_RIG,
    "tsa": _schemas.SCHEMA_TSA,
    "spectra": _schemas.SCHEMA_SPECTRA,
    "cwt": _schemas.SCHEMA_CWT,
    "sidebands": _schemas.SCHEMA_SIDEBANDS,
    "fstar_grid": _schemas.SCHEMA_GRID,
    "fstar_model": _schemas.SCHEMA_MODEL,
    "fstar_psd": _schemas.SCHEMA_PSD,
    "distance": _schemas.SCHEMA_DISTANCE,
    "localization": _schemas.SCHEMA_LOCALIZATION,
    "study_reference": _schemas.SCHEMA_STUDY_REFERENCE,
    "study_job": _schemas.SCHEMA_STUDY_JOB,
    "study": _schemas.SCHEMA_STUDY,
    "calibration": _schemas.SCHEMA_CALIBRATION,
    "assessment": _schemas.SCHEMA_ASSESSMENT,
    "detection": _schemas.SCHEMA_DETECTION,
    "trend": _schemas.SCHEMA_TREND,
    "blind_trial": _schemas.SCHEMA_BLIND_TRIAL,
}


SUMMARY_ONLY_STUDY_KEYS = ("n_bootstrap", "moderate_severity", "severe_severity", "detector", "enabled", "compare")


def study_section(prefix=""):
    """The study's section; under ``results/comparison/<rig>/`` the comparison study's, whose keys replace it."""
    section = CFG["detection_study"]
    if not prefix:
        return section
    return {**{k: v for k, v in section.items() if k != "compare"}, **(section["compare"] or {}), "compare": None}


def study_params(jobs=False, prefix=""):
    """The detection study depends on its section, the measured gear set and the carrier speed; the record jobs do
    not depend on the keys only the summary reads (changing the bootstrap reruns the summary, not the records)."""
    name = CFG["measured"]["gearset"]
    section = study_section(prefix)
    if jobs:
        section = {k: v for k, v in section.items() if k not in SUMMARY_ONLY_STUDY_KEYS}
    part = {
        "detection_study": section,
        "measured": {"gearset": name, "carrier_speed_hz": CFG["measured"]["carrier_speed_hz"]},
        "gearsets": {name: CFG["gearsets"][name]},
    }
    return canonical_json(part)


def blind_trial_params():
    """The blind trial depends on its section, the detection study's sampling and averaging, the calibrated
    detection's model, and the measured gear set and speed."""
    name = CFG["measured"]["gearset"]
    study = CFG["detection_study"]
    part = {
        "blind_trial": {k: v for k, v in CFG["blind_trial"].items() if k != "enabled"},
        "detection_study": {
            k: study[k]
            for k in ("fs_hz", "bandpass_low_hz", "bandpass_high_hz", "samples_per_rev", "long_average_revs")
        },
        "detection": {k: CFG["detection"][k] for k in ("na", "detector")},
        "measured": {"gearset": name, "carrier_speed_hz": CFG["measured"]["carrier_speed_hz"]},
        "gearsets": {name: CFG["gearsets"][name]},
    }
    return canonical_json(part)


def recording_params():
    return canonical_json({"recordings": CFG["recordings"]})


def recording_file(wildcards):
    """A manifest recording is an input of its condition's record job, so replacing the file reruns the job and
    everything after it; the synthetic rig has none."""
    m = CFG["measured"]
    if wildcards.prefix or m["source"] != "recordings":
        return []
    return [str(m["recordings"][wildcards.condition]["path"])]


def measured_recording_inputs(wildcards):
    """A condition's artefacts in the order `gearfault record measured` takes them; the distance if it has one."""
    c = wildcards.condition
    files = [f"results/rig/{c}.nc", f"results/tsa/{c}.nc", f"results/cwt/{c}.nc", f"results/fstar/{c}_order_grid.nc",
             f"results/fstar/{c}_model.nc", f"results/fstar/{c}_psd.nc"]
    if c in faulty_conditions():
        files += [f"results/diagnosis/{c}_distance.nc", "results/diagnosis/localization.nc"]
    return files


def study_job_names(prefix=""):
    """The study's jobs for this config (c<cell>-<group>-<piece>); a bad study section fails here, by key."""
    try:
        design, _g, chunk = _plan.design_from_config(json.loads(study_params(prefix=prefix)))
    except ConfigError as exc:
        raise WorkflowError(f"gearfault: {exc}") from None
    return _plan.study_jobs(design, chunk)


def reference_condition():
    ref = CFG["measured"]["reference_condition"]
    return ref if ref is not None else CFG["measured"]["conditions"][0]


def faulty_conditions():
    return [c for c in CFG["measured"]["conditions"] if c != reference_condition()]


def healthy_conditions():
    """The conditions the calibrated detection is calibrated on (measured.reference_conditions)."""
    return CFG["measured"]["reference_conditions"] or [reference_condition()]


def assessed_conditions():
    return [c for c in CFG["measured"]["conditions"] if c not in healthy_conditions()]


def calibrated_detection():
    """Whether the DAG runs the calibrated detection (detection.enabled; auto: for recordings)."""
    on = CFG["detection"]["enabled"]
    return on == "always" or (on == "auto" and CFG["measured"]["source"] == "recordings")


def figure_params():
    return canonical_json(CFG["figures"])


def figure_targets():
    """Every figure of the DAG (the gallery's inputs)."""
    return [t for t in all_targets(gallery=False) if t.startswith("results/figures/") and not t.endswith(".md")]


def gallery_params():
    """Only the config keys the gallery's captions quote (gearfault.figures.gallery)."""
    from gearfault.figures.gallery import ENTRIES

    part = {}
    for e in ENTRIES:
        for keys in e.config_keys:
            v = CFG
            for k in keys:
                v = v.get(k) if isinstance(v, dict) else None
            part[".".join(keys)] = v
    # whose data chapters 4-7 show (the gallery says it once per chapter): the rig, or each recording's path
    m = CFG["measured"]
    part["measured.source"] = m["source"]
    part["measured.rig"] = m["rig"]
    part["measured.recordings"] = {c: {"path": str(e["path"])} for c, e in (m.get("recordings") or {}).items()}
    return canonical_json(part)


def all_targets(gallery=True):
    targets = [
        "results/verification/kinematics.nc",
        "results/verification/modal_table.nc",
        "results/verification/mesh_phasing.nc",
    ]
    targets += expand(
        "results/figures/ch3/modes_N{n}.{ext}", n=CFG["modal_table"]["n_planets"], ext=FIG_EXT
    )
    spur_cases = CFG["spur"]["cases"]
    targets += expand("results/spur/{case}.nc", case=spur_cases)
    targets += [
        "results/spur/mesh_stiffness.nc",
        "results/spur/convergence.nc",
        "results/spur/comparison.nc",
        "results/spur/comparison.md",
        f"results/figures/ch3/spur_mesh_stiffness.{FIG_EXT}",
        f"results/figures/ch3/spur_comparison.{FIG_EXT}",
    ]
    targets += expand("results/figures/ch3/spur_{case}.{ext}", case=spur_cases, ext=FIG_EXT)
    pl = CFG["planetary"]
    targets += expand("results/planetary/{model}_{case}.nc", model=pl["models"], case=pl["cases"])
    targets += ["results/planetary/sidebands.nc", "results/planetary/sidebands.md",
                f"results/figures/ch3/planetary_comparison.{FIG_EXT}"]
    targets += expand("results/figures/ch3/planetary_{model}_{case}.{ext}", model=pl["models"], case=pl["cases"],
                      ext=FIG_EXT)
    if "rotational" in pl["models"]:
        targets += expand("results/figures/ch3/planetary_mesh_stiffness_{case}.{ext}", case=pl["cases"], ext=FIG_EXT)
    if "nonlinear" in pl["models"]:
        targets += ["results/planetary/validation.nc", f"results/figures/ch3/planetary_validation.{FIG_EXT}"]
    conds = CFG["measured"]["conditions"]
    for stage in ("rig", "tsa", "spectra", "cwt"):
        targets += expand(f"results/{stage}/{{condition}}.nc", condition=conds)
    targets += expand("results/figures/ch4/measured_{condition}.{ext}", condition=conds, ext=FIG_EXT)
    targets += expand("results/figures/ch4/recording_{condition}.{ext}", condition=conds, ext=FIG_EXT)
    targets += ["results/spectra/sidebands.nc", "results/spectra/sidebands.md"]
    targets += [f"results/figures/ch4/spectra_comparison.{FIG_EXT}"]
    ref = CFG["measured"]["reference_condition"] or conds[0]
    faulty = [c for c in conds if c != ref]
    if faulty:
        targets += expand("results/diagnosis/{condition}_distance.nc", condition=faulty)
        targets += expand("results/figures/ch7/distance_{condition}.{ext}", condition=faulty, ext=FIG_EXT)
        targets += ["results/diagnosis/localization.nc", "results/diagnosis/localization.md"]
    if calibrated_detection() and assessed_conditions():
        targets += ["results/diagnosis/detection.nc", "results/diagnosis/detection.md"]
        if dated():
            targets += ["results/diagnosis/trend.nc", "results/diagnosis/trend.md", f"results/figures/ch7/trend.{FIG_EXT}"]
    if CFG["detection_study"]["enabled"]:
        targets += study_targets()
    if CFG["recordings"]["enabled"]:
        targets += expand("results/recordings/spur_{case}.rrd", case=spur_cases)
        targets += expand("results/recordings/planetary_{model}_{case}.rrd", model=pl["models"], case=pl["cases"])
        targets += expand("results/recordings/measured_{condition}.rrd", condition=conds)
    for kind in ("order_grid", "model", "psd"):
        targets += expand(f"results/fstar/{{condition}}_{kind}.nc", condition=conds)
        targets += expand(f"results/figures/ch7/fstar_{kind}_{{condition}}.{{ext}}", condition=conds, ext=FIG_EXT)
    targets += comparison_targets()
    if CFG["blind_trial"]["enabled"]:
        targets += BLIND_TRIAL_TARGETS
    if gallery:
        targets += ["results/figures/gallery.md", "results/reproduction.md", "results/reproduction.html"]
    return targets


def compare_study_prefix():
    """``comparison/<rig>/`` of the comparison study, or "" when there is none."""
    compare = CFG["detection_study"]["compare"]
    return f"comparison/{compare.get('rig', CFG['detection_study']['rig'])}/" if compare else ""


BLIND_TRIAL_TARGETS = ["results/diagnosis/blind_trial.nc", "results/diagnosis/blind_trial.md"]


def study_targets():
    """The detection study's (or a sweep's) artefacts and figures: `snakemake ... -- study` builds only these."""
    return ["results/diagnosis/detection_study.nc", "results/diagnosis/detection_study.md"] + expand(
        "results/figures/ch7/detection_study_{what}.{ext}", what=("roc", "auc"), ext=FIG_EXT
    )


def reproduction_inputs():
    """Every artefact the side-by-side table reads (the .nc targets of the DAG)."""
    return [
        t for t in all_targets(gallery=False) if t.endswith(".nc") and "/study/" not in t and t not in BLIND_TRIAL_TARGETS
    ]
