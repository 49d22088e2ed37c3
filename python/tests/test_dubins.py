"""``veer.dubins``: the length and word ``veer dubins`` prints, one pair or numpy arrays of them
(the vectorised call equal, bit for bit, to the scalar one)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import veer
from conftest import FIXTURES, Cli


def test_the_example_pair() -> None:
    length, word = veer.dubins((0, 0, 0), (400, 100, 90), 50)
    assert word == "LSL"
    assert length == 432.0932069330186  # as `veer dubins` prints it (docs/formats.md)
    assert veer.dubins([1.5, -2, 45], (1.5, -2, 45), 3.0) == (0.0, "LSL")


def test_scalar_is_the_cli(cli: Cli) -> None:
    rng = np.random.default_rng(7)
    pairs = []
    for _ in range(200):
        start = (rng.uniform(-500, 500), rng.uniform(-500, 500), rng.uniform(-360, 720))
        goal = (rng.uniform(-500, 500), rng.uniform(-500, 500), rng.uniform(-360, 720))
        pairs.append((start, goal, rng.uniform(0.5, 200)))
    lines = "".join(" ".join(repr(float(v)) for v in (*s, *g, r)) + "\n" for s, g, r in pairs)
    run = cli("dubins", stdin=lines)
    assert run.code == 0, run.stderr
    printed = run.stdout.splitlines()
    assert len(printed) == len(pairs)
    for (start, goal, rho), line in zip(pairs, printed):
        length, word = line.split()
        assert veer.dubins(start, goal, rho) == (float(length), word)


def test_the_oracle_cases() -> None:
    """tests/fixtures/dubins_cases.json: lengths from an independent implementation."""
    cases = json.loads((FIXTURES / "dubins_cases.json").read_text())
    assert len(cases) >= 10
    for case in cases:
        length, word = veer.dubins(case["start"], case["goal"], case["rho"])
        assert length == pytest.approx(case["length"], rel=1e-9, abs=1e-9)
        if not case["tie"]:
            assert word == case["word"]


def random_poses(rng: np.random.Generator, n: int) -> np.ndarray:
    poses = np.empty((n, 3))
    poses[:, :2] = rng.uniform(-1000, 1000, (n, 2))
    poses[:, 2] = rng.uniform(-180, 540, n)
    return poses


def test_vectorised_equals_scalar_on_ten_thousand_random_pairs() -> None:
    rng = np.random.default_rng(18)
    n = 10_000
    starts, goals = random_poses(rng, n), random_poses(rng, n)
    # Near-coincident and aligned pairs too, where the words tie or degenerate.
    goals[:500] = starts[:500] + rng.normal(0, 1e-6, (500, 3))
    goals[500:1000, 2] = starts[500:1000, 2]
    radii = rng.uniform(1, 300, n)
    lengths, words = veer.dubins(starts, goals, radii)
    assert lengths.shape == (n,) and lengths.dtype == np.float64
    assert words.shape == (n,) and words.dtype.kind == "U"
    for i in range(n):
        assert (lengths[i], words[i]) == veer.dubins(tuple(starts[i]), tuple(goals[i]), float(radii[i])), i
    assert set(words) == set(veer.WORDS), "all six words occur"
    # One radius for all pairs: the same as giving it per pair.
    same_rho, same_words = veer.dubins(starts, goals, 50.0)
    each_rho, each_words = veer.dubins(starts, goals, np.full(n, 50.0))
    assert np.array_equal(same_rho, each_rho) and np.array_equal(same_words, each_words)


def test_arrays_broadcast_and_keep_their_batch_shape() -> None:
    rng = np.random.default_rng(3)
    goals = random_poses(rng, 12).reshape(3, 4, 3)
    start = np.array([0.0, 0.0, 90.0])
    lengths, words = veer.dubins(start, goals, 25.0)
    assert lengths.shape == (3, 4) and words.shape == (3, 4)
    for i in range(3):
        for j in range(4):
            assert (lengths[i, j], words[i, j]) == veer.dubins((0, 0, 90), tuple(goals[i, j]), 25.0)
    # Lists of poses count as arrays once one argument is an array.
    lengths, _ = veer.dubins([[0, 0, 0], [0, 0, 180]], np.array([400, 100, 90]), 50)
    assert lengths.shape == (2,)
    assert lengths[0] == veer.dubins((0, 0, 0), (400, 100, 90), 50)[0]
    # No pairs, no work.
    lengths, words = veer.dubins(np.empty((0, 3)), np.empty((0, 3)), 1.0)
    assert lengths.shape == (0,) and words.shape == (0,)


@pytest.mark.parametrize(
    "start, goal, rho, says",
    [
        ((0, 0, 0), (1, 1, 90), -2, "turn radius must be greater than 0, got -2"),
        ((0, 0, 0), (1, 1, 90), 0, "turn radius must be greater than 0"),
        ((0, 0, math.nan), (1, 1, 90), 1, "start.heading must be a finite number, got NaN"),
        ((0, 0, 0), (1, math.inf, 90), 1, "goal.y must be a finite number"),
        ((0, 0, 0), (1e308, 0, 0), 1e-300, "distance / turn radius"),
    ],
)
def test_bad_numbers_are_value_errors(start: tuple, goal: tuple, rho: float, says: str) -> None:
    with pytest.raises(ValueError, match=says.replace("(", r"\(")):
        veer.dubins(start, goal, rho)


def test_bad_pairs_in_a_batch_are_named_by_index() -> None:
    starts = np.zeros((10, 3))
    goals = np.ones((10, 3))
    radii = np.ones(10)
    radii[7] = -1
    with pytest.raises(ValueError, match=r"^\[7\]: turn radius must be greater than 0, got -1$"):
        veer.dubins(starts, goals, radii)
    goals = goals.reshape(2, 5, 3).copy()
    goals[1, 2, 2] = np.nan
    with pytest.raises(ValueError, match=r"^\[1, 2\]: goal.heading must be a finite number"):
        veer.dubins(starts.reshape(2, 5, 3), goals, 1.0)
    # One pair as arrays: no index to name.
    with pytest.raises(ValueError, match=r"^turn radius must be greater than 0, got 0$"):
        veer.dubins(np.zeros(3), np.ones(3), 0.0)


def test_bad_shapes_and_types() -> None:
    with pytest.raises(ValueError, match=r"start must be \(x, y, heading\), 3 numbers, got 2"):
        veer.dubins((0, 0), (1, 1, 0), 1)
    with pytest.raises(TypeError, match="goal: expected a number, got str"):
        veer.dubins((0, 0, 0), ("1", 1, 0), 1)
    with pytest.raises(TypeError):
        veer.dubins((0, 0, 0), (1, 1, 0), None)  # type: ignore[call-overload]
    with pytest.raises(ValueError, match=r"start must be poses of shape \(\.\.\., 3\)"):
        veer.dubins(np.zeros((4, 2)), np.zeros((4, 3)), 1.0)
    with pytest.raises(ValueError, match="shape mismatch|broadcast"):
        veer.dubins(np.zeros((4, 3)), np.zeros((5, 3)), 1.0)
