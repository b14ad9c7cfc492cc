"""The ``gearfault`` command: ``gearfault <stage> ...``. Argument parsing only.

Every Snakemake rule calls one sub-command. Errors the user can fix (bad
config, bad input, unreadable files) are printed as one line,
``gearfault <stage>: error: <message>``, with exit status 2; ``--debug`` shows
the traceback instead. An unexpected internal error exits with 3, an interrupt
(Ctrl-C) with 130.

A stage sub-command's ``--params`` (JSON) or ``--params-file`` (YAML or JSON) is
the configuration its stage function receives (``stage_config``, or a figure's
``params``; see :mod:`gearfault.stages`).
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from gearfault import __version__
from gearfault.core.errors import ConfigError, GearfaultError, InputError


def _unique_keys(pairs: list[tuple[str, Any]], what: str = "--params") -> dict[str, Any]:
    """json's object_pairs_hook: a key given twice in one object is an error, as in a YAML config."""
    out: dict[str, Any] = {}
    for k, v in pairs:
        if k in out:
            raise ConfigError(f"{what} gives the key {k!r} twice in one object; JSON would keep the last: delete one")
        out[k] = v
    return out


def _json_arg(text: str, what: str = "--params") -> dict[str, Any]:
    from gearfault.core.validation import MAX_CONFIG_DEPTH

    try:
        value = json.loads(text, object_pairs_hook=lambda pairs: _unique_keys(pairs, what))
    except json.JSONDecodeError as exc:
        raise ConfigError(f"{what} is not valid JSON ({exc.msg} at character {exc.pos})") from None
    except RecursionError:
        raise ConfigError(f"{what} nests deeper than the {MAX_CONFIG_DEPTH} levels a config may have") from None
    if not isinstance(value, dict):
        raise ConfigError(f"{what} must be a JSON object, got {type(value).__name__}")
    level, depth = [value], 0
    while level:
        depth += 1
        if depth > MAX_CONFIG_DEPTH:
            raise ConfigError(f"{what} nests deeper than the {MAX_CONFIG_DEPTH} levels a config may have")
        level = [c for n in level for c in (n.values() if isinstance(n, dict) else n) if isinstance(c, (dict, list))]
    return value


def _params(args: argparse.Namespace) -> dict[str, Any]:
    if args.params_file:
        if str(args.params_file).endswith(".json"):
            # JSON as JSON: YAML 1.1 would read a number such as 4e-06 (no decimal point) as a string
            try:
                text = Path(args.params_file).read_text(encoding="utf-8")
            except (OSError, UnicodeDecodeError) as exc:
                raise ConfigError(f"--params-file {args.params_file}: cannot be read ({exc})") from None
            return _json_arg(text, f"--params-file {args.params_file}")
        from gearfault.io.config import load_yaml  # jsonschema and PyYAML, which a JSON file does not need

        return load_yaml(args.params_file)
    return _json_arg(args.params)


def _cmd_kinematics(args: argparse.Namespace) -> None:
    from gearfault.stages import run_kinematics

    run_kinematics(_params(args), args.out)


def _cmd_modal(args: argparse.Namespace) -> None:
    from gearfault.stages import run_modal_table

    run_modal_table(_params(args), args.out)


def _cmd_phasing(args: argparse.Namespace) -> None:
    from gearfault.stages import run_mesh_phasing

    run_mesh_phasing(_params(args), args.out)


def _cmd_figure_modes(args: argparse.Namespace) -> None:
    from gearfault.stages import run_figure_modes

    run_figure_modes(args.input, args.n_planets, args.out, _params(args))


def _cmd_spur(args: argparse.Namespace) -> None:
    from gearfault import stages

    params = _params(args)
    if args.what == "stiffness":
        stages.run_spur_stiffness(params, args.out)
    elif args.what == "case":
        stages.run_spur_case(params, args.case, args.out)
    elif args.what == "convergence":
        stages.run_spur_convergence(params, args.out)
    else:
        stages.run_spur_comparison(params, args.inputs, args.out, args.markdown)


