"""The exceptions and warnings of trackride.

Every error trackride raises is a :class:`TrackrideError`. Refused input (a malformed or
impossible vehicle description, an unknown name, an option out of range) is an
:class:`InputError`, which is also a :class:`ValueError`; a computation that failed (a
frequency that cannot be solved, an integration that diverged) is a :class:`ComputationError`,
also a :class:`RuntimeError`; an output refused or not written is an :class:`OutputError`, also
an :class:`OSError`. Each carries the library's error ``kind`` and, where known, the ``file``,
``line`` and ``field`` it points at.
"""

from __future__ import annotations

from typing import Optional

__all__ = ["TrackrideError", "InputError", "ComputationError", "OutputError", "TrackrideWarning"]


class TrackrideError(Exception):
    """Any error of trackride."""

    def __init__(
        self,
        message: str,
        *,
        kind: Optional[str] = None,
        file: Optional[str] = None,
        line: Optional[int] = None,
        field: Optional[str] = None,
    ) -> None:
        super().__init__(message)
        self.message = message
        #: The library error's kind (``Vehicle``, ``FrequencyRequest``, ...).
        self.kind = kind
        #: The file the error is about (a vehicle or study file), if any.
        self.file = file
        #: The 1-based line in that file, if known.
        self.line = line
        #: The field path (``stations[2].wheel_mass_kg``) or argument name, if known.
        self.field = field

    def __reduce__(self):  # picklable across Dask workers
        return (_rebuild, (type(self), self.message, self.kind, self.file, self.line, self.field))


def _rebuild(cls, message, kind, file, line, field):
    return cls(message, kind=kind, file=file, line=line, field=field)


class InputError(TrackrideError, ValueError):
    """Refused input: the description, name, file, option or value named by ``field``."""


class ComputationError(TrackrideError, RuntimeError):
    """A computation that failed: never a result."""


class OutputError(TrackrideError, OSError):
    """An output refused (it would replace an input, it is not a regular file) or not written."""


class TrackrideWarning(UserWarning):
    """A plausibility warning: a value that is possible but likely a mistake."""
