"""Configuration: load, merge, fill defaults and validate against the JSON Schema.

The schema (``msgutil/schemas/config.schema.yaml``, linked from
``workflow/schemas/``) is the single source of keys, types and defaults.
Errors name the offending key as a dotted path, e.g. ``experiment.quantile_sets.bad[0]``.
"""

from __future__ import annotations

import copy
import functools
import importlib
import sys
import time
import warnings
from importlib import resources
from pathlib import Path

import jsonschema
import yaml

from msgutil.method_names import RESERVED_PREFIXES, distance_atom_name, distance_percentile_name

SCHEMA_RESOURCE = "schemas/config.schema.yaml"
DEFAULT_CONFIG = "config/config.yaml"
# Pipeline outputs that other tools (msgutil simulate, msgutil bench) read, relative to output.dir.
OUTPUT_FILES = {
    "scene": "scene/synthetic_lake.tif",
    "field": "field/field.npz",
    "gp": "calibration/gp.yaml",
    "thresholds": "calibration/thresholds.yaml",
}


class ConfigError(ValueError):
    """A configuration key has a wrong name, type or value."""


def schema() -> dict:
    """The configuration JSON Schema as a dict (a copy of its own: callers may change it)."""
    return copy.deepcopy(_schema())


@functools.cache
def _schema() -> dict:
    """The schema, parsed once per process: the workflow validates every study point,
    candidate and frontier root at parse time, and parsing the YAML each time was most of
    a dry run's time. Read only, never mutated (defaults are deep-copied out)."""
    text = resources.files("msgutil").joinpath(SCHEMA_RESOURCE).read_text()
    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))  # libyaml's, where built


def _with_defaults(validator_class):
    """A validator class that fills in ``default`` values while validating."""
    validate_properties = validator_class.VALIDATORS["properties"]

    def set_defaults(validator, properties, instance, subschema):
        if isinstance(instance, dict):
            for key, prop in properties.items():
                if "default" in prop and key not in instance:
                    instance[key] = copy.deepcopy(prop["default"])
        yield from validate_properties(validator, properties, instance, subschema)

    return jsonschema.validators.extend(validator_class, {"properties": set_defaults})


_Validator = _with_defaults(jsonschema.Draft202012Validator)


@functools.cache
def _validator():
    """One validator for the cached schema (it keeps no state between validations)."""
    return _Validator(_schema())


def _key_path(path) -> str:
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "<top level>"


def _describe(error: jsonschema.ValidationError) -> str:
    if error.validator == "additionalProperties" and isinstance(error.instance, dict):
        allowed = sorted(error.schema.get("properties", {}))
        extra = sorted(set(error.instance) - set(allowed))
        where = _key_path(error.absolute_path)
        keys = ", ".join(f"{where}.{k}" if error.absolute_path else k for k in extra)
        return f"unknown config key {keys}; valid keys here: {', '.join(allowed)}"
    return f"config key {_key_path(error.absolute_path)}: {error.message}"


def deep_merge(base: dict, override: dict) -> dict:
    """Recursively merge ``override`` into a copy of ``base`` (dicts merge, the rest replaces)."""
    out = copy.deepcopy(base)
    for key, value in override.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = deep_merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def _accepts_string(subschema: dict) -> bool:
    types = subschema.get("type", [])
    types = [types] if isinstance(types, str) else types
    return "string" in types or "enum" in subschema or not types


def _parse_strings(value, subschema: dict):
    """Parse YAML scalars that arrived as strings where the schema wants another type.

    Snakemake's ``--config key='{a: 1}'`` reads nested values as strings; this
    turns '1' into 1 for an integer key, and leaves string keys alone.
    """
    if isinstance(value, str) and not _accepts_string(subschema):
        try:
            return yaml.safe_load(value)
        except yaml.YAMLError:
            return value
    if isinstance(value, dict):
        props, extra = subschema.get("properties", {}), subschema.get("additionalProperties")
        return {
            k: _parse_strings(v, props.get(k, extra if isinstance(extra, dict) else {})) for k, v in value.items()
        }
    if isinstance(value, list) and isinstance(subschema.get("items"), dict):
        return [_parse_strings(v, subschema["items"]) for v in value]
    return value