def _cmd_figure_spur(args: argparse.Namespace) -> None:
    from gearfault.stages import figures

    params = _params(args)
    if args.what == "stiffness":
        figures.run_figure_spur_stiffness(args.inputs[0], args.out, params)
    elif args.what == "case":
        figures.run_figure_spur_case(args.inputs[0], args.out, params)
    else:
        figures.run_figure_spur_comparison(args.inputs, args.out, params)


def _cmd_planetary(args: argparse.Namespace) -> None:
    from gearfault.stages import planetary

    params = _params(args)
    if args.what == "case":
        planetary.run_planetary_case(params, args.model, args.case, args.out)
    elif args.what == "sidebands":
        planetary.run_planetary_sidebands(params, args.inputs, args.out, args.markdown)
    else:
        planetary.run_planetary_validation(params, args.out)


def _cmd_figure_planetary(args: argparse.Namespace) -> None:
    from gearfault.stages import figures

    figures.run_figure_planetary(args.what, args.inputs, args.out, _params(args))


def _cmd_measured(args: argparse.Namespace) -> None:
    from gearfault.stages import measured

    params = _params(args)
    if args.what == "recording":
        measured.run_recording(params, args.condition, args.out)
    elif args.what == "tsa":
        measured.run_tsa(params, args.inputs[0], args.out)
    elif args.what == "spectra":
        measured.run_spectra(params, args.inputs[0], args.inputs[1], args.out)
    elif args.what == "sidebands":
        if not args.markdown:
            raise InputError("gearfault measured sidebands: give --markdown for the table")
        measured.run_sidebands(params, args.inputs, args.out, args.markdown)
    else:
        measured.run_cwt(params, args.inputs[0], args.out)


def _cmd_fstar(args: argparse.Namespace) -> None:
    from gearfault.stages import fstar

    params = _params(args)
    need = {"grid": 1, "model": 2, "psd": 1}[args.what]
    if len(args.inputs) != need:
        raise InputError(f"gearfault fstar {args.what}: give {need} input artefact(s) with --inputs")
    if args.what == "grid":
        fstar.run_order_grid(params, args.inputs[0], args.out)
    elif args.what == "model":
        fstar.run_model(params, args.inputs[0], args.inputs[1], args.out)
    else:
        fstar.run_psd(params, args.inputs[0], args.out)


def _cmd_figure_fstar(args: argparse.Namespace) -> None:
    from gearfault.stages import figures

    figures.run_figure_fstar(args.what, args.inputs, args.out, _params(args))


def _cmd_diagnosis(args: argparse.Namespace) -> None:
    from gearfault.stages import diagnosis

    params = _params(args)
    if args.what == "distance":
        if len(args.inputs) != 5:
            raise InputError("gearfault diagnosis distance: --inputs REFERENCE_MODEL MODEL TSA SIDEBANDS REFERENCE_TSA")
        diagnosis.run_distance(params, *args.inputs, args.out)
    else:
        if not args.markdown:
            raise InputError("gearfault diagnosis localization: give --markdown for the table")
        diagnosis.run_localization(params, args.inputs, args.out, args.markdown)


def _cmd_detection(args: argparse.Namespace) -> None:
    from gearfault.stages import detection

    params = _params(args)
    if args.what == "calibration":
        detection.run_calibration(params, args.inputs, args.out)
    elif args.what == "assessment":
        if len(args.inputs) != 2:
            raise InputError("gearfault detection assessment: --inputs CALIBRATION RECORDING")
        detection.run_assessment(params, args.inputs[0], args.inputs[1], args.out)
    elif args.what == "trend":
        if len(args.inputs) < 2 or not args.markdown or not args.figure:
            raise InputError("gearfault detection trend: --inputs CALIBRATION ASSESSMENT..., --markdown and --figure")
        detection.run_trend(params, args.inputs[0], args.inputs[1:], args.out, args.markdown, args.figure)
    else:
        if len(args.inputs) < 2 or not args.markdown:
            raise InputError("gearfault detection table: --inputs CALIBRATION ASSESSMENT... and --markdown")
        detection.run_detection_table(params, args.inputs[0], args.inputs[1:], args.out, args.markdown)


