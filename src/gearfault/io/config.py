"""Configuration: YAML in, validated plain dicts out.

The schema is ``workflow/schemas/config.schema.yaml`` (shipped in the package
as ``gearfault/io/config.schema.yaml``). :func:`validate_config` checks a config
against it, fills the schema's defaults, and turns every violation into a
one-line :class:`~gearfault.core.errors.ConfigError` that names the key, the
value and what would be valid. The recordings of a manifest are resolved and
checked against the config's data folders (:func:`check_recording_paths`).
Building the models a validated config describes is :mod:`gearfault.io.models`'s.
"""

from __future__ import annotations

import copy
import difflib
import json
import logging
import math
import os
import re
from collections.abc import Mapping
from functools import cache
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from gearfault.core.errors import ConfigError, GearfaultError
from gearfault.core.validation import MAX_CONFIG_DEPTH
from gearfault.io.models import (
    gearset_from_config,
    lin_parker_from_config,
    planetary_model_from_config,
    spur_model_from_config,
    spur_pair_from_config,
)

SCHEMA_PATH = Path(__file__).with_name("config.schema.yaml")
log = logging.getLogger(__name__)


def _is_integer(checker: Any, instance: Any) -> bool:
    """JSON Schema counts 2048.0 as an integer; a config's integer keys take ints only (a float would reach the
    stage as a float and fail there, far from its key)."""
    return isinstance(instance, int) and not isinstance(instance, bool)


_Validator = jsonschema.validators.extend(
    jsonschema.Draft202012Validator,
    type_checker=jsonschema.Draft202012Validator.TYPE_CHECKER.redefine("integer", _is_integer),
)


@cache
def config_schema() -> dict[str, Any]:
    """The config JSON schema as a dict (read from :data:`SCHEMA_PATH` once a process).

    Returns
    -------
    dict
        The parsed schema (JSON Schema draft 2020-12, with the project's ``unit`` keyword).
    """
    # libyaml's safe loader where PyYAML was built with it (0.17 s against 0.65 s for this file, in every job):
    # yaml.safe_load's own steps, with the C class of the same safe loader
    safe_loader = yaml.CSafeLoader if yaml.__with_libyaml__ else yaml.SafeLoader
    with open(SCHEMA_PATH, encoding="utf-8") as fh:
        loader = safe_loader(fh)
        try:
            return loader.get_single_data()
        finally:
            loader.dispose()


def load_yaml(path: str | Path) -> dict[str, Any]:
    """Read a YAML mapping with ``yaml.safe_load``; errors name the file.

    Besides YAML syntax, refuses what PyYAML accepts silently or reports as a Python error: a file that is
    not UTF-8 text, a folder, a key given twice in one mapping (YAML keeps only the last one), anchors and
    aliases (``&name`` / ``*name``: a config is plain keys and values, and aliases let a few lines expand to
    gigabytes or recurse forever), and nesting deeper than :data:`MAX_CONFIG_DEPTH` levels. These are checked
    on the parser's events, before anything is built.

    Parameters
    ----------
    path : str or pathlib.Path
        The YAML file.

    Returns
    -------
    dict
        The top-level mapping; ``{}`` for an empty document.

    Raises
    ------
    ConfigError
        Naming the file (and the line where known): missing, a folder, unreadable, not UTF-8, not valid YAML,
        a duplicated key, an anchor or alias, nesting too deep, or a top level that is not a mapping.
    """
    path = Path(path)
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise ConfigError(f"{path}: config file not found") from None
    except IsADirectoryError:
        raise ConfigError(f"{path}: is a folder, not a config file; give the path of a .yaml file") from None
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read the config file ({exc.strerror or exc})") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise ConfigError(
            f"{path}: line {line}: not UTF-8 text (byte 0x{raw[exc.start]:02x}); save the file as UTF-8"
        ) from None
    try:
        _refuse_aliases_and_depth(text, path)
        _refuse_duplicate_keys(text, path)
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise ConfigError(f"{path}:{where} not valid YAML ({getattr(exc, 'problem', None) or exc})") from None
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: the top level must be a mapping of keys, got {type(data).__name__}")
    return data


def _refuse_aliases_and_depth(text: str, path: Path) -> None:
    """A :class:`ConfigError` at the first anchor, alias or too-deep collection, from the parser's events."""
    loader = yaml.SafeLoader(text)
    try:
        _walk_events(loader, path)
    finally:
        loader.dispose()


