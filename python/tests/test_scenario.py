import re
import subprocess

import pytest

import talus
from conftest import SCENARIO, SMALL, TALUS_BIN


def test_a_bad_key_raises_input_error_naming_it():
    with pytest.raises(talus.InputError) as error:
        talus.Scenario.load(SCENARIO, set={"flume.slope_dge": 45})
    assert isinstance(error.value, ValueError)
    assert error.value.key == "flume.slope_dge"
    assert "unknown key 'flume.slope_dge'" in str(error.value)
    assert "did you mean 'flume.slope_deg'" in str(error.value)


def test_a_bad_value_gives_the_command_lines_message():
    with pytest.raises(talus.InputError) as error:
        talus.Scenario.load(SCENARIO, set={"flume.slope_deg": 95})
    cli = subprocess.run([str(TALUS_BIN), "run", str(SCENARIO), "--out", "/nonexistent/x",
                          "--set", "flume.slope_deg=95"], capture_output=True, text=True)
    assert cli.returncode == 2
    assert cli.stderr.strip() == "talus: " + str(error.value)
    assert error.value.key == "flume.slope_deg"


def test_overrides_land_in_the_resolved_keys():
    s = talus.Scenario.load(SCENARIO, set={"flume.slope_deg": 45, "grain.shape": "sphere"})
    d = s.to_dict()
    assert d["flume"]["slope_deg"] == 45.0
    assert d["grain"]["shape"] == "sphere"
    assert s["sample.length"] == 0.44


def test_to_dict_round_trips_through_from_dict():
    s = talus.Scenario.load(SCENARIO, set=SMALL)
    again = talus.Scenario.from_dict(s.to_dict())
    assert again.to_dict() == s.to_dict()
    assert talus.Scenario.from_dict({"flume.slope_deg": 42.5})["flume.slope_deg"] == 42.5


def test_from_dict_refuses_a_bad_key():
    with pytest.raises(talus.InputError) as error:
        talus.Scenario.from_dict({"sample": {"heigth": 0.1}})
    assert error.value.key == "sample.heigth"


def test_keys_are_those_talus_keys_prints():
    printed = subprocess.run([str(TALUS_BIN), "keys"], capture_output=True, text=True,
                             check=True).stdout
    # a key's line: "leaf = value  # help; range", commented out when unset.
    key_lines = [l for l in printed.splitlines() if re.match(r"^(# )?[a-z_0-9]+ = ", l)]
    keys = talus.keys()
    assert len(keys) == len(key_lines)
    slope = next(k for k in keys if k["name"] == "flume.slope_deg")
    assert slope["default"] == 40.0
    assert slope["unit"] == "degree"
    assert slope["range"] == "a number in [0, 90)"
    assert "inclination" in slope["help"]
    shape = next(k for k in keys if k["name"] == "grain.shape")
    assert shape["choices"] == ["dyad", "sphere"]
    assert next(k for k in keys if k["name"] == "walls.young_modulus")["default"] is None
    assert talus._core.keys_text() == printed
