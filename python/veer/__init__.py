"""veer: Dubins path planning round obstacles for fixed-wing UAVs.

The planning core of the ``veer`` CLI (one Rust crate, compiled into ``veer._veer``), so every
answer is the CLI's own:

- :func:`plan` / :func:`plan_json`: a scenario planned, the plan JSON ``veer plan`` prints;
- :func:`svg`: the figure ``veer svg`` writes;
- :func:`dubins`: the shortest Dubins path's length and word (``veer dubins``), one pair of
  poses or numpy arrays of them;
- :func:`sample`: poses every ``step`` metres along a plan's path (:func:`flown` picks the
  path a vehicle flies).

Units are the JSON formats' (docs/formats.md): metres, seconds, and headings in degrees
counter-clockwise from +x. A scenario is a ``dict`` (as ``json.load`` gives it), JSON text, or
a path to a JSON file. Bad input raises :class:`ScenarioError` (a ``ValueError`` naming the
field) for documents, ``ValueError`` or ``TypeError`` for other arguments. Planning, figures
and batches of Dubins paths release the GIL.
"""

from __future__ import annotations

import json
import numbers
import os
from typing import Any, Mapping, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

from . import _veer
from ._errors import ScenarioError

__all__ = [
    "ScenarioError",
    "WORDS",
    "dubins",
    "flown",
    "plan",
    "plan_json",
    "sample",
    "svg",
]
__version__ = "0.1.0"

#: A scenario: a dict of the scenario format, its JSON text, or the path of a JSON file.
Scenario = Union[Mapping[str, Any], str, bytes, "os.PathLike[str]"]
#: A pose ``(x, y, heading)``: metres, degrees counter-clockwise from +x.
PoseLike = Sequence[float]

#: The six Dubins words, in the library's tie-breaking order.
WORDS: Tuple[str, ...] = tuple(_veer.words())
_WORD_ARRAY = np.array(WORDS)


def _json_default(value: Any) -> Any:
    """numpy scalars and arrays as the plain numbers and lists JSON writes."""
    if isinstance(value, (np.generic, np.ndarray)):
        return value.tolist()
    raise TypeError(f"Object of type {type(value).__name__} is not JSON serializable")


def _document(value: Any, what: str) -> str:
    """The JSON text of a scenario or path given as a dict, text, or (scenarios) a file."""
    if isinstance(value, str):
        return value
    if isinstance(value, bytes):
        return value.decode("utf-8")
    if what == "scenario" and isinstance(value, os.PathLike):
        with open(value, encoding="utf-8") as f:
            return f.read()
    if isinstance(value, Mapping):
        # NaN and infinities are written as NaN/Infinity, which the planner refuses naming the
        # field, as it refuses 1e999 in a file.
        return json.dumps(value, default=_json_default)
    kinds = "a dict, JSON text or a path to a JSON file" if what == "scenario" else "a dict or JSON text"
    raise TypeError(f"{what} must be {kinds}, not {type(value).__name__}")


def plan_json(scenario: Scenario) -> str:
    """The plan of ``scenario`` as JSON text: exactly what ``veer plan`` prints, less its final
    newline.

    A dict is written with ``json.dumps`` first, so an error's line and column are those of
    that text. Raises :class:`ScenarioError` where ``veer plan`` fails, with its message.
    """
    return _veer.plan_json(_document(scenario, "scenario"))


def plan(scenario: Scenario) -> dict[str, Any]:
    """Plans ``scenario``: the plan JSON of ``veer plan`` (docs/formats.md, "Plan") as Python
    objects, one entry per vehicle in ``plan["vehicles"]``.

    A vehicle that cannot be planned gets an ``"error"`` entry, as in the CLI; a scenario that
    cannot be planned at all (malformed, out of range, arriving together impossible) raises
    :class:`ScenarioError` naming the field, e.g. ``vehicles[0].turn_radius``.
    """
    result: dict[str, Any] = json.loads(plan_json(scenario))
    return result