def _walk_events(loader: yaml.SafeLoader, path: Path) -> None:
    """Raise at the first anchor, alias or collection nested deeper than :data:`MAX_CONFIG_DEPTH`."""
    depth = 0
    while loader.check_event():
        event = loader.get_event()
        line = event.start_mark.line + 1
        anchor = getattr(event, "anchor", None)
        if isinstance(event, yaml.AliasEvent) or anchor is not None:
            sign = "*" if isinstance(event, yaml.AliasEvent) else "&"
            raise ConfigError(
                f"{path}: line {line}: YAML {'alias' if sign == '*' else 'anchor'} {sign}{anchor}: configs take no "
                f"anchors or aliases (they can expand without bound); write the value out, or put shared values in "
                f"a second file given with another --configfile"
            )
        if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
            depth += 1
            if depth > MAX_CONFIG_DEPTH:
                raise ConfigError(
                    f"{path}: line {line}: nested {depth} levels deep, more than the {MAX_CONFIG_DEPTH} a config "
                    f"may have (the default config nests 4 levels); check the indentation or brackets"
                )
        elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
            depth -= 1


def _refuse_duplicate_keys(text: str, path: Path) -> None:
    """A :class:`ConfigError` if a mapping of the YAML document repeats a key or has a key that is not text
    (composing only, no objects built)."""
    loader = yaml.SafeLoader(text)
    try:
        root = loader.get_single_node()
    finally:
        loader.dispose()
    stack: list[tuple[Any, str]] = [(root, "")]
    while stack:
        node, where = stack.pop()
        if isinstance(node, yaml.MappingNode):
            seen: dict[str, int] = {}
            for k, v in node.value:
                key = str(k.value) if isinstance(k, yaml.ScalarNode) else None
                if key is not None and k.tag != "tag:yaml.org,2002:str":
                    kind = k.tag.rsplit(":", 1)[-1]
                    full = f"{where}.{key}" if where else key
                    raise ConfigError(
                        f"{path}: line {k.start_mark.line + 1}: config key {full!r} is read as a YAML {kind}, not "
                        f"text (YAML reads 1, 2.5, yes, on and null as values): quote it, as '{key}'"
                    )
                if key is not None and key != "<<":
                    full = f"{where}.{key}" if where else key
                    if key in seen:
                        raise ConfigError(
                            f"{path}: line {k.start_mark.line + 1}: config key {full!r} is given twice (first on "
                            f"line {seen[key]}); YAML would keep only the last value: delete one"
                        )
                    seen[key] = k.start_mark.line + 1
                    stack.append((v, full))
        elif isinstance(node, yaml.SequenceNode):
            stack.extend((v, f"{where}.{i}" if where else str(i)) for i, v in enumerate(node.value))


def _key(path: Any) -> str:
    parts = [str(p) for p in path]
    return ".".join(parts) if parts else "<top level>"


def _resolve(schema: dict[str, Any], root: dict[str, Any]) -> dict[str, Any]:
    while "$ref" in schema:
        ref = schema["$ref"]
        node: Any = root
        for part in ref.lstrip("#/").split("/"):
            node = node[part]
        schema = node
    return schema


def _describe(value: Any) -> str:
    return f"{value!r} ({type(value).__name__})"


