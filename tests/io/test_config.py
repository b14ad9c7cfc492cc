"""badinput + schema: the config schema is complete and every violation names its key."""

import copy

import pytest

from gearfault.core.errors import ConfigError
from gearfault.io.config import config_schema, load_yaml, validate_config


def _leaves(schema, root, path="", seen=None):
    """Yield (path, leaf schema) for every property in the schema, following $ref."""
    seen = seen or set()
    if "$ref" in schema:
        ref = schema["$ref"]
        if ref in seen:
            return
        node = root
        for part in ref.lstrip("#/").split("/"):
            node = node[part]
        yield from _leaves(node, root, path, seen | {ref})
        return
    props = schema.get("properties", {})
    extra = schema.get("additionalProperties")
    if isinstance(extra, dict):
        yield from _leaves(extra, root, path + ".<name>", seen)
    for name, sub in props.items():
        yield path + "." + name, sub
        yield from _leaves(sub, root, path + "." + name, seen)


def test_every_key_has_type_unit_description():
    schema = config_schema()
    missing = []
    for path, sub in _leaves(schema, schema):
        node = sub
        if "$ref" in node:
            ref = node["$ref"].lstrip("#/").split("/")
            node = schema
            for part in ref:
                node = node[part]
        for field in ("type", "unit", "description"):
            if field not in node:
                missing.append(f"{path}: {field}")
    assert not missing, missing


def test_objects_refuse_unknown_keys():
    schema = config_schema()
    for path, sub in _leaves(schema, schema):
        if sub.get("type") == "object":
            assert "additionalProperties" in sub, path


def test_default_and_ci_configs_are_valid(repo):
    cfg = validate_config(load_yaml(repo / "config/config.yaml"))
    assert set(cfg["gearsets"]) == {"thesis_simulation", "thesis_rig"}
    merged = copy.deepcopy(cfg)
    merged["modal_table"].update(load_yaml(repo / ".test/config/config.yaml")["modal_table"])
    validate_config(merged)


@pytest.fixture
def cfg(repo):
    return load_yaml(repo / "config/config.yaml")


def _set(cfg, path, value):
    node = cfg
    keys = path.split(".")
    for k in keys[:-1]:
        node = node[k]
    node[keys[-1]] = value
    return cfg


@pytest.mark.badinput
@pytest.mark.parametrize(
    ("path", "value", "match"),
    [
        ("gearsets.thesis_rig.n_teeth_sun", 0, r"'gearsets\.thesis_rig\.n_teeth_sun' = 0: must be >= 3"),
        ("gearsets.thesis_rig.n_teeth_planet", -24, r"n_teeth_planet' = -24: must be >= 3"),
        ("gearsets.thesis_rig.n_teeth_ring", 73.5, r"n_teeth_ring' = 73\.5 \(float\): must be of type integer"),
        ("gearsets.thesis_rig.n_planets", 2, r"'gearsets\.thesis_rig\.n_planets' = 2: must be >= 3"),
        ("modal_table.model.mass_sun_kg", 0.0, r"'modal_table\.model\.mass_sun_kg' = 0\.0 kg: must be > 0 kg"),
        ("modal_table.model.mesh_stiffness_ring_n_m", -1.0, r"mesh_stiffness_ring_n_m' = -1\.0 N/m: must be > 0"),
        ("gearsets.thesis_rig.module.pressure_angle_deg", 45, r"pressure_angle_deg' = 45 deg: must be > 0 and < 45"),
        ("gearsets.thesis_simulation.radii.pressure_angle_sun_deg", 0, r"pressure_angle_sun_deg' = 0 deg"),
        ("gearsets.thesis_rig.n_teeth_sun", "23", r"= '23' \(str\): must be of type integer \(a number was given"),
        ("modal_table.model.mass_sun_kg", "0.4", r"mass_sun_kg' = '0\.4' \(str\): must be of type number"),
        ("modal_table.n_planets", ["3"], r"'modal_table\.n_planets\.0' = '3' \(str\)"),
        ("modal_table.n_planet", [3], r"unknown config key 'modal_table\.n_planet'; did you mean 'n_planets'"),
        ("gearsets.thesis_rig.teeth", 3, r"unknown config key 'gearsets\.thesis_rig\.teeth'"),
        ("bogus", 1, r"unknown config key 'bogus'"),
        ("gearsets.thesis_rig.fixed_member", "housing", r"fixed_member' = 'housing': must be one of 'ring'"),
        ("gearsets.thesis_simulation.allow_unassemblable", False, r"thesis_simulation'.*cannot be assembled"),
        (
            "gearsets.thesis_rig.module.centre_distance_m",
            0.040,
            r"thesis_rig'.*(not concentric|no involute|must exceed)",
        ),
        ("kinematics.gearsets", ["thesis_rig", "other"], r"'kinematics\.gearsets' names 'other'"),
        ("kinematics.operating_points.thesis_rig", {"sun_speed_hz": 1, "carrier_speed_hz": 1}, r"exactly one of"),
        ("mesh_phasing.base_pitch", "carrier", r"base_pitch' = 'carrier': must be one of"),
        (
            "spur.crack.depth_ratio",
            0.8,
            r"'spur\.crack\.depth_ratio': crack depth_ratio = 0\.8: must lie in \[0, 0\.8\)",
        ),
        ("spur.pitting.width_m", 0.02, r"'spur\.pitting': pitting width_m = 20\.000 mm is larger than the tooth"),
        ("spur.model.backlash_m", -1e-5, r"'spur\.model': backlash_m = -1e-05: must be >= 0"),
        ("spur.pair.addendum_coefficient", 0.5, r"'spur\.pair': contact ratio = 0\.\d+: must be >= 1"),
        ("spur.time_step_s", 0.0, r"'spur\.time_step_s' = 0\.0 s: must be > 0 s"),
        ("spur.cases", ["broken"], r"'spur\.cases\.0' = 'broken': must be one of"),
    ],
)
def test_bad_config_values(cfg, path, value, match):
    with pytest.raises(ConfigError, match=match):
        validate_config(_set(cfg, path, value), source="config/config.yaml")


@pytest.mark.badinput
def test_radii_and_module_both_given(cfg):
    cfg["gearsets"]["thesis_rig"]["radii"] = copy.deepcopy(cfg["gearsets"]["thesis_simulation"]["radii"])
    with pytest.raises(ConfigError, match=r"give exactly one of 'radii'.*got both"):
        validate_config(cfg)


@pytest.mark.badinput
def test_yaml_errors_name_the_file(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text("gearsets: [unclosed\n")
    with pytest.raises(ConfigError, match=r"c\.yaml: line"):
        load_yaml(p)
    p.write_text("- a list\n")
    with pytest.raises(ConfigError, match="top level must be a mapping"):
        load_yaml(p)
    with pytest.raises(ConfigError, match="config file not found"):
        load_yaml(tmp_path / "missing.yaml")


def test_yaml_is_safe_loaded(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text("x: !!python/object/apply:os.system ['echo hi']\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_yaml(p)
