"""The package itself: its exception, its names, its type information."""

from __future__ import annotations

import inspect
import pickle
from pathlib import Path

import veer


def test_scenario_error_is_a_value_error_with_message_and_field() -> None:
    e = veer.ScenarioError("vehicles[0].turn_radius: must be greater than 0, got -5", "vehicles[0].turn_radius")
    assert isinstance(e, ValueError)
    assert str(e) == e.message
    assert e.field == "vehicles[0].turn_radius"
    again = pickle.loads(pickle.dumps(e))
    assert (type(again), again.message, again.field) == (veer.ScenarioError, e.message, e.field)
    assert veer.ScenarioError("no field").field is None


def test_every_public_name_is_documented() -> None:
    assert veer.__doc__ and "veer plan" in veer.__doc__
    for name in veer.__all__:
        value = getattr(veer, name)
        if callable(value):
            assert inspect.getdoc(value), name
    assert veer.WORDS == ("LSL", "LSR", "RSL", "RSR", "RLR", "LRL")


def test_type_information_is_installed() -> None:
    folder = Path(veer.__file__).parent
    assert (folder / "py.typed").is_file()
    assert (folder / "_veer.pyi").is_file()
    stub = (folder / "_veer.pyi").read_text()
    for name in ("plan_json", "svg", "dubins", "dubins_many", "words", "sample"):
        assert f"def {name}(" in stub, name
        assert hasattr(veer._veer, name), name