def _format_error(err: jsonschema.ValidationError) -> str:
    key = _key(err.absolute_path)
    v, s = err.validator, err.schema
    inst = err.instance
    if v == "additionalProperties":
        allowed = sorted(s.get("properties", {}))
        extra = sorted(set(inst) - set(allowed)) if isinstance(inst, dict) else []
        lines = []
        for name in extra:
            full = f"{key}.{name}" if err.absolute_path else name
            near = difflib.get_close_matches(name, allowed, n=1)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            lines.append(f"unknown config key {full!r}{hint} Valid keys here: {', '.join(allowed)}")
        return "; ".join(lines)
    if v == "type":
        expected = s["type"] if isinstance(s["type"], str) else " or ".join(s["type"])
        msg = f"config key {key!r} = {_describe(inst)}: must be of type {expected}"
        if isinstance(inst, float) and "integer" in expected and inst.is_integer():
            msg += f"; write {int(inst)}, without the decimal point"
        if isinstance(inst, str):
            try:
                float(inst)
                msg += (
                    " (a number was given as a string; note that nested values given with "
                    "snakemake --config arrive as strings: use --configfile for them)"
                )
            except ValueError:
                pass
        return msg
    if v == "enum":
        return f"config key {key!r} = {inst!r}: must be one of {', '.join(map(repr, s['enum']))}"
    bounds = {
        "minimum": ">=",
        "maximum": "<=",
        "exclusiveMinimum": ">",
        "exclusiveMaximum": "<",
    }
    if v in bounds:
        unit = s.get("unit", "")
        unit = "" if unit in ("", "1", "-") else f" {unit}"
        rng = []
        for b, op in bounds.items():
            if b in s:
                rng.append(f"{op} {s[b]}")
        return f"config key {key!r} = {inst!r}{unit}: must be {' and '.join(rng)}{unit}"
    if v == "required":
        return f"config key {key!r}: {err.message}"
    if v in ("minProperties", "maxProperties") and "operating_points" in key:
        return f"config key {key!r} = {inst!r}: give exactly one of sun_speed_hz, carrier_speed_hz, ring_speed_hz"
    if v == "minItems" and s["minItems"] > 1:
        return f"config key {key!r} = {inst!r}: must have at least {s['minItems']} items"
    if v == "maxItems":
        return f"config key {key!r} = {inst!r}: must have at most {s['maxItems']} items"
    if v in ("minItems", "minProperties"):
        return f"config key {key!r} = {inst!r}: must not be empty"
    return f"config key {key!r}: {err.message}"


def _fill_defaults(instance: Any, schema: dict[str, Any], root: dict[str, Any]) -> None:
    schema = _resolve(schema, root)
    if not isinstance(instance, dict):
        return
    for name, sub in schema.get("properties", {}).items():
        sub_r = _resolve(sub, root)
        if name not in instance and "default" in sub_r:
            instance[name] = copy.deepcopy(sub_r["default"])
        if name in instance:
            _fill_defaults(instance[name], sub_r, root)
    extra = schema.get("additionalProperties")
    if isinstance(extra, dict):
        for name, value in instance.items():
            if name not in schema.get("properties", {}):
                _fill_defaults(value, extra, root)


def validate_config(config: Mapping[str, Any], *, source: str = "config", build_models: bool = True) -> dict[str, Any]:
    """Validate ``config`` against the schema and return a copy with defaults filled in.

    Also builds every gear set and model once, so that geometric errors
    (concentricity, assembly, base pitches) surface here with their key.

    Parameters
    ----------
    config : mapping
        The configuration (as loaded from YAML or given by Snakemake).
    source : str
        Where it came from, for messages (a file name).
    build_models : bool
        Build the gear sets and models too (default). The workflow passes False in the Snakemake processes that
        run one job (a cluster job parses the Snakefile twice): the process that planned the DAG has already
        built them from the same config, and building imports the dynamics (numba, scipy.linalg), about 0.6 s a
        parse.

    Returns
    -------
    dict
        A deep copy of ``config`` with the schema's defaults filled in (and ``measured.reference_condition``
        set to the first condition when it is null).

    Raises
    ------
    ConfigError
        For the first problem found, naming the key: a NaN or infinite number, a schema violation, a gear set or
        model its parameters cannot build, a gear set name that is not under ``gearsets``, and the measured
        section's conditions, recordings and reference condition.
    """
    schema = config_schema()
    cfg = copy.deepcopy(dict(config))
    _refuse_non_finite(cfg, source)
    validator = _Validator(schema)
    errors = sorted(validator.iter_errors(cfg), key=lambda e: (list(map(str, e.absolute_path)), e.validator))
    if errors:
        raise ConfigError(f"{source}: {_format_error(errors[0])}")
    _fill_defaults(cfg, schema, schema)
    given = set(config)
    _check_cross_references(cfg, given, source)
    if build_models:
        _build_models(cfg, given, source)
    if "measured" in given:
        _check_measured(cfg["measured"], source)
    return cfg


