"""``veer.sample``: poses along a plan's path, both ends included, ``step`` apart along it;
``veer.flown``: the path a vehicle flies."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, Dict, Iterator, List, Tuple

import numpy as np
import pytest

import veer
from conftest import EXAMPLE, fixture_id, scenario_fixtures

STEP = 7.3  # metres: divides none of the fixtures' path lengths


def planned() -> Iterator[Tuple[Path, Dict[str, Any], Dict[str, Any]]]:
    for path in scenario_fixtures():
        try:
            yield path, json.loads(path.read_text()), veer.plan(path)
        except veer.ScenarioError:
            continue


def paths_of(entry: Dict[str, Any]) -> List[Dict[str, Any]]:
    """Every PATH and CANDIDATE of one vehicle's plan."""
    found = [entry["direct"]] if entry["direct"] else []
    found += entry["candidates"]
    if "stretch" in entry:
        found.append(entry["stretch"]["path"])
    return found


def turn_between(a: float, b: float) -> float:
    """|a − b| in degrees, modulo 360."""
    d = (a - b) % 360.0
    return min(d, 360.0 - d)


def smallest_radius(path: Dict[str, Any]) -> float:
    radii = [s["radius"] for s in path["segments"] if s["kind"] == "arc"]
    return min(radii, default=math.inf)


@pytest.mark.parametrize("file", [p for p, _, _ in planned()], ids=fixture_id)
def test_samples_run_from_start_to_goal_step_apart(file: Path) -> None:
    scenario, plan = json.loads(file.read_text()), veer.plan(file)
    checked = 0
    for vehicle, entry in zip(scenario["vehicles"], plan["vehicles"]):
        start, goal = vehicle["start"], vehicle["goal"]
        for path in paths_of(entry):
            poses = veer.sample(path, STEP)
            assert poses.dtype == np.float64 and poses.ndim == 2 and poses.shape[1] == 3
            length = path["length"]
            # Rows at 0, step, 2·step, … and the end: floor(L / step) + 1, plus the end.
            whole = math.floor(length / STEP)
            assert len(poses) == whole + 1 + (whole * STEP < length)
            first, last = poses[0], poses[-1]
            assert math.dist(first[:2], (start["x"], start["y"])) < 1e-9
            assert turn_between(first[2], start["heading"]) < 1e-9
            assert math.dist(last[:2], (goal["x"], goal["y"])) < 1e-6
            assert turn_between(last[2], goal["heading"]) < 1e-6
            assert np.all((0 <= poses[:, 2]) & (poses[:, 2] < 360))
            # Consecutive rows are `step` apart along the path: the chord is at most the arc,
            # and at least the chord of a turn at the path's tightest radius (Schur).
            gaps = np.hypot(*np.diff(poses[:, :2], axis=0).T)
            rho = smallest_radius(path)
            least = STEP if rho == math.inf else 2 * rho * math.sin(min(STEP / (2 * rho), math.pi / 2))
            assert np.all(gaps[:-1] <= STEP + 1e-9)
            assert np.all(gaps[:-1] >= least - 1e-9)
            # The last gap is the remainder L − floor(L / step)·step (or a whole step).
            rest = length - (len(poses) - 2) * STEP
            assert gaps[-1] <= rest + 1e-9
            # Headings follow the chords: each within the turn of one step of its chord.
            chords = np.degrees(np.arctan2(*np.diff(poses[:, 1::-1], axis=0).T))
            turn = math.degrees(STEP / rho) if rho < math.inf else 0.0
            for h, c in zip(poses[:-1, 2], chords):
                assert turn_between(h, c) <= turn + 1e-6
            checked += 1
    assert checked >= 1


def test_samples_of_a_line_are_exactly_step_apart() -> None:
    line = {"length": 10.0, "word": "S", "segments": [
        {"kind": "line", "start": [0.0, 0.0], "end": [10.0, 0.0], "length": 10.0}]}
    poses = veer.sample(line, 4.0)
    assert poses.tolist() == [[0, 0, 0], [4, 0, 0], [8, 0, 0], [10, 0, 0]]
    assert veer.sample(line, 5.0).tolist() == [[0, 0, 0], [5, 0, 0], [10, 0, 0]]
    assert veer.sample(line, 100.0).tolist() == [[0, 0, 0], [10, 0, 0]]
    # Text is read as the dict is; a line west is heading 180.
    west = json.dumps(line).replace("[10.0, 0.0]", "[-10.0, 0.0]")
    assert veer.sample(west, 5.0)[:, 2].tolist() == [180, 180, 180]


