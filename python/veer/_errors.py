"""veer's exception: a document (scenario or path) that cannot be read or planned."""

from __future__ import annotations

from typing import Optional


class ScenarioError(ValueError):
    """A scenario, or a plan's path, that cannot be read or planned.

    ``message`` is exactly what ``veer plan`` prints for the same input after the file's name,
    e.g. ``"vehicles[0].turn_radius: must be greater than 0, got -5"``; ``field`` is the path
    of the field it names (``"vehicles[0].turn_radius"``), or ``None`` where the error is about
    the document as a whole (not JSON at all, say). ``str(error)`` is ``message``.
    """

    message: str
    field: Optional[str]

    def __init__(self, message: str, field: Optional[str] = None) -> None:
        super().__init__(message)
        self.message = message
        self.field = field

    def __reduce__(self):  # type: ignore[no-untyped-def]
        # Pickled (multiprocessing) with its field, not only the message ``args`` holds.
        return (type(self), (self.message, self.field))