def _check_cross_references(cfg: dict[str, Any], given: set[str], source: str) -> None:
    """Keys that must agree with other keys: gear set names, operating points, the spur pair's time span."""
    for stage in ("kinematics", "mesh_phasing"):
        if stage not in given:
            continue
        for name in cfg[stage]["gearsets"]:
            if name not in cfg["gearsets"]:
                raise ConfigError(
                    f"{source}: config key '{stage}.gearsets' names {name!r}, which is not under 'gearsets' "
                    f"(defined: {', '.join(sorted(cfg['gearsets']))})"
                )
    kin = cfg["kinematics"] if "kinematics" in given else {}
    for name in kin.get("gearsets", []):
        if name not in kin.get("operating_points", {}):
            raise ConfigError(f"{source}: config key 'kinematics.operating_points' has no speed for gear set {name!r}")
    if "spur" in given and cfg["spur"]["discard_s"] >= cfg["spur"]["duration_s"]:
        raise ConfigError(
            f"{source}: config key 'spur.discard_s' = {cfg['spur']['discard_s']}: must be shorter than "
            f"spur.duration_s = {cfg['spur']['duration_s']}"
        )


def _build_models(cfg: dict[str, Any], given: set[str], source: str) -> None:
    """Build every gear set and every model the given sections describe; a ConfigError names the key."""
    for name, spec in cfg["gearsets"].items():
        gearset_from_config(name, spec, source=source)
    if "spur" in given:
        for case in cfg["spur"]["cases"]:
            spur_model_from_config(cfg["spur"], case, source=source)
        for x in cfg["spur"]["stiffness_profile_shifts"]:
            spur_pair_from_config(cfg["spur"]["pair"], profile_shift=x, source=source)
    if "planetary" in given:
        for kind in cfg["planetary"]["models"]:
            for case in cfg["planetary"]["cases"]:
                planetary_model_from_config(cfg, kind, case, source=source)
    if "modal_table" in given:
        for n in cfg["modal_table"]["n_planets"]:
            lin_parker_from_config(cfg["modal_table"]["model"], n_planets=n, source=source)


def _check_measured(m: dict[str, Any], source: str) -> None:
    """The measured section's conditions, recordings and reference condition (filled in when null)."""
    names = m["conditions"]
    reserved = {"sidebands"}  # file names of the cross-condition artefacts beside results/spectra/{condition}.nc
    for c in names:
        if c in reserved or not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9_-]*", c):
            raise ConfigError(
                f"{source}: config key 'measured.conditions' has {c!r}: a condition must be letters, digits, '_' "
                f"or '-' and not one of {sorted(reserved)}"
            )
    if len(set(names)) != len(names):
        raise ConfigError(f"{source}: config key 'measured.conditions' = {names}: lists a condition twice")
    if m["source"] == "recordings":
        for c in names:
            if c not in m["recordings"]:
                raise ConfigError(
                    f"{source}: config key 'measured.recordings' has no entry for condition {c!r} (listed in "
                    f"measured.conditions); add one with its path and channel, or drop the condition"
                )
        check_recording_paths(m, source=source)
    if m["reference_condition"] is None:
        m["reference_condition"] = names[0]
    if m["reference_condition"] not in names:
        raise ConfigError(
            f"{source}: config key 'measured.reference_condition' = {m['reference_condition']!r}: must be one "
            f"of measured.conditions {names}"
        )


def _refuse_non_finite(node: Any, source: str, path: tuple[str, ...] = ()) -> None:
    """NaN and infinity pass every range check of the schema (NaN compares false): refuse them by key."""
    if isinstance(node, float) and not math.isfinite(node):
        raise ConfigError(f"{source}: config key {_key(path)!r} = {node!r}: must be a finite number")
    if isinstance(node, dict):
        for k, v in node.items():
            _refuse_non_finite(v, source, (*path, str(k)))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            _refuse_non_finite(v, source, (*path, str(i)))


def _refuse_symlink_loop(path: Path) -> None:
    """Raise OSError (ELOOP) when ``path`` runs into a symbolic-link loop; a missing file is not an error here."""
    import errno

    try:
        os.stat(path)
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise
        return


