"""Stubs of the native module (python/src/lib.rs); the public API is in veer/__init__.py."""

from typing import List, Optional, Tuple

def plan_json(scenario: str) -> str:
    """The plan JSON ``veer plan`` prints for the scenario JSON ``scenario`` (no final newline)."""

def svg(
    scenario: str,
    *,
    direct: bool = True,
    left: bool = True,
    right: bool = True,
    construction: bool = False,
    view: Optional[Tuple[float, float, float, float]] = None,
    width: int = 900,
    height: int = 600,
) -> str:
    """The SVG figure ``veer svg`` writes for the scenario JSON ``scenario``."""

def dubins(
    start: Tuple[float, float, float], goal: Tuple[float, float, float], turn_radius: float
) -> Tuple[float, str]:
    """The shortest Dubins path's length and word (headings in degrees)."""

def words() -> List[str]:
    """The six Dubins words, in the order of :func:`dubins_many`'s codes."""

def dubins_many(
    starts: bytes, goals: bytes, radii: bytes, shape: List[int]
) -> Tuple[bytearray, bytearray]:
    """n pairs as native f64 bytes (poses x, y, heading; radii) → n lengths (f64 bytes), n word codes (u8)."""

def sample(path: str, step: float) -> bytearray:
    """Poses every ``step`` metres along the PATH or CANDIDATE JSON ``path``, as native f64 triples."""