def validate(config: dict) -> dict:
    """Return a validated copy of ``config`` with every default filled in.

    Raises ConfigError naming the first offending key.
    """
    config = _parse_strings(copy.deepcopy(config) if config is not None else {}, _schema())
    errors = sorted(_validator().iter_errors(config), key=lambda e: list(e.absolute_path))
    if errors:
        raise ConfigError(_describe(errors[0]))
    sets = config["experiment"]["quantile_sets"]
    config["experiment"]["quantile_sets"] = {name: q for name, q in sets.items() if q is not None}
    _check_semantics(config)
    return config


def _check_semantics(config: dict) -> None:
    """Rules JSON Schema cannot express."""
    exp = config["experiment"]
    if not exp["quantile_sets"]:
        raise ConfigError("config key experiment.quantile_sets: every set is null (removed); keep at least one")
    shared = sorted(set(exp["seeds"]) & set(exp["calibration_seeds"]))
    if shared:
        raise ConfigError(
            f"config key experiment.calibration_seeds: seeds {shared} are also evaluation "
            "seeds (experiment.seeds); calibration must use disjoint seeds"
        )
    example = exp["example_paths"]
    if example["quantile_set"] not in exp["quantile_sets"]:
        raise ConfigError(
            "config key experiment.example_paths.quantile_set: "
            f"{example['quantile_set']!r} is not one of experiment.quantile_sets "
            f"({', '.join(exp['quantile_sets'])})"
        )
    _check_custom_methods(exp)
    th = config["thresholds"]
    if th["per_quantile_set"] and th["source"] != "calibrate":
        raise ConfigError("config key thresholds.per_quantile_set: needs thresholds.source: calibrate")
    if th["runs"] != "always" and th["source"] != "calibrate":
        raise ConfigError(f"config key thresholds.runs: {th['runs']} needs thresholds.source: calibrate")
    if th["statistic"] != "expected" and th["source"] != "calibrate":
        raise ConfigError(f"config key thresholds.statistic: {th['statistic']} needs thresholds.source: calibrate")
    lo, hi = config["field"]["clip_percentiles"]
    if not lo < hi:
        raise ConfigError(f"config key field.clip_percentiles: {lo} must be below {hi}")
    lo, hi = config["gp"]["length_scale_bounds_m"]
    if not lo < hi:
        raise ConfigError(f"config key gp.length_scale_bounds_m: {lo} must be below {hi}")
    if config["gp"]["fixed"] and config["gp"]["source"] != "fit":
        raise ConfigError("config key gp.fixed: needs gp.source: fit (source fixed already fixes every hyperparameter)")
    out = Path(config["output"]["dir"]).resolve()
    cwd = Path.cwd().resolve()
    if out == cwd or out in cwd.parents:
        raise ConfigError(
            f"config key output.dir: {config['output']['dir']!r} contains the working directory "
            "(the pipeline would write among the sources); use a directory of its own, e.g. results/x"
        )
    window = config["field"]["window"]
    if window is not None and (window[2] < 1 or window[3] < 1):
        raise ConfigError("config key field.window: height and width must be at least 1 pixel")


def import_object(spec: str):
    """The object a ``module:attr`` spec names (attr may be dotted); ImportError otherwise."""
    module_name, _, attr = spec.partition(":")
    try:
        obj = importlib.import_module(module_name)
        for part in attr.split("."):
            obj = getattr(obj, part)
    except (ImportError, AttributeError) as err:
        raise ImportError(f"cannot import {spec!r} ({type(err).__name__}: {err})") from None
    return obj


# The simulator's paper utilities and controls (this layer may not import it; test_controls checks)
BUILTIN_METHODS = ("action", "always", "distance", "ego_reward", "never", "random", "reward")
SLOW_IMPORT_S = 1.0  # a user's module that takes longer to import is reported (a warning)