def svg(
    scenario: Scenario,
    *,
    direct: bool = True,
    left: bool = True,
    right: bool = True,
    construction: bool = False,
    view: Optional[Sequence[float]] = None,
    width: Optional[int] = None,
    height: Optional[int] = None,
) -> str:
    """The SVG figure ``veer svg`` writes for ``scenario`` (docs/formats.md, "Figures").

    The options are ``veer svg``'s: ``direct=False``, ``left=False``, ``right=False`` are
    ``--no-direct``, ``--no-left``, ``--no-right`` (the chosen path is always drawn);
    ``construction=True`` is ``--construction``; ``view=(x0, y0, x1, y1)`` the world rectangle
    shown (metres, lower-left then upper-right; default: fit the scene); ``width`` and ``height``
    the size in pixels, 1 to 100000 (default: ``veer svg``'s, 900 × 600). An unknown keyword is a ``TypeError`` naming it; a bad
    value a ``ValueError``; a bad scenario a :class:`ScenarioError`, as in :func:`plan`.
    """
    box = None
    if view is not None:
        numbers = [_number(v, "view") for v in view]
        if len(numbers) != 4:
            raise ValueError(f"view must be 4 numbers (x0, y0, x1, y1), got {len(numbers)}")
        box = (numbers[0], numbers[1], numbers[2], numbers[3])
    # The size only where given, so that the default is the CLI's own.
    size = {k: v for k, v in (("width", width), ("height", height)) if v is not None}
    return _veer.svg(
        _document(scenario, "scenario"),
        direct=direct,
        left=left,
        right=right,
        construction=construction,
        view=box,
        **size,
    )


def _number(value: Any, what: str) -> float:
    """A real number as a float; strings and other types are a TypeError naming ``what``."""
    if isinstance(value, numbers.Real):
        return float(value)
    raise TypeError(f"{what}: expected a number, got {type(value).__name__}")


def _pose(value: Any, what: str) -> Tuple[float, float, float]:
    """``(x, y, heading)`` as three floats."""
    parts = tuple(_number(v, what) for v in value)
    if len(parts) != 3:
        raise ValueError(f"{what} must be (x, y, heading), 3 numbers, got {len(parts)}")
    return (parts[0], parts[1], parts[2])


@overload
def dubins(start: PoseLike, goal: PoseLike, turn_radius: float) -> Tuple[float, str]: ...


# Vectorised: any one argument a numpy array.
@overload
def dubins(
    start: npt.NDArray[Any], goal: npt.ArrayLike, turn_radius: npt.ArrayLike
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.str_]]: ...


@overload
def dubins(
    start: npt.ArrayLike, goal: npt.NDArray[Any], turn_radius: npt.ArrayLike
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.str_]]: ...


@overload
def dubins(
    start: npt.ArrayLike, goal: npt.ArrayLike, turn_radius: npt.NDArray[Any]
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.str_]]: ...


def dubins(start: Any, goal: Any, turn_radius: Any) -> Any:
    """The shortest Dubins path from ``start`` to ``goal`` with minimum turn radius
    ``turn_radius`` (metres): its ``(length, word)``, as ``veer dubins`` prints them.

    Poses are ``(x, y, heading)``, heading in degrees counter-clockwise from +x; the word is one
    of :data:`WORDS` (``"LSL"``, …). ``dubins((0, 0, 0), (400, 100, 90), 50)`` is
    ``(432.0932069330186, "LSL")``.

    Vectorised: where any argument is a numpy array, ``start`` and ``goal`` are arrays of poses
    of shape ``(..., 3)`` and ``turn_radius`` a number or an array of shape ``(...)``,
    broadcast together to a batch shape ``B``; the result is ``(lengths, words)``, a float64
    array and a str array (``"<U3"``), both of shape ``B``, each element what the scalar call
    gives for that pair. The loop runs in Rust without the GIL.

    Raises ``ValueError`` for a non-finite number, a turn radius ≤ 0, or a distance that
    overflows relative to it (the vectorised form names the first bad pair's index).
    """
    if any(isinstance(a, np.ndarray) for a in (start, goal, turn_radius)):
        return _dubins_many(start, goal, turn_radius)
    length, word = _veer.dubins(
        _pose(start, "start"), _pose(goal, "goal"), _number(turn_radius, "turn_radius")
    )
    return (length, word)