def test_samples_of_a_quarter_turn_lie_on_its_circle() -> None:
    arc = {"length": 50 * math.pi / 2, "word": "L", "segments": [
        {"kind": "arc", "center": [0.0, 50.0], "radius": 50.0, "turn": "L", "start": [0.0, 0.0],
         "end": [50.0, 50.0], "sweep_deg": 90.0, "length": 50 * math.pi / 2}]}
    poses = veer.sample(arc, 1.0)
    assert len(poses) == 80
    assert np.allclose(np.hypot(poses[:, 0], poses[:, 1] - 50), 50, atol=1e-12)
    assert np.allclose(poses[:, 2], np.degrees(np.arange(79).tolist() + [78.53981633974483]) / 50, atol=1e-9)
    assert np.allclose(poses[-1], [50, 50, 90], atol=1e-12)


def test_flown_is_the_path_the_vehicle_flies() -> None:
    kinds = set()
    for _, scenario, plan in planned():
        for vehicle, entry in zip(scenario["vehicles"], plan["vehicles"]):
            path = veer.flown(entry)
            if entry["error"] is not None:
                assert path is None
                kinds.add("none")
                continue
            assert path is not None
            if "stretch" in entry:
                assert path is entry["stretch"]["path"]
                kinds.add("stretch")
            elif entry["chosen"] == "direct":
                assert path is entry["direct"]
                kinds.add("direct")
            else:
                assert path["side"] == entry["chosen"]
                kinds.add("candidate")
            if entry.get("arrival_time") is not None and vehicle.get("speed"):
                speed = entry["stretch"]["speed"] if "stretch" in entry else vehicle["speed"]
                assert path["length"] / speed == pytest.approx(entry["arrival_time"], rel=1e-12)
            end = veer.sample(path, 1e9)[-1]
            assert math.dist(end[:2], (vehicle["goal"]["x"], vehicle["goal"]["y"])) < 1e-6
    assert kinds == {"none", "stretch", "direct", "candidate"}


BAD_PATHS = [
    ({"length": 1, "word": "S"}, None, "missing field `segments`"),
    ({"length": 1, "word": "", "segments": []}, "segments", "at least one segment"),
    ({"length": 1, "word": "S", "segments": [{"kind": "line", "start": [0, 0]}]}, "segments[0]", "missing field `end`"),
    ({"length": 1, "word": "S", "segments": [{"kind": "spiral", "start": [0, 0]}]}, "segments[0].kind", "unknown variant `spiral`"),
    ({"length": 1, "word": "S", "segments": [{"kind": "line", "start": [0, "a"], "end": [1, 1]}]},
     "segments[0].start[1]", "invalid type: string"),
    ({"length": 1, "word": "L", "segments": [{"kind": "arc", "center": [0, 1], "radius": -1, "turn": "L",
      "start": [0, 0], "end": [1, 1], "sweep_deg": 90, "length": 1}]}, "segments[0].radius", "greater than 0"),
    ({"length": 1, "word": "S", "segments": [{"kind": "line", "start": [0, math.nan], "end": [1, 1]}]},
     "segments[0].start[1]", "expected value"),
    ({"method": "speed", "path": {}}, "method", "unknown field `method`"),
    ("not json", None, "expected ident"),
]


@pytest.mark.parametrize("path, field, says", BAD_PATHS, ids=[b[2] for b in BAD_PATHS])
def test_bad_paths_name_the_field(path: Any, field: Any, says: str) -> None:
    with pytest.raises(veer.ScenarioError) as raised:
        veer.sample(path, 1.0)
    assert raised.value.field == field
    assert says in raised.value.message


def test_bad_steps_are_value_errors() -> None:
    path = veer.flown(veer.plan(EXAMPLE)["vehicles"][0])
    assert path is not None
    for step, says in [(0, "step must be greater than 0, got 0"), (-1, "greater than 0"),
                       (math.nan, "must be a finite number"), (math.inf, "must be a finite number"),
                       (1e-6, "more than 10000000 poses")]:
        with pytest.raises(ValueError, match=says):
            veer.sample(path, step)
    with pytest.raises(TypeError, match="step: expected a number, got str"):
        veer.sample(path, "5")  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="path must be a dict or JSON text"):
        veer.sample(Path("path.json"), 1.0)  # type: ignore[arg-type]