def _check_custom_methods(exp: dict) -> None:
    """Every experiment.custom_methods entry: a free name that imports to a callable."""
    for name, spec in exp["custom_methods"].items():
        key = f"config key experiment.custom_methods.{name}"
        if name in BUILTIN_METHODS or name.startswith(RESERVED_PREFIXES):
            taken = ", ".join([*BUILTIN_METHODS, *(f"{prefix}<..>" for prefix in RESERVED_PREFIXES)])
            raise ConfigError(f"{key}: the name is taken by a built-in method ({taken})")
        fresh, start = spec.partition(":")[0] not in sys.modules, time.perf_counter()
        try:
            obj = import_object(spec)
        except ImportError as err:
            raise ConfigError(f"{key}: {err}; is its module on PYTHONPATH?") from None
        took = time.perf_counter() - start
        if fresh and took > SLOW_IMPORT_S:
            warnings.warn(f"{key}: importing {spec!r} took {took:.1f} s; the workflow imports it when it reads "
                          "the configuration and again in every calibration and cell job", stacklevel=2)
        if not callable(obj):
            raise ConfigError(f"{key}: {spec!r} is not callable (a function or a class)")


def load(*paths: str | Path) -> dict:
    """Load, merge (later files override earlier ones) and validate YAML config files."""
    merged: dict = {}
    for path in paths:
        with open(path) as fh:
            try:
                data = yaml.safe_load(fh) or {}
            except yaml.YAMLError as err:  # e.g. a !!python/object tag, which safe_load refuses
                raise ConfigError(f"{path}: not a plain YAML config ({' '.join(str(err).split())})") from None
        if not isinstance(data, dict):
            raise ConfigError(f"{path}: a config file must hold a mapping of keys")
        merged = deep_merge(merged, data)
    return validate(merged)


def subset(config: dict, keys) -> dict:
    """The nested sub-dict of ``config`` holding only the dotted ``keys``.

    ``subset(c, ["gp", "experiment.seeds"]) == {"gp": c["gp"], "experiment": {"seeds": ...}}``:
    a rule that passes this as a param reruns exactly when one of these values changes.
    """
    out: dict = {}
    for key in keys:
        *parents, leaf = key.split(".")
        source, target = config, out
        for part in parents:
            source, target = source[part], target.setdefault(part, {})
        target[leaf] = copy.deepcopy(source[leaf])
    return out


MATCHED = "matched"  # the study point whose scene the match_environment rule chooses
TEAM_MATCHED = "team_matched"  # the study point whose scene and GP length scale match_team chooses
TEAM_METHODS = ["always", "never"]  # the only cells match_team may read
NO_CONTROLS = {"controls": [], "custom_methods": {}}  # the match candidates run no control


def _point(base: dict, name: str, overrides: dict, out_dir: str, seeds: int, experiment: dict | None = None) -> dict:
    """One study point: ``base`` with ``overrides`` merged in and the ``experiment`` keys set
    (not merged: merging an empty mapping would keep the base's), validated, writing to out_dir."""
    if any(key in overrides for key in ("output", "study")):
        raise ConfigError(f"config key study.points.{name}: output and study are set by the study, not by a point")
    if "job_budget" in (overrides.get("compute") or {}):
        raise ConfigError(f"config key study.points.{name}.compute.job_budget: the budget is the whole workflow's, "
                          "set it at the top level")
    point = deep_merge({k: v for k, v in base.items() if k != "study"}, overrides)
    point.setdefault("experiment", {}).update(experiment or {})
    point["output"] = {"dir": out_dir}
    if "seeds" not in overrides.get("experiment", {}):
        point.setdefault("experiment", {})["seeds"] = list(range(seeds))
    try:
        return validate(point)
    except ConfigError as err:
        raise ConfigError(f"study point {name!r}: {err}") from None


def match_grid(config: dict) -> dict:
    """{candidate name: scene overrides} of the study's paper-matched environment grid ({} without one)."""
    match = config["study"]["match"]
    if match is None:
        return {}
    return {
        f"water{round(100 * f)}_patch{s:g}m": {"water_fraction": f, "patch_scales_m": [s, 2 * s, 3 * s]}
        for f in match["water_fraction"]
        for s in match["smallest_patch_m"]
    }


