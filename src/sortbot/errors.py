"""The root of every error sortbot raises on purpose, and the one way to say that an optional
extra is missing.

Each package keeps its own ``errors.py`` (``SceneError``, ``PlanningError``, ...); every class
there derives from :class:`SortbotError`, so a program embedding sortbot can catch them all at
once. (They also keep their ``ValueError`` / ``RuntimeError`` base, so older handlers still
work.)
"""

from __future__ import annotations

import importlib
from types import ModuleType


class SortbotError(Exception):
    """Something sortbot cannot do as asked; the message is one line for the user."""


class MissingExtraError(SortbotError, ImportError):
    """An optional extra (``pip install 'sortbot[EXTRA]'``) is not installed."""

    def __init__(self, extra: str, module: str, what: str = "this") -> None:
        super().__init__(missing_extra_message(extra, module, what), name=module)
        self.extra = extra


def missing_extra_message(extra: str, module: str, what: str = "this") -> str:
    """The one line that names a missing extra and how to install it.

    >>> missing_extra_message("sim", "pybullet", "the simulator")
    "the simulator needs the 'sim' extra (pybullet missing): pip install 'sortbot[sim]'"
    """
    return f"{what} needs the '{extra}' extra ({module} missing): pip install 'sortbot[{extra}]'"


#: The optional extra that installs each third-party module imported behind a guard (the top
#: package's import name), so that an ImportError met deep inside a part names the right one.
EXTRA_OF: dict[str, str] = {
    "numba": "perception",
    "scipy": "perception",
    "threadpoolctl": "perception",
    "pybullet": "sim",
    "pybullet_data": "sim",
    "can": "can",
    "canopen": "can",
    "cyclonedds": "dds",
    "mcap": "dds",
    "starlette": "web",
    "uvicorn": "web",
    "websockets": "web",
    "PIL": "web",
    "matplotlib": "plot",
}


def missing_extra(err: ImportError, what: str, extra: str) -> MissingExtraError:
    """The error for ``err``, met while importing a part that needs optional extras: the
    extra of the module that is missing (:data:`EXTRA_OF`), else ``extra``.

    >>> str(missing_extra(ImportError(name="numba.core"), "the whole loop", "sim"))
    "the whole loop needs the 'perception' extra (numba missing): pip install 'sortbot[perception]'"
    """
    module = (err.name or "").partition(".")[0]
    return MissingExtraError(EXTRA_OF.get(module, extra), module or extra, what)


def require(module: str, extra: str, what: str = "this") -> ModuleType:
    """Import ``module`` of the optional extra ``extra``, or raise :class:`MissingExtraError`."""
    try:
        return importlib.import_module(module)
    except ImportError as err:
        raise MissingExtraError(extra, err.name or module, what) from None
