"""Bad input: every field of every scenario section, with a wrong type and with an out-of-range value, gets
a one-line error naming the key (exit code 2 on the command line); random scenarios never crash."""

import dataclasses
import typing

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from railmem import ScenarioError, load_scenario
from railmem.cli import main
from railmem.scenario import _SECTIONS, CAR_MODELS

# fields whose every value of the right type is valid (free text)
FREE = {("title",)}


def _fields():
    for section, cls in _SECTIONS.items():
        for f in dataclasses.fields(cls):
            yield section, cls, f
    for model, cls in CAR_MODELS.items():
        for f in dataclasses.fields(cls):
            if f.name != "model":
                yield f"train.cars.0[{model}]", cls, f


def _wrong_type(tp):
    args = typing.get_args(tp) or (tp,)
    if float in args or int in args:
        return "not-a-number"
    if str in args:
        return 12345
    return "wrong"


def _out_of_range(name, tp):
    args = typing.get_args(tp) or (tp,)
    if str in args and float not in args:
        return "no-such-choice"
    if typing.get_origin(tp) is tuple or any(typing.get_origin(a) is tuple for a in args):
        return [-1.0e30, -1.0e30]
    return -1.0e30


def _data(section, model, key, value):
    if section.startswith("train.cars.0"):
        car = {"model": model, key: value}
        partner = {"loads": "offsets", "offsets": "loads"}.get(key)
        if partner:  # loads and offsets go together
            car[partner] = [1.0e3, 1.0e3]
        data = {"train": {"cars": [car]}}
        if model != "railcar":
            data["motion"] = {"kind": "constant"}
            data["solver"] = {"end": 1.0}
        return data, f"train.cars.0.{key}"
    return {section: {key: value}}, f"{section}.{key}"


CASES = []
for section, cls, f in _fields():
    model = section[section.find("[") + 1 : -1] if "[" in section else None
    sec = section.split("[")[0]
    hints = typing.get_type_hints(cls)
    CASES.append((sec, model, f.name, _wrong_type(hints[f.name]), "type"))
    CASES.append((sec, model, f.name, _out_of_range(f.name, hints[f.name]), "range"))


@pytest.mark.parametrize("section, model, key, value, kind", CASES,
                         ids=[f"{c[0]}.{c[2]}-{c[4]}" + (f"-{c[1]}" if c[1] else "") for c in CASES])
def test_every_field_rejects_a_wrong_type_and_an_out_of_range_value(section, model, key, value, kind, tmp_path,
                                                                   capsys):
    data, path = _data(section, model, key, value)
    if kind == "range" and key in ("braked_cars",):  # a list of car indices: an index out of range instead
        data = {"motion": {"braked_cars": [7]}}
        path = "motion.braked_cars"
    with pytest.raises(ScenarioError) as info:
        load_scenario(data)
    assert path in str(info.value), str(info.value)
    # the command line: exit code 2, one line naming the key, no traceback
    import tomli_w

    f = tmp_path / "s.toml"
    f.write_text(tomli_w.dumps(data))
    rc = main(["run", str(f), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and path in err and "Traceback" not in err


def test_malformed_toml_exit_code_2(tmp_path, capsys):
    f = tmp_path / "bad.toml"
    f.write_text("[track\nmass = = 3\n")
    assert main(["run", str(f), "--out", str(tmp_path / "o")]) == 2
    assert capsys.readouterr().err.startswith("railmem: ")


SCALARS = st.one_of(st.none(), st.booleans(), st.integers(-10**9, 10**9), st.floats(allow_nan=True),
                    st.text(max_size=8), st.lists(st.floats(allow_nan=False), max_size=3))


@settings(max_examples=300, derandomize=True, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(section=st.sampled_from(sorted(_SECTIONS)), key=st.text(min_size=1, max_size=12) | st.sampled_from(
    sorted({f.name for c in _SECTIONS.values() for f in dataclasses.fields(c)})), value=SCALARS)
def test_random_scenarios_are_accepted_or_refused_with_a_named_key(section, key, value):
    """Hypothesis-generated sections: either a valid scenario or a ScenarioError naming a key, never a crash."""
    if value is None:
        data = {section: {}}
    else:
        data = {section: {key: value}}
    try:
        load_scenario(data)
    except ScenarioError as e:
        msg = str(e)
        assert "\n" not in msg and msg.split(" ")[0].split(".")[0] in ({section} | set(_SECTIONS) | {"train"}), msg