def study_points(config: dict) -> dict:
    """{point name: validated configuration} of every study point, in config order.

    Each point writes to ``study.dir/<name>`` and has ``study.seeds`` evaluation seeds
    unless it sets experiment.seeds. With ``study.match``, the point ``matched`` is the
    base configuration whose scene the rule match_environment chooses; with
    ``study.match_team``, the point ``team_matched`` is the base configuration whose scene and
    GP length scale the rule match_team chooses.
    """
    study = config["study"]
    points = {name: o for name, o in study["points"].items() if o is not None}
    for key, name in (("match", MATCHED), ("match_team", TEAM_MATCHED)):
        if study[key] is not None:
            if name in points:
                raise ConfigError(f"config key study.points.{name}: the name is taken by study.{key}")
            points[name] = {}
    seeds = second_stage_seeds(config, list(points))
    return {name: _point(config, name, o, f"{study['dir']}/{name}", seeds[name]) for name, o in points.items()}


def second_stage_seeds(config: dict, names: list[str]) -> dict:
    """{point: evaluation seeds}: study.seeds, or each point's in study.second_stage.plan
    (``msgutil.stats.second_stage``); the plan's points that are not among ``names`` are
    left out, and a bad plan for the others raises ConfigError naming the key."""
    study, path = config["study"], config["study"]["second_stage"]["plan"]
    if path is None:
        return dict.fromkeys(names, study["seeds"])
    try:
        plan = yaml.safe_load(Path(path).read_text())
        planned, first = {p: n for p, n in dict(plan["points"]).items() if p in names}, int(plan["first_stage_seeds"])
    except (OSError, yaml.YAMLError, KeyError, TypeError, ValueError) as err:
        raise ConfigError(f"config key study.second_stage.plan: {path} is not a readable plan ({err})") from None
    low, high = study["seeds"], study["second_stage"]["cap"]
    beyond = {p: n for p, n in planned.items() if not low <= n <= high}
    for bad, why in ((planned and first != low, f"was made from {first} first-stage seeds, study.seeds is {low}"),
                     (beyond, f"gives seeds outside [study.seeds, study.second_stage.cap] = [{low}, {high}]: {beyond}")):
        if bad:
            raise ConfigError(f"config key study.second_stage.plan: {path} {why}")
    return {name: int(planned.get(name, low)) for name in names}


def frontier_roots(config: dict, points: dict) -> dict:
    """{frontier root: (point root, percentile, configuration)} for every point of
    frontier.points: a root per percentile, whose configuration is the point's with the
    threshold percentile set, the frontier's methods, the point's distance control and
    custom methods, and no handshake. The random control's probability p runs in the root
    of percentile 100 (1 - p); a percentile that only a probability gives has a root with
    the random control alone. Root ``controls`` (percentile None) holds the point's
    controls at frontier.dense_controls (``msgutil.method_names``)."""
    frontier = config["frontier"]
    unknown = sorted(set(frontier["points"]) - set(points))
    if unknown:
        raise ConfigError(f"config key frontier.points: {unknown} are not study points ({', '.join(points)})")
    swept = {float(pct): pct for pct in frontier["percentiles"]}
    by_probability = {round(100 * (1 - p), 6): p for p in frontier["random_probabilities"]}
    dense = frontier["dense_controls"]
    out = {}
    for name in frontier["points"]:
        point, root = points[name], points[name]["output"]["dir"]
        controls = point["experiment"]["controls"]
        for key in sorted(set(swept) | set(by_probability)):
            pct, thresholds = swept.get(key, key), key in swept
            random = key in by_probability and "random" in controls
            out[f"{root}/frontier/p{pct:g}"] = (root, pct, _frontier_config(point, pct, f"{root}/frontier/p{pct:g}", {
                "methods": list(frontier["methods"]) if thresholds else [],
                "controls": [c for c in controls if (c == "distance" and thresholds) or (c == "random" and random)],
                "random_probabilities": [by_probability[key]] if random else [],
                "custom_methods": point["experiment"]["custom_methods"] if thresholds else {}}))
        distance = [distance_percentile_name(p) for p in dense["distance_percentiles"]]
        distance = distance + [distance_atom_name(s) for s in dense["send_at_atom"]] if "distance" in controls else []
        random = list(dense["random_probabilities"]) if "random" in controls else []
        if distance or random:
            out[f"{root}/frontier/controls"] = (root, None, _frontier_config(point, None, f"{root}/frontier/controls", {
                "methods": distance, "controls": ["random"] if random else [], "random_probabilities": random,
                "custom_methods": {}}))
    return out


