"""``veer.plan`` is ``veer plan``: the same plans of the same fixtures, the same errors, naming the
same fields, and no input that makes it panic."""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path
from typing import Any, Iterator, List, Tuple

import pytest

import veer
from conftest import EXAMPLE, Cli, fixture_id, scenario_fixtures


@pytest.mark.parametrize("path", scenario_fixtures(), ids=fixture_id)
def test_every_fixture_plans_as_the_cli_does(cli: Cli, path: Path) -> None:
    text = path.read_text()
    run = cli("plan", str(path))
    if run.code == 0:
        # The very text, from text; the same values from a dict and from the file.
        assert veer.plan_json(text) + "\n" == run.stdout
        expected = json.loads(run.stdout)
        assert veer.plan(json.loads(text)) == expected
        assert veer.plan(path) == expected
        assert veer.plan(text) == expected
    else:
        # Refused as a whole (e.g. arriving together is impossible): the CLI's message.
        assert run.code == 1
        with pytest.raises(veer.ScenarioError) as refused:
            veer.plan(text)
        assert run.stderr == f"veer: {path}: {refused.value.message}\n"
        assert refused.value.field is not None
        assert refused.value.message.startswith(refused.value.field + ": ")


def test_most_fixtures_plan_and_the_refused_ones_say_why() -> None:
    planned, refused = 0, []
    for path in scenario_fixtures():
        try:
            veer.plan(path)
            planned += 1
        except veer.ScenarioError as e:
            refused.append(e.field)
    assert planned >= 18
    assert sorted(refused) == ["arrival_time", "arrive_together"]


def test_the_plan_is_plain_python_objects() -> None:
    plan = veer.plan(EXAMPLE)
    vehicle = plan["vehicles"][0]
    assert vehicle["id"] == "uav1"
    assert vehicle["conflicts"] == ["o1"]
    assert vehicle["chosen"] in ("left", "right")
    assert isinstance(vehicle["direct"]["length"], float)
    assert vehicle["direct"]["segments"][0]["center"] == [0.0, 50.0]
    assert vehicle["error"] is None
    assert plan["min_separation"] == 20.0


def example() -> dict[str, Any]:
    scenario: dict[str, Any] = json.loads(EXAMPLE.read_text())
    return scenario


def edited(path: Tuple[Any, ...], value: Any) -> dict[str, Any]:
    """The example scenario with the value at ``path`` (keys and indices) replaced."""
    scenario = example()
    at: Any = scenario
    for key in path[:-1]:
        at = at[key]
    at[path[-1]] = value
    return scenario


def without(path: Tuple[Any, ...]) -> dict[str, Any]:
    scenario = example()
    at: Any = scenario
    for key in path[:-1]:
        at = at[key]
    del at[path[-1]]
    return scenario


# (scenario, the field named, words of the message)
BAD: List[Tuple[Any, Any, str]] = [
    (edited(("vehicles", 0, "turn_radius"), -50), "vehicles[0].turn_radius", "must be greater than 0, got -50"),
    (edited(("vehicles", 0, "turn_radius"), "50"), "vehicles[0].turn_radius", "invalid type: string"),
    (edited(("vehicles", 0, "turn_radius"), math.nan), "vehicles[0].turn_radius", "expected value"),
    (edited(("vehicles", 0, "goal", "heading"), math.inf), "vehicles[0].goal.heading", "expected value"),
    (edited(("obstacles", 0, "radius"), 10**400), "obstacles[0].radius", "number out of range"),
    (edited(("obstacles", 0, "radius"), -30), "obstacles[0].radius", "must be greater than 0"),
    (edited(("vehicles", 0, "start", "x"), 1e200), "vehicles[0].start.x", "within ±10000000 m"),
    (edited(("vehicles", 0, "colour"), "red"), "vehicles[0].colour", "unknown field `colour`"),
    (edited(("obstacles", 0, "id"), ""), "obstacles[0].id", "must not be empty"),
    (edited(("vehicles",), "uav1"), "vehicles", "invalid type: string"),
    (without(("vehicles", 0, "goal")), "vehicles[0]", "missing field `goal`"),
    (without(("obstacles",)), None, "missing field `obstacles`"),
    ("42", None, "invalid type: integer `42`, expected struct Scenario"),
    ("[]", None, "invalid length 0, expected struct Scenario"),
    ("nonsense", None, "expected ident"),
    ("", None, "EOF while parsing"),
    ('{"vehicles": [', "vehicles", "EOF while parsing"),
]