def _cmd_study(args: argparse.Namespace) -> None:
    from gearfault.stages import study

    params = _params(args)
    if args.what == "reference":
        if not args.job:
            raise InputError("gearfault study reference: give --job c<cell>-reference")
        study.run_study_reference(params, args.job, args.out)
    elif args.what == "job":
        if not args.job or not args.reference:
            raise InputError("gearfault study job: give --job c<cell>-<group>-<piece> and --reference (its cell's)")
        study.run_study_job(params, args.job, args.reference, args.out)
    else:
        if not args.inputs or not args.markdown:
            raise InputError("gearfault study summary: give --inputs (every job artefact) and --markdown")
        study.run_study_summary(params, args.inputs, args.out, args.markdown, compare=args.compare)


def _cmd_blind_trial(args: argparse.Namespace) -> None:
    from gearfault.stages import blind

    blind.run_blind_trial_stage(_params(args), args.out, args.markdown)


def _cmd_figure_gallery(args: argparse.Namespace) -> None:
    from gearfault.stages import figures

    figures.run_figure_gallery(args.inputs, args.out, _params(args))


def _cmd_report_captions(args: argparse.Namespace) -> None:
    from gearfault.stages import figures

    for p in figures.write_report_captions(args.out_dir):
        print(p)


def _cmd_reproduction(args: argparse.Namespace) -> None:
    from gearfault.stages.reproduction import run_reproduction

    run_reproduction(args.inputs, args.out, args.html)


def _cmd_record(args: argparse.Namespace) -> None:
    from gearfault.stages.recordings import run_record

    counts = run_record(_params(args), args.what, args.case, args.inputs, args.out)
    logging.getLogger("gearfault.record").info("%s: %s", args.out, counts)


def _cmd_figure_study(args: argparse.Namespace) -> None:
    from gearfault.stages import figures

    figures.run_figure_study(args.what, args.inputs, args.out, _params(args))


def _cmd_figure_measured(args: argparse.Namespace) -> None:
    from gearfault.stages import figures

    figures.run_figure_measured(args.what, args.inputs, args.out, _params(args))


def _cmd_job_resources(args: argparse.Namespace) -> None:
    from gearfault.stages.resources import job_resources_markdown

    text = job_resources_markdown(args.bench_dir, args.out)
    if args.out is None:
        print(text, end="")


def _cmd_config_reference(args: argparse.Namespace) -> None:
    from gearfault.io.config import config_reference_markdown

    print(config_reference_markdown(), end="")


def _cmd_validate(args: argparse.Namespace) -> None:
    from gearfault.io.config import check_manifest_headers, load_yaml, validate_config

    merged: dict[str, Any] = {}
    for path in args.configfile:
        _deep_update(merged, load_yaml(path))
    source = " + ".join(args.configfile)
    cfg = validate_config(merged, source=source)
    if cfg["measured"]["source"] == "recordings":
        rows = check_manifest_headers(cfg["measured"], source=source)
        for r in rows:
            print(
                f"  {r['condition']}: {r['path']} ({r['format']}, {r['fs_hz']:g} Hz, {r['duration_s']:.4g} s, "
                f"{r['speed_reference']})"
            )
    print(f"{source}: valid")


def _deep_update(base: dict[str, Any], new: dict[str, Any]) -> None:
    for k, v in new.items():
        if isinstance(v, dict) and isinstance(base.get(k), dict):
            _deep_update(base[k], v)
        else:
            base[k] = v