def _frontier_config(point: dict, percentile: float | None, out_dir: str, experiment: dict) -> dict:
    """A frontier root's configuration: the point's, with ``experiment``'s keys, no handshake,
    the threshold percentile (None: the point's) and output.dir ``out_dir``."""
    cfg = copy.deepcopy(point)
    if percentile is not None:
        cfg["thresholds"]["percentile"] = percentile
    cfg["experiment"] |= experiment | {"handshake": [False]}
    cfg["output"]["dir"] = out_dir
    return cfg


def match_candidates(config: dict) -> dict:
    """{candidate name: validated configuration}: the Always-only runs the match chooses from."""
    study = config["study"]
    always_only = {"experiment": {"methods": ["always"], "handshake": [False]}}
    return {
        name: _point(config, name, {"scene": scene} | always_only, f"{study['dir']}/match/{name}", study["seeds"],
                     NO_CONTROLS)
        for name, scene in match_grid(config).items()
    }


def match_team_grid(config: dict) -> dict:
    """{candidate name: overrides (scene, gp.fixed)} of the team-matched grid ({} without one)."""
    team = config["study"]["match_team"]
    if team is None:
        return {}
    return {
        f"l{ell:g}m_patch{s:g}m": {
            "scene": {"water_fraction": 1.0, "patch_scales_m": [s, 2 * s, 3 * s]},
            "gp": {"fixed": {"length_scale_m": ell}},
        }
        for ell in team["length_scales_m"]
        for s in team["smallest_patch_m"]
    }


def match_team_candidates(config: dict) -> dict:
    """{candidate name: validated configuration}: the Always and Never runs match_team chooses from."""
    study = config["study"]
    team = study["match_team"]
    if team is None:
        return {}
    only = {"experiment": {"methods": TEAM_METHODS, "handshake": [False], "seeds": list(range(team["seeds"]))}}
    return {
        name: _point(config, name, overrides | only, f"{study['dir']}/match_team/{name}", study["seeds"], NO_CONTROLS)
        for name, overrides in match_team_grid(config).items()
    }


# What the study report's label of a model reading adds where planning reads values.
READS_VALUES_LABEL = ", planning reads values"


def model_reading(name: str, config: dict) -> str:
    """Study point ``name``'s GP model reading, as the study report labels it: "pilot fit", or what it holds
    (the rest is the free pilot fit's), e.g. "ℓ = 20 m held"; with planner.reads_values
    READS_VALUES_LABEL follows, e.g. "ℓ = 40 m held, planning reads values"."""
    suffix = READS_VALUES_LABEL if config["planner"]["reads_values"] else ""
    if config["gp"]["source"] == "fixed":
        return "fixed hyperparameters" + suffix
    if name == TEAM_MATCHED:
        return "team-matched ℓ" + suffix
    names = {"length_scale_m": "ℓ = {:g} m", "signal_var": "σ² = {:g}", "mean": "mean {:g}"}
    held = [names[k].format(v) for k, v in sorted(config["gp"]["fixed"].items())]
    return (" and ".join(held) + " held" if held else "pilot fit") + suffix


def output_path(config: dict, name: str) -> str:
    """Where the pipeline writes OUTPUT_FILES[name] (under output.dir)."""
    return f"{config['output']['dir']}/{OUTPUT_FILES[name]}"


def raster_path(config: dict) -> str:
    """The raster the field stage reads: field.raster, or the generated synthetic scene."""
    return config["field"]["raster"] or output_path(config, "scene")