def check_recording_paths(
    measured: Mapping[str, Any], *, source: str = "config", cwd: str | os.PathLike[str] | None = None
) -> dict[str, Path]:
    """Resolve every recording of the manifest ``measured.recordings`` and check it lies in a data folder.

    Each ``path`` is resolved as the readers will open it (relative to the working directory ``cwd``), with
    symlinks and ``..`` followed (:meth:`pathlib.Path.resolve`), and logged at INFO. A recording that resolves
    outside every folder of ``measured.data_folders`` (default: the working directory, the folder relative
    paths start from) is logged as a WARNING that names the entry, the resolved file and the folders, so a
    manifest cannot silently read data from elsewhere. Nothing is refused: add the folder to
    ``measured.data_folders`` to silence the warning.

    Parameters
    ----------
    measured : mapping
        The ``measured`` section (with ``recordings`` and optionally ``data_folders``).
    source : str
        Where the config came from, for messages.
    cwd : path-like, optional
        The folder relative paths are resolved from; the current working directory by default.

    Returns
    -------
    dict
        Condition -> resolved path.
    """
    base = Path.cwd() if cwd is None else Path(cwd)
    given = measured.get("data_folders")
    folders = [(base / str(f)).resolve() for f in (given if given is not None else ["."])]
    shown = ", ".join(str(f) for f in folders)
    log.info("%s: data folders of the manifest: %s", source, shown)
    out: dict[str, Path] = {}
    for name, entry in measured.get("recordings", {}).items():
        raw = str(entry["path"])
        try:
            resolved = (base / raw).resolve()
            _refuse_symlink_loop(base / raw)  # Python 3.13's resolve() returns a looping path instead of raising
        except (OSError, RuntimeError) as exc:  # RuntimeError: a symlink loop (Python < 3.13)
            raise ConfigError(
                f"{source}: config key 'measured.recordings.{name}.path' = {raw!r}: cannot be resolved ({exc}); "
                f"a symbolic link on the path points back at itself, or the path is not readable"
            ) from None
        out[name] = resolved
        exists = "" if resolved.is_file() else " (no such file yet)"
        log.info("%s: measured.recordings.%s.path = %r -> %s%s", source, name, raw, resolved, exists)
        if not any(resolved.is_relative_to(f) for f in folders):
            log.warning(
                "%s: measured.recordings.%s.path = %r resolves to %s, outside the data folders (%s)%s; if it "
                "is meant, add its folder to measured.data_folders in the config to silence this warning",
                source,
                name,
                raw,
                resolved,
                shown,
                "" if given is not None else " [default: the working directory]",
            )
    return out


def config_reference_markdown() -> str:
    """The config reference (docs/config-reference.md), generated from the schema.

    Returns
    -------
    str
        A markdown document: one table row per key path with its type, unit, default (or "required"),
        description and range.
    """
    schema = config_schema()
    lines = [
        "# Configuration reference",
        "",
        "Generated from `workflow/schemas/config.schema.yaml` by `gearfault config-reference`; do not edit by hand.",
        "Keys are given as paths; `<name>` stands for a name you choose (a gear set).",
        "",
        "| key | type | unit | default | description |",
        "|---|---|---|---|---|",
    ]

    def fmt_default(node: dict[str, Any]) -> str:
        if "default" not in node:
            return "required" if node.get("_required") else ""
        return "`" + json.dumps(node["default"]) + "`"

    def walk(node: dict[str, Any], path: str, required: bool = False) -> None:
        node = _resolve(node, schema)
        typ = node.get("type", "")
        typ = " or ".join(typ) if isinstance(typ, list) else typ
        if path:
            desc = " ".join(str(node.get("description", "")).split())
            rng = [
                f"{op} {node[k]}"
                for k, op in (
                    ("minimum", ">="),
                    ("exclusiveMinimum", ">"),
                    ("maximum", "<="),
                    ("exclusiveMaximum", "<"),
                )
                if k in node
            ]
            if "enum" in node:
                rng.append("one of " + ", ".join(map(str, node["enum"])))
            extra = f" ({'; '.join(rng)})" if rng else ""
            default = fmt_default({**node, "_required": required})
            lines.append(f"| `{path}` | {typ} | {node.get('unit', '')} | {default} | {desc}{extra} |")
        req = set(node.get("required", []))
        for name, sub in node.get("properties", {}).items():
            walk(sub, f"{path}.{name}" if path else name, name in req)
        extra_props = node.get("additionalProperties")
        if isinstance(extra_props, dict):
            walk(extra_props, f"{path}.<name>" if path else "<name>")

    walk(schema, "")
    return "\n".join(lines) + "\n"


