"""The package's exceptions: one base, :class:`SolarsailError`, and each kind also a subclass of
the built-in exception that fits it, so ``except ValueError`` keeps working.

The native module imports these classes (``pyo3::import_exception!``) and raises them; they
are defined here because an exception with two built-in bases is plain Python but awkward in
the binding.
"""

from __future__ import annotations

__all__ = [
    "SolarsailError",
    "InvalidInputError",
    "ModelValidityError",
    "MeshFileError",
    "NumericalError",
]


class SolarsailError(Exception):
    """Base class of every exception raised by solarsail."""

    __module__ = "solarsail"


class InvalidInputError(SolarsailError, ValueError):
    """An argument is outside its accepted range; the message names it and the range."""

    __module__ = "solarsail"


class ModelValidityError(SolarsailError, ValueError):
    """The tensor model is not valid for this Sun direction (a facet is back-lit), or the
    requested facet-sum fallback is unavailable."""

    __module__ = "solarsail"


class MeshFileError(SolarsailError, ValueError, OSError):
    """A mesh file could not be read or parsed."""

    __module__ = "solarsail"


class NumericalError(SolarsailError, RuntimeError):
    """A numerical routine failed."""

    __module__ = "solarsail"
