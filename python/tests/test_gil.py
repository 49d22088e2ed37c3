"""Planning, figures and Dubins batches release the GIL: another Python thread keeps running
while they work (and, as a control, not while a C call that holds the GIL does)."""

from __future__ import annotations

import random
import threading
import time
from typing import Any, Callable, Dict, List, Tuple

import numpy as np
import pytest

import veer


def busy_sky(seed: int, count: int, uavs: int) -> Dict[str, Any]:
    """``uavs`` timed UAVs crossing a 2 km field of ``count`` seeded obstacles."""
    rng = random.Random(seed)
    vehicles = []
    for i in range(uavs):
        y = 100 + 1800 * i / uavs
        vehicles.append({"id": f"uav{i + 1}", "start": {"x": 0, "y": y, "heading": 0},
                         "goal": {"x": 2000, "y": 2000 - y, "heading": 0},
                         "turn_radius": 30, "speed": 20})
    obstacles: List[Dict[str, Any]] = []
    while len(obstacles) < count:
        x, y, r = round(rng.uniform(100, 1900)), round(rng.uniform(0, 2000)), round(rng.uniform(15, 50))
        ends = [v[e] for v in vehicles for e in ("start", "goal")]
        if all(((x - p["x"]) ** 2 + (y - p["y"]) ** 2) ** 0.5 > r + 80 for p in ends):
            obstacles.append({"id": f"o{len(obstacles) + 1}", "x": x, "y": y, "radius": r, "margin": 5})
    return {"vehicles": vehicles, "obstacles": obstacles}


def longest_pause(work: Callable[[], Any]) -> Tuple[float, float]:
    """Runs ``work`` in a thread while this one counts: how long it took, and the longest
    time this thread made no progress while it ran."""
    span: Dict[str, float] = {}
    done = threading.Event()

    def worker() -> None:
        span["start"] = time.perf_counter()
        work()
        span["end"] = time.perf_counter()
        done.set()

    stamps: List[float] = []
    thread = threading.Thread(target=worker)
    thread.start()
    while not done.is_set():
        stamps.append(time.perf_counter())
    thread.join()
    start, end = span["start"], span["end"]
    points = [start] + [s for s in stamps if start < s < end] + [end]
    return end - start, max(b - a for a, b in zip(points, points[1:]))


HEAVY = busy_sky(18, 200, 4)
HEAVY_TEXT = __import__("json").dumps(HEAVY)


def test_the_detector_sees_a_call_that_holds_the_gil() -> None:
    took, pause = longest_pause(lambda: sum(range(20_000_000)))
    assert took >= 0.05
    assert pause >= 0.8 * took, (took, pause)


@pytest.mark.parametrize("name", ["plan", "svg", "dubins"])
def test_the_gil_is_released_while_working(name: str) -> None:
    rng = np.random.default_rng(1)
    starts, goals = rng.uniform(-1e3, 1e3, (300_000, 3)), rng.uniform(-1e3, 1e3, (300_000, 3))
    work = {
        "plan": lambda: veer.plan_json(HEAVY_TEXT),
        "svg": lambda: veer.svg(HEAVY_TEXT),
        "dubins": lambda: veer.dubins(starts, goals, 30.0),
    }[name]
    took, pause = longest_pause(work)
    assert took >= 0.05, f"{name} took {took * 1e3:.0f} ms: too quick to tell; make it heavier"
    assert pause < 0.5 * took, f"no progress for {pause * 1e3:.0f} ms of {took * 1e3:.0f} ms"
