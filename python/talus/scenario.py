"""scenarios: a file with overrides, a dict of keys, and every key with its default."""
import json
import math
import os

from talus import _core


def _toml_value(value):
    """a python value in toml syntax, as `--set key=VALUE` takes it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)  # the shortest text that reads back as the same double
    if isinstance(value, str):
        return json.dumps(value)  # a toml basic string
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"a scenario value must be a number, text or list, not {type(value).__name__}")


def _overrides(assignments):
    """{"flume.slope_deg": 45} -> ["flume.slope_deg=45"], in the dict's order."""
    return [f"{key}={_toml_value(value)}" for key, value in (assignments or {}).items()]


def _flatten(tree, prefix=""):
    """nested keys (run.json's "scenario") -> dotted ones; unset values (None) are left out."""
    flat = {}
    for name, value in tree.items():
        key = f"{prefix}.{name}" if prefix else name
        if isinstance(value, dict):
            flat.update(_flatten(value, key))
        elif value is not None:
            flat[key] = value
    return flat


class Scenario:
    """a validated scenario: every key of its kind resolved (defaults for those not given)."""

    def __init__(self, spec):
        self._spec = spec

    @classmethod
    def load(cls, path, set=None):
        """reads a scenario file, then the keys of `set` in order, as `talus run --set`;
        a bad key or value raises InputError with the command line's message."""
        return cls(_core.load_scenario(os.fspath(path), _overrides(set)))

    @classmethod
    def from_dict(cls, keys, name="Scenario.from_dict"):
        """a scenario from keys, nested ({"flume": {"slope_deg": 45}}, as to_dict gives) or
        dotted ({"flume.slope_deg": 45}); the keys left out take their defaults."""
        flat = _flatten(keys)
        kind = flat.pop("scenario.kind", None)
        ordered = ({"scenario.kind": kind} if kind is not None else {}) | flat
        return cls(_core.parse_scenario("", name, _overrides(ordered)))

    def to_dict(self):
        """every key with its value, nested, as run.json's "scenario" (unset: None)."""
        return json.loads(_core.resolved_json(self._spec))

    @property
    def kind(self):
        return self._spec.kind

    def __getitem__(self, dotted):
        node = self.to_dict()
        for part in dotted.split("."):
            node = node[part]
        return node

    def __eq__(self, other):
        return isinstance(other, Scenario) and self.to_dict() == other.to_dict()

    def __repr__(self):
        return f"<talus.Scenario kind={self.kind!r}>"


def keys(kind="flume"):
    """every scenario key of a kind, as `talus keys` lists them: dicts of name, kind, default,
    unit ("" where the key has none), range, min, max, choices and help."""
    out = []
    for row in _core.keys(kind):
        row = dict(row)
        row["default"] = json.loads(row.pop("default_json"))
        out.append(row)
    return out