def text_of(scenario: Any) -> str:
    """The JSON text veer.plan gives the planner for ``scenario`` (a dict: json.dumps of it)."""
    return scenario if isinstance(scenario, str) else json.dumps(scenario)


@pytest.mark.parametrize("scenario, field, says", BAD, ids=[b[2] for b in BAD])
def test_errors_name_the_field_with_the_clis_message(cli: Cli, scenario: Any, field: Any, says: str) -> None:
    with pytest.raises(veer.ScenarioError) as raised:
        veer.plan(scenario)
    e = raised.value
    assert isinstance(e, ValueError)
    assert e.field == field
    assert says in e.message
    assert str(e) == e.message
    if field is not None:
        assert e.message.startswith(f"{field}: ")
    run = cli("plan", "-", stdin=text_of(scenario))
    assert run.code == 1 and run.stdout == ""
    assert run.stderr == f"veer: <stdin>: {e.message}\n"


def test_svg_fails_as_plan_does() -> None:
    for scenario, field, _ in BAD[:6]:
        with pytest.raises(veer.ScenarioError) as raised:
            veer.svg(scenario)
        assert raised.value.field == field


def test_what_is_not_a_scenario_is_a_type_error() -> None:
    for value in (None, 42, 3.5, [1, 2], object()):
        with pytest.raises(TypeError, match="scenario must be a dict, JSON text or a path"):
            veer.plan(value)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="not JSON serializable"):
        veer.plan(edited(("vehicles", 0, "turn_radius"), object()))


def test_numpy_numbers_in_a_dict_are_numbers() -> None:
    np = pytest.importorskip("numpy")
    scenario = edited(("vehicles", 0, "turn_radius"), np.int64(50))
    scenario["vehicles"][0]["start"]["x"] = np.float32(0.0)
    assert veer.plan(scenario) == veer.plan(EXAMPLE)


def test_a_missing_file_is_an_os_error() -> None:
    with pytest.raises(FileNotFoundError):
        veer.plan(Path("/nonexistent/scenario.json"))


NASTY = [None, True, -1, 0, 1e-320, 1e308, -1e308, math.nan, math.inf, 10**400, "x", [], {}, [0.0, 1.0]]


def leaves(value: Any, path: Tuple[Any, ...] = ()) -> Iterator[Tuple[Any, ...]]:
    if isinstance(value, dict):
        for k, v in value.items():
            yield from leaves(v, path + (k,))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from leaves(v, path + (i,))
    else:
        yield path


def test_no_value_anywhere_makes_it_panic() -> None:
    """Every leaf of the example (and a second, timed vehicle) replaced by each nasty value:
    a plan or a ScenarioError, never a PanicException (a BaseException, so it would escape)."""
    base = example()
    second = copy.deepcopy(base["vehicles"][0])
    second["id"] = "uav2"
    second["goal"]["y"] = -100
    base["vehicles"].append(second)
    base["min_separation"] = 20
    outcomes = {"plan": 0, "error": 0}
    for path in list(leaves(base)):
        for value in NASTY:
            scenario = copy.deepcopy(base)
            at: Any = scenario
            for key in path[:-1]:
                at = at[key]
            at[path[-1]] = value
            try:
                veer.plan(scenario)
                veer.svg(scenario, construction=True)
                outcomes["plan"] += 1
            except veer.ScenarioError as e:
                assert e.message, path
                outcomes["error"] += 1
    assert outcomes["plan"] > 20 and outcomes["error"] > 200, outcomes