def _stage_parser(sub: Any, name: str, help_text: str, func: Callable[[argparse.Namespace], None]) -> Any:
    p = sub.add_parser(name, help=help_text, description=help_text)
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--params", help="stage parameters as a JSON object (what the Snakemake rule passes)")
    g.add_argument("--params-file", help="stage parameters as a YAML/JSON file (a config file works)")
    p.set_defaults(func=func)
    return p


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``gearfault`` command.

    Returns
    -------
    argparse.ArgumentParser
        The parser: global options ``--version``, ``--debug`` and ``-v``/``--verbose``, and one sub-parser per
        sub-command (a workflow stage, or a helper: ``reproduction``, ``report-captions``, ``config-reference``,
        ``validate-config``), each of which sets ``func`` to the function that runs it.
    """
    parser = argparse.ArgumentParser(
        prog="gearfault",
        description="Planetary-gearbox fault detection: one sub-command per workflow stage.",
    )
    parser.add_argument("--version", action="version", version=f"gearfault {__version__}")
    parser.add_argument("--debug", action="store_true", help="show full tracebacks on errors")
    parser.add_argument("-v", "--verbose", action="store_true", help="log progress to stderr")
    sub = parser.add_subparsers(dest="command", required=True, metavar="<stage>")
    p = _stage_parser(sub, "kinematics", "speeds, mesh and fault frequencies, printed-constant check", _cmd_kinematics)
    p.add_argument("--out", required=True, help="output .nc (results/verification/kinematics.nc)")
    p = _stage_parser(sub, "modal-table", "Lin & Parker (1999) modal table", _cmd_modal)
    p.add_argument("--out", required=True, help="output .nc (results/verification/modal_table.nc)")
    p = _stage_parser(sub, "mesh-phasing", "Parker & Lin (2004) mesh phasing", _cmd_phasing)
    p.add_argument("--out", required=True, help="output .nc (results/verification/mesh_phasing.nc)")
    p = _stage_parser(sub, "figure-modes", "mode-shape gallery from a modal-table artefact", _cmd_figure_modes)
    p.add_argument("--input", required=True, help="modal_table.nc")
    p.add_argument("--n-planets", type=int, required=True, help="which model to draw")
    p.add_argument("--out", required=True, help="output image (.png, .svg or .pdf)")
    p = _stage_parser(
        sub, "spur", "6-DOF spur pair (Parey et al. 2006): stiffness, cases, convergence, comparison", _cmd_spur
    )
    p.add_argument("what", choices=["stiffness", "case", "convergence", "comparison"])
    p.add_argument("--case", choices=["healthy", "pitted", "cracked"], help="for 'case'")
    p.add_argument("--inputs", nargs="*", default=[], help="case artefacts, for 'comparison'")
    p.add_argument("--markdown", help="markdown table, for 'comparison'")
    p.add_argument("--out", required=True, help="output .nc")
    p = _stage_parser(sub, "figure-spur", "spur-pair figures from artefacts", _cmd_figure_spur)
    p.add_argument("what", choices=["stiffness", "case", "comparison"])
    p.add_argument("--inputs", nargs="+", required=True)
    p.add_argument("--out", required=True)
    p = _stage_parser(
        sub, "planetary", "planetary fault simulations: one case, the sideband table, validation", _cmd_planetary
    )
    p.add_argument("what", choices=["case", "sidebands", "validation"])
    p.add_argument("--model", choices=["rotational", "nonlinear"], help="for 'case'")
    p.add_argument("--case", choices=["healthy", "sun_crack", "planet_crack"], help="for 'case'")
    p.add_argument("--inputs", nargs="*", default=[], help="case artefacts, for 'sidebands'")
    p.add_argument("--markdown", help="markdown table, for 'sidebands'")
    p.add_argument("--out", required=True)
    p = _stage_parser(sub, "figure-planetary", "planetary figures from artefacts", _cmd_figure_planetary)
    p.add_argument("what", choices=["stiffness", "case", "comparison", "validation"])
    p.add_argument("--inputs", nargs="+", required=True)
    p.add_argument("--out", required=True)
    p = _stage_parser(
        sub, "measured", "measured-data path: recording, TSA, spectra, CWT of one condition", _cmd_measured
    )
    p.add_argument("what", choices=["recording", "tsa", "spectra", "cwt", "sidebands"])
    p.add_argument("--condition", help="for 'recording'")
    p.add_argument(
        "--inputs",
        nargs="*",
        default=[],
        help="the previous artefact (spectra: recording and TSA; sidebands: the spectra of every condition)",
    )
    p.add_argument("--markdown", help="markdown table, for 'sidebands'")
    p.add_argument("--out", required=True)
    p = _stage_parser(sub, "figure-measured", "measured-data figures", _cmd_figure_measured)
    p.add_argument("what", choices=["recording", "condition", "comparison"])
    p.add_argument("--inputs", nargs="+", required=True)
    p.add_argument("--out", required=True)
    p = _stage_parser(sub, "fstar", "FS-TAR of one condition: BIC grid, APD-refined model, model PSD", _cmd_fstar)
    p.add_argument("what", choices=["grid", "model", "psd"])
    p.add_argument("--inputs", nargs="+", required=True, help="grid: TSA; model: TSA and grid; psd: model")
    p.add_argument("--out", required=True)
    p = _stage_parser(sub, "figure-fstar", "FS-TAR figures (Figs 6.3-6.4, 7.1, 7.2, 7.3)", _cmd_figure_fstar)
    p.add_argument("what", choices=["grid", "model", "psd", "distance"])
    p.add_argument("--inputs", nargs="+", required=True)
    p.add_argument("--out", required=True)
    p = _stage_parser(sub, "diagnosis", "AR(inf) distance and fault localisation", _cmd_diagnosis)
    p.add_argument("what", choices=["distance", "localization"])
    p.add_argument("--inputs", nargs="+", required=True)
    p.add_argument("--markdown", help="markdown table, for 'localization'")
    p.add_argument("--out", required=True)
    p = _stage_parser(
        sub,
        "detection",
        "detection calibrated on the healthy recordings: calibration, assessment, table",
        _cmd_detection,
    )
    p.add_argument("what", choices=["calibration", "assessment", "table", "trend"])
    p.add_argument(
        "--inputs", nargs="+", required=True, help="calibration: healthy recordings; assessment: CALIBRATION RECORDING"
    )
    p.add_argument("--markdown", help="for 'table' and 'trend': the markdown table")
    p.add_argument("--figure", help="for 'trend': the figure")
    p.add_argument("--out", required=True)
    p = _stage_parser(sub, "study", "detection study: a cell's reference, a job of records, or the summary", _cmd_study)
    p.add_argument("what", choices=["reference", "job", "summary"])
    p.add_argument("--job", help="c<cell>-reference for 'reference', c<cell>-<group>-<piece> for 'job' (c0-healthy-0)")
    p.add_argument("--reference", help="for 'job': the cell's reference artefact (c<cell>-reference.nc)")
    p.add_argument("--inputs", nargs="*", default=[], help="for 'summary': every job artefact")
    p.add_argument("--markdown", help="for 'summary': the summary table")
    p.add_argument("--compare", help="for 'summary': another rig's study artefact, set beside this one in the table")
    p.add_argument("--out", required=True)
    p = _stage_parser(
        sub,
        "blind-trial",
        "blind trial of the calibrated detection on the synthetic rigs (unknown sensor angle, start and speed)",
        _cmd_blind_trial,
    )
    p.add_argument("--out", required=True, help="the artefact (results/diagnosis/blind_trial.nc)")
    p.add_argument("--markdown", required=True, help="its tables (results/diagnosis/blind_trial.md)")
    p = _stage_parser(sub, "figure-study", "detection-study figures (ROC, AUC against severity)", _cmd_figure_study)
    p.add_argument("what", choices=["roc", "auc"])
    p.add_argument("--inputs", nargs="+", required=True)
    p.add_argument("--out", required=True)
    p = _stage_parser(sub, "record", "a Rerun recording (.rrd) of one case from its artefacts", _cmd_record)
    p.add_argument("what", choices=["spur", "planetary", "measured"])
    p.add_argument("--case", required=True, help="the recording's name, e.g. spur_pitted")
    p.add_argument(
        "--inputs", nargs="+", required=True, help="measured: RIG TSA CWT ORDER_GRID MODEL PSD [DISTANCE LOCALIZATION]"
    )
    p.add_argument("--out", required=True)
    p = _stage_parser(sub, "figure-gallery", "results/figures/gallery.md from the figures", _cmd_figure_gallery)
    p.add_argument("--inputs", nargs="+", required=True)
    p.add_argument("--out", required=True)
    p = sub.add_parser("reproduction", help="results/reproduction.{md,html}: thesis, reference and gearfault values")
    p.set_defaults(func=_cmd_reproduction)
    p.add_argument("--inputs", nargs="+", required=True, help="the artefacts, in any order")
    p.add_argument("--out", required=True, help="markdown table")
    p.add_argument("--html", required=True, help="its HTML rendering")
    p = sub.add_parser("report-captions", help="write the Snakemake report's captions (workflow/report/*.rst)")
    p.add_argument("--out-dir", default="workflow/report")
    p.set_defaults(func=_cmd_report_captions)
    p = sub.add_parser(
        "job-resources", help="time and peak memory per rule, from the run's Snakemake benchmark files (markdown)"
    )
    p.add_argument("bench_dir", nargs="?", default="results/benchmarks")
    p.add_argument("--out", help="write the markdown here instead of printing it")
    p.set_defaults(func=_cmd_job_resources)
    p = sub.add_parser("config-reference", help="print the config reference (markdown) generated from the schema")
    p.set_defaults(func=_cmd_config_reference)
    p = sub.add_parser("validate-config", help="check config files (merged left to right) against the schema")
    p.add_argument("configfile", nargs="+")
    p.set_defaults(func=_cmd_validate)
    return parser


log = logging.getLogger("gearfault.cli")


def _log_threads() -> None:
    """One log line with the BLAS/OpenMP thread pools this process ran with (Snakemake sets OMP_NUM_THREADS and
    friends to the rule's ``threads``; the workflow test reads this line from every job's log)."""
    from threadpoolctl import threadpool_info

    pools = sorted({(p.get("user_api", "?"), int(p.get("num_threads", 0))) for p in threadpool_info()})
    log.info("threads: %s", ", ".join(f"{api}={n}" for api, n in pools) or "no native thread pools")


def _one_line_warning(
    message: Warning | str, category: type[Warning], filename: str, lineno: int, file: Any = None, line: Any = None
) -> None:
    """Show a Python warning (a ClippingWarning, numpy's RuntimeWarning) as one log line, not two with source code."""
    logging.getLogger("gearfault.warnings").warning("%s: %s", category.__name__, " ".join(str(message).split()))


def _refuse_out_over_an_input(args: argparse.Namespace) -> None:
    """An output that is one of the inputs would replace the artefact the stage reads with what it writes."""
    outs = [getattr(args, k, None) for k in ("out", "markdown")]
    ins = [Path(p) for p in (getattr(args, "inputs", None) or [])]
    for out in (Path(o) for o in outs if o):
        for inp in ins:
            if inp.exists() and out.exists() and os.path.samefile(out, inp):
                raise InputError(
                    f"{out}: --out is also one of the --inputs; the stage would overwrite what it reads: give "
                    f"another output path"
                )


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line and return its exit status.

    Logging goes to stderr (INFO with ``--verbose``, else WARNING); Python warnings become one log line each.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments after the program name; None reads ``sys.argv[1:]``.

    Returns
    -------
    int
        0 on success; 2 for an error the user can fix (a :class:`~gearfault.core.errors.GearfaultError`, printed
        as one line ``gearfault <stage>: error: <message>``); 3 for an unexpected internal error; 130 when
        interrupted. With ``--debug`` the two errors propagate with their traceback instead. Argument errors exit
        through argparse (``SystemExit`` with status 2).
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.INFO if args.verbose else logging.WARNING,
        format="%(levelname)s %(name)s: %(message)s",
        stream=sys.stderr,
    )
    try:
        _refuse_out_over_an_input(args)
        with warnings.catch_warnings():
            warnings.showwarning = _one_line_warning
            args.func(args)
            _log_threads()
    except GearfaultError as exc:
        if args.debug:
            raise
        msg = " ".join(str(exc).split())
        print(f"gearfault {args.command}: error: {msg}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"gearfault {args.command}: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:
        if args.debug:
            raise
        print(
            f"gearfault {args.command}: internal error: {type(exc).__name__}: {' '.join(str(exc).split())[:300]} "
            "(this is a bug; rerun with --debug for the traceback and report it)",
            file=sys.stderr,
        )
        return 3
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
