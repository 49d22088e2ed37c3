"""``veer.svg`` is ``veer svg``: the same figure, byte for byte, for every fixture and option."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Dict, List

import pytest

import veer
from conftest import EXAMPLE, Cli, fixture_id, scenario_fixtures


@pytest.mark.parametrize("path", scenario_fixtures(), ids=fixture_id)
def test_every_fixture_draws_as_the_cli_does(cli: Cli, path: Path) -> None:
    run = cli("svg", str(path))
    if run.code == 0:
        assert veer.svg(path) == run.stdout
        assert "<svg" in run.stdout
    else:
        with pytest.raises(veer.ScenarioError) as refused:
            veer.svg(path)
        assert run.stderr == f"veer: {path}: {refused.value.message}\n"


# (keyword arguments, the CLI's flags)
OPTIONS: List[Any] = [
    ({"direct": False}, ["--no-direct"]),
    ({"left": False, "right": False}, ["--no-left", "--no-right"]),
    ({"construction": True}, ["--construction"]),
    ({"width": 300, "height": 1200}, ["--width", "300", "--height", "1200"]),
    ({"view": (-100, -50.5, 500, 250)}, ["--view", "-100,-50.5,500,250"]),
    ({"construction": True, "direct": False, "view": [0, 0, 400, 100], "width": 1},
     ["--construction", "--no-direct", "--view", "0,0,400,100", "--width", "1"]),
]


@pytest.mark.parametrize("options, flags", OPTIONS, ids=[" ".join(f) for _, f in OPTIONS])
def test_options_are_the_clis_flags(cli: Cli, options: Dict[str, Any], flags: List[str]) -> None:
    run = cli("svg", str(EXAMPLE), *flags)
    assert run.code == 0, run.stderr
    assert veer.svg(EXAMPLE, **options) == run.stdout
    assert veer.svg(EXAMPLE) != run.stdout


def test_an_unknown_option_is_a_type_error_naming_it() -> None:
    with pytest.raises(TypeError, match="colour"):
        veer.svg(EXAMPLE, colour="red")  # type: ignore[call-arg]
    with pytest.raises(TypeError):
        veer.svg(EXAMPLE, True)  # type: ignore[misc]


@pytest.mark.parametrize(
    "options, error, says",
    [
        ({"width": 0}, ValueError, "width must be from 1 to 100000 px, got 0"),
        ({"height": 100_001}, ValueError, "height must be from 1 to 100000 px"),
        ({"width": -5}, ValueError, "width must be from 1 to 100000 px, got -5"),
        ({"view": (0, 0, 0, 10)}, ValueError, "view: "),
        ({"view": (0, 0, float("nan"), 10)}, ValueError, "four finite numbers"),
        ({"view": (0, 0, 10)}, ValueError, "view must be 4 numbers"),
        ({"view": ("a", 0, 1, 1)}, TypeError, "view: expected a number"),
        ({"width": 2.5}, TypeError, ""),
        ({"construction": "yes"}, TypeError, ""),
    ],
)
def test_bad_options_say_which(options: Dict[str, Any], error: type, says: str) -> None:
    with pytest.raises(error, match=says.replace("(", r"\(") or None):
        veer.svg(EXAMPLE, **options)
