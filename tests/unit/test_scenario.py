"""Scenario loading: defaults, round trip, --set overrides, and errors that name the key."""

import dataclasses
import tomllib
from pathlib import Path

import pytest

from railmem import ScenarioError, load_scenario, replace_path
from railmem.scenario import apply_sets, domain_length, scenario_to_dict, scenario_to_toml

ROOT = Path(__file__).resolve().parents[2]


def test_defaults_are_the_thesis_single_railcar_braking_case():
    s = load_scenario()
    assert s.train.cars[0].model == "railcar" and s.train.cars[0].car_body_mass == 23.4e3
    assert (s.motion.kind, s.motion.initial_speed, s.motion.braking_torque) == ("braking", 70.0, 11.0e3)
    assert s.adhesion.condition == "dry" and domain_length(s) == 68.5
    assert (s.irregularity.amplitude, s.irregularity.wavelength) == (1.5e-3, 4.0)


def test_toml_round_trip_gives_an_equal_scenario():
    for path in sorted((ROOT / "scenarios").glob("*.toml")):
        s = load_scenario(path)
        again = load_scenario(tomllib.loads(scenario_to_toml(s)))
        assert again == s, path.name


def test_sets_and_replace_path():
    s = load_scenario(None, ["train.cars.0.car_body_mass=20875", "motion.braking_torque=9e3",
                             "solver.end=12.5", 'adhesion.condition="wet"'])
    assert s.train.cars[0].car_body_mass == 20875.0
    assert s.motion.braking_torque == 9e3 and s.solver.end == 12.5 and s.adhesion.condition == "wet"
    s2 = replace_path(s, "track.foundation_stiffness", 2.0e7)
    assert s2.track.foundation_stiffness == 2.0e7 and s2.train == s.train
    assert dataclasses.replace(s2.track, foundation_stiffness=1.0e7) == s.track
    assert apply_sets({}, ["mesh.length=50"]) == {"mesh": {"length": 50}}


def test_presets_and_overrides():
    s = load_scenario({"train": {"cars": [{"model": "railcar", "preset": "passenger", "wheel_mass": 900.0}]}})
    assert s.train.cars[0].car_body_mass == 20875.0 and s.train.cars[0].wheel_mass == 900.0


@pytest.mark.parametrize(
    "data, key",
    [
        ({"track": {"mass": -1.0}}, "track.mass = -1"),
        ({"track": {"mass": "heavy"}}, "track.mass = 'heavy': must be a number"),
        ({"track": {"masss": 60.0}}, "track.masss is not a known key"),
        ({"nonsense": {}}, "nonsense is not a known section"),
        ({"train": {"cars": [{"model": "railcar", "car_body_mass": 0}]}}, "train.cars.0.car_body_mass = 0"),
        ({"train": {"cars": [{"model": "tram"}]}}, "train.cars.0.model = 'tram'"),
        ({"train": {"cars": [{"model": "railcar", "preset": "freight"}]}}, "train.cars.0.preset = 'freight'"),
        ({"motion": {"kind": "profile", "phases": [{"duration": -2.0, "acceleration": 0.0}]}},
         "motion.phases.0.duration = -2"),
        ({"mesh": {"fine_size": 2.0, "coarse_size": 1.0}}, "mesh.coarse_size = 1"),
        ({"irregularity": {"wavelength": 0.3}}, "irregularity.wavelength = 0.3 m: must be at least two fine"),
        ({"solver": {"time_step": 1.0}}, "solver.time_step = 1 s"),
        ({"solver": {"end": "never"}}, "solver.end = 'never'"),
        ({"output": {"every": 0}}, "output.every = 0"),
        ({"mesh": {"length": 10.0}}, "mesh.length = 10 m: too short"),
    ],
)
def test_errors_name_the_key(data, key):
    with pytest.raises(ScenarioError) as info:
        load_scenario(data)
    assert str(info.value).startswith(key.split(" ")[0]) and key in str(info.value)


def test_malformed_toml(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text("[track\nmass = 1")
    with pytest.raises(ScenarioError, match="not valid TOML"):
        load_scenario(p)
    with pytest.raises(ScenarioError, match="cannot read"):
        load_scenario(tmp_path / "missing.toml")


def test_dict_form_has_every_section():
    d = scenario_to_dict(load_scenario())
    assert set(d) == {"title", "track", "irregularity", "mesh", "train", "contact", "adhesion", "motion",
                      "resistance", "solver", "output"}


def test_domain_length_defaults_follow_the_thesis():
    assert domain_length(load_scenario(None)) == 68.5
    two = {"train": {"cars": [{"preset": "locomotive"}, {"preset": "passenger"}]}}
    assert domain_length(load_scenario(two)) == 95.0
    three = {"train": {"cars": [{"preset": "locomotive"}] + [{"preset": "passenger"}] * 2}}
    assert domain_length(load_scenario(three)) == 120.0
    four = {"train": {"cars": [{"preset": "locomotive"}] + [{"preset": "passenger"}] * 3}}
    assert domain_length(load_scenario(four)) == 145.0
    assert domain_length(load_scenario({"train": {"cars": [{"model": "sprung_mass"}]},
                                        "motion": {"kind": "constant"}, "solver": {"end": 1.0}})) == 50.0


def test_scenario_reference_is_up_to_date():
    """docs/scenario-reference.md is generated from the dataclasses; regenerate it with `make docs`."""
    from railmem.scenario import scenario_reference

    assert (ROOT / "docs" / "scenario-reference.md").read_text() == scenario_reference()


def test_replace_path_with_a_preset_takes_the_preset():
    s = replace_path(load_scenario(), "train.cars.0.preset", "passenger")
    assert s.train.cars[0].car_body_mass == 20875.0
