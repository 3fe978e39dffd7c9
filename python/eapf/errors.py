"""The exceptions of ``eapf``: one class per typed error of the Rust core.

Every error the package raises derives from :class:`EapfError`. Bad input derives from
:class:`InputError` (a ``ValueError``) as well, numerical trouble from
:class:`NumericalError` (an ``ArithmeticError``), so callers can catch either family.
Errors raised from a core error carry ``kind`` (the core's variant name) and ``what``
(the input or computation it names, or ``None``).
"""

from __future__ import annotations

from typing import Optional

__all__ = [
    "EapfError",
    "InputError",
    "ShapeError",
    "DTypeError",
    "NonFiniteError",
    "OutOfRangeError",
    "ModelError",
    "NegativeMassError",
    "InertiaError",
    "CapacityExceededError",
    "NumericalError",
    "NotPositiveDefiniteError",
    "NumericalFailureError",
    "InfeasibleError",
    "InvalidStateError",
    "PlanningFailedError",
]


class EapfError(Exception):
    """Base class of every error raised by ``eapf``."""

    kind: Optional[str] = None
    what: Optional[str] = None


class InputError(EapfError, ValueError):
    """An argument was refused (wrong shape, type, NaN/inf, out of range)."""


class ShapeError(InputError):
    """An array has the wrong number of dimensions or the wrong length."""


class DTypeError(InputError, TypeError):
    """An argument is not convertible to an array of float64."""


class NonFiniteError(InputError):
    """An input (state, parameter or obstacle) holds NaN or infinity (core ``NonFinite``)."""


class OutOfRangeError(InputError):
    """A parameter is outside its documented range (core ``OutOfRange``)."""


class ModelError(InputError):
    """The model's inertial data are not those of a physical body."""


class NegativeMassError(ModelError):
    """A link mass is negative (core ``NegativeMass``; ``link`` is the 0-based link)."""

    link: Optional[int] = None


class InertiaError(ModelError):
    """A link inertia is not symmetric positive definite or breaks the triangle inequality
    (core ``InertiaNotPositiveDefinite``; ``link`` is the 0-based link)."""

    link: Optional[int] = None


class CapacityExceededError(EapfError):
    """A fixed-capacity container of the core is full (core ``CapacityExceeded``)."""


class NumericalError(EapfError, ArithmeticError):
    """A computation could not produce a finite result."""


class NotPositiveDefiniteError(NumericalError):
    """The mass matrix is not positive definite (core ``NotPositiveDefinite``)."""


class NumericalFailureError(NumericalError):
    """A non-finite value arose from finite inputs (core ``NumericalFailure``)."""


class InfeasibleError(EapfError):
    """The request cannot be satisfied, e.g. infeasible limits (core ``Infeasible``)."""


class InvalidStateError(EapfError, RuntimeError):
    """A function was called in a state that does not allow it (core ``InvalidState``)."""


class PlanningFailedError(EapfError):
    """The planner did not reach the goal, so nothing downstream (optimiser, closed loop)
    could run; ``outcome`` is the planner's :class:`eapf.Outcome`."""

    outcome = None