def _dubins_many(
    start: Any, goal: Any, turn_radius: Any
) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.str_]]:
    starts = np.asarray(start, dtype=np.float64)
    goals = np.asarray(goal, dtype=np.float64)
    radii = np.asarray(turn_radius, dtype=np.float64)
    for name, a in (("start", starts), ("goal", goals)):
        if a.ndim == 0 or a.shape[-1] != 3:
            raise ValueError(f"{name} must be poses of shape (..., 3): x, y, heading; got shape {a.shape}")
    batch = np.broadcast_shapes(starts.shape[:-1], goals.shape[:-1], radii.shape)
    flat = [
        np.ascontiguousarray(np.broadcast_to(a, shape)).tobytes()
        for a, shape in ((starts, batch + (3,)), (goals, batch + (3,)), (radii, batch))
    ]
    lengths, codes = _veer.dubins_many(flat[0], flat[1], flat[2], list(batch))
    return (
        np.frombuffer(lengths, dtype=np.float64).reshape(batch),
        _WORD_ARRAY[np.frombuffer(codes, dtype=np.uint8)].reshape(batch),
    )


def flown(vehicle: Mapping[str, Any]) -> Optional[dict[str, Any]]:
    """The path a vehicle's plan flies: of an entry of ``plan["vehicles"]``, its
    ``stretch["path"]`` where the vehicles arrive together, else ``direct`` where it is chosen,
    else the candidate on the ``chosen`` side; ``None`` where it has no path (``error`` set).
    """
    stretch = vehicle.get("stretch")
    if stretch is not None:
        path: dict[str, Any] = stretch["path"]
        return path
    chosen = vehicle.get("chosen")
    if chosen is None:
        return None
    if chosen == "direct":
        direct: dict[str, Any] = vehicle["direct"]
        return direct
    for candidate in vehicle["candidates"]:
        if candidate["side"] == chosen:
            found: dict[str, Any] = candidate
            return found
    raise ValueError(f"the plan chooses {chosen!r} but has no candidate on that side")


def sample(path: Union[Mapping[str, Any], str], step: float) -> npt.NDArray[np.float64]:
    """Poses every ``step`` metres along ``path``: an ``(n, 3)`` float64 array of rows
    ``(x, y, heading)``, heading in degrees counter-clockwise from +x (in [0, 360)).

    ``path`` is a PATH or a CANDIDATE of a plan, as :func:`plan` returns it (or its JSON text):
    ``{"length", "word", "segments"}``, e.g. ``plan["vehicles"][0]["direct"]``, one of its
    ``candidates``, a ``stretch["path"]``, or :func:`flown` of the vehicle. Its geometry is read
    through the library's own types, arcs from ``center``, ``radius``, ``turn``, ``start`` and
    ``sweep_deg``, lines from ``start`` to ``end``; errors are :class:`ScenarioError` naming the
    field (``segments[1].radius``).

    Rows are at arc lengths 0, step, 2·step, … and at the end, both ends included: for a path
    of length L, ``floor(L / step) + 1`` rows, plus one for the end where ``step`` does not
    divide L. ``step`` must be positive and finite (``ValueError``), and give at most 10⁷ rows.
    """
    raw = _veer.sample(_document(path, "path"), _number(step, "step"))
    return np.frombuffer(raw, dtype=np.float64).reshape(-1, 3)
