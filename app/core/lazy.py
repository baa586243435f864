"""Package attributes that load their module on first use (PEP 562 module ``__getattr__``).

A package's ``__init__`` that imports every submodule makes importing any one of them load all:
importing ``app.sheets.read`` in a reader process would bring the batched solver and numba with
it (about 110 MB resident) only because ``app/sheets/__init__.py`` names ``evaluate``.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable, Mapping
from typing import Any


def lazy_attributes(
    package: str, namespace: dict[str, Any], modules: Mapping[str, Iterable[str]]
) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``(__getattr__, __dir__)`` for ``package`` whose names live in submodules.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    namespace : dict
        The package's ``globals()``: a name is stored there once loaded, so the next lookup is an
        ordinary attribute.
    modules : mapping of str to iterable of str
        Relative module name (``".evaluate"``) -> the names it provides.

    Examples
    --------
    >>> space: dict[str, object] = {}
    >>> getattr_, dir_ = lazy_attributes("json", space, {".decoder": ["JSONDecodeError"]})
    >>> getattr_("JSONDecodeError").__name__, "JSONDecodeError" in space
    ('JSONDecodeError', True)
    """
    module_of = {name: module for module, names in modules.items() for name in names}

    def __getattr__(name: str) -> Any:
        module = module_of.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(module, package), name)
        namespace[name] = value
        return value

    def __dir__() -> list[str]:
        return sorted({*namespace, *module_of})

    return __getattr__, __dir__