def check_manifest_headers(
    measured: Mapping[str, Any], *, source: str = "config", cwd: str | os.PathLike[str] | None = None
) -> list[dict[str, Any]]:
    """What can be known of a manifest's recordings before any job runs, from their headers alone.

    Every entry of ``measured.recordings`` is probed (:func:`~gearfault.io.readers.probe_recording`: the channels,
    the rate and the length, not the samples). Refused, naming the key, the files and the fix: a channel the file
    does not hold, a file that stores no rate when the entry gives no ``fs_hz``, an ``fs_hz`` that disagrees with
    the file's, and recordings at **different sampling rates** (their averages would hold different bands: the
    lower rate's record has nothing above its Nyquist frequency, which the distance would call a fault). Records
    referenced to a tacho beside records with a nominal speed only are allowed, with a warning: the comparison is
    unequal (the distance stage says so again and lowers its confidence).

    Parameters
    ----------
    measured : mapping
        A validated ``measured`` section.
    source : str
        Where the config came from, for messages.
    cwd : path-like, optional
        The folder relative paths start from (the working directory by default).

    Returns
    -------
    list of dict
        One row per recording: ``condition``, ``path``, ``format``, ``fs_hz``, ``duration_s`` (NaN where the
        header does not say) and ``speed_reference`` (``"tacho (<shaft>, <n> pulses/rev)"`` or ``"nominal
        speed"``).

    Raises
    ------
    ConfigError
        As listed above; a file that cannot be read is refused with the reader's message and the key.
    """
    from gearfault.io.readers import probe_recording

    base = Path.cwd() if cwd is None else Path(cwd)
    rows: list[dict[str, Any]] = []
    for name, e in (measured.get("recordings") or {}).items():
        key = f"measured.recordings.{name}"
        path = base / str(e["path"])
        try:
            h = probe_recording(path, channel=str(e["channel"]), channel_axis=e.get("channel_axis"))
        except GearfaultError as exc:
            raise ConfigError(f"{source}: config key '{key}': {exc}") from None
        given = e.get("fs_hz")
        if given is None and h.fs_hz is None:
            raise ConfigError(
                f"{source}: config key '{key}.fs_hz' is not given and {e['path']} stores no sampling rate; give "
                "the rate the file was recorded at as fs_hz"
            )
        if given is not None and h.fs_hz is not None and abs(float(given) / h.fs_hz - 1) > 1e-6:
            raise ConfigError(
                f"{source}: config key '{key}.fs_hz' = {given:g} Hz, but {e['path']} says {h.fs_hz:.10g} Hz; fix "
                "the manifest (or leave fs_hz out: the file's rate is used)"
            )
        fs = float(given if given is not None else h.fs_hz)  # type: ignore[arg-type]
        if e.get("tacho_channel") is not None:
            speed = f"tacho ({e.get('tacho_shaft', 'input')}, {e.get('pulses_per_rev', 1):g} pulses/rev)"
        else:
            speed = "nominal speed"
        rows.append(
            {
                "condition": name,
                "path": str(e["path"]),
                "format": h.format,
                "fs_hz": fs,
                "duration_s": h.n_samples / fs if h.n_samples >= 0 else float("nan"),
                "speed_reference": speed,
            }
        )
    rates = sorted({r["fs_hz"] for r in rows})
    if len(rates) > 1 and rates[-1] / rates[0] - 1 > 1e-6:
        listing = "; ".join(f"{r['condition']} ({r['path']}) at {r['fs_hz']:g} Hz" for r in rows)
        raise ConfigError(
            f"{source}: config key 'measured.recordings': the recordings are sampled at different rates: {listing}. "
            f"Their averages would hold different bands (the {rates[0]:g} Hz records have nothing above "
            f"{rates[0] / 2:g} Hz), and the distance would call the difference a fault. Resample them to one rate "
            f"first, e.g. scipy.signal.resample_poly(x, up, down) from {rates[-1]:g} to {rates[0]:g} Hz, and give "
            "that rate in each entry's fs_hz"
        )
    kinds = {r["speed_reference"] == "nominal speed" for r in rows}
    if len(kinds) > 1:
        nominal = [r["condition"] for r in rows if r["speed_reference"] == "nominal speed"]
        log.warning(
            "%s: measured.recordings: %s have a nominal speed only, the others a tacho: their averages are less "
            "sharp at high orders (unless measured.angle_refinement follows the mesh), so a distance between the two "
            "kinds is partly the speed reference's; give them a tacho_channel where the recorder has one",
            source,
            ", ".join(nominal),
        )
    return rows
