"""Where numba caches the compiled kernels: keyed by the kernels' content, not by the checkout's path.

Two rules, both about content:

- The cache directory is keyed by a hash of *all* kernel sources. numba invalidates a cached function only when
  its own file changes, so an edited helper in another kernel module would leave callers running stale machine
  code; keying the directory on every kernel file makes any change recompile everything.
- Inside it, swivel's kernels are located by :class:`ContentCacheLocator` (registered in numba's list of cache
  locators the moment ``numba.core.caching`` is imported): the cache path is the file's path *inside the
  package* (``swivel/kinematics``), and the source stamp is the file's SHA-256. numba's own locators put each
  file's entries in a sub-directory named after a hash of its absolute directory, so a new checkout, worktree
  or install path compiled every kernel again (minutes); with this locator a copy of the same sources, wherever
  it lives and whatever its mtimes, loads the same compiled kernels.

``swivel/__init__.py`` imports this module first. It does not import numba itself (that costs most of a second
of start-up): an import hook registers the locator when numba loads, or at once if numba is already loaded.
"""

from __future__ import annotations

import hashlib
import importlib.abc
import importlib.machinery
import os
import sys
from pathlib import Path
from types import ModuleType
from typing import Any

_PACKAGE = Path(__file__).resolve().parent
_KERNELS = (
    "kinematics/angles.py",  # compiled angle helpers, inlined into the kernels
    "kinematics/rotations.py",  # Rodrigues' formula, compiled in kinematics/kernels.py
    "kinematics/kernels.py",
    "kinematics/rotation_kernel.py",
    "solvers/closed_form_kernel.py",
    "solvers/redundancy_kernel.py",
    "solvers/coupled_kernel.py",
    "solvers/wrist_kernel.py",
    "solvers/branch_kernel.py",
    "solvers/interval_kernel.py",
    "solvers/brent_kernel.py",
    "solvers/margin_kernel.py",
    "solvers/optimise_kernel.py",
    "trajectories/sampling_kernel.py",
    "solvers/numeric/newton_kernel.py",
)
_CACHING = "numba.core.caching"


def _cache_dir() -> str:
    digest = hashlib.sha256()
    for name in _KERNELS:
        digest.update((_PACKAGE / name).read_bytes())
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "swivel"
    return str(base / f"numba-{digest.hexdigest()[:16]}")


CACHE_DIR = _cache_dir()


def _file_digest(path: str) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _locator_class(caching: ModuleType) -> type:
    """numba's locator interface (``_CacheLocator``), implemented for files inside this package."""

    class ContentCacheLocator(caching._CacheLocator):  # type: ignore[misc, name-defined]
        """Cache path relative to the package, source stamp = SHA-256 of the file's content."""

        def __init__(self, py_func: Any, py_file: str, inside: Path) -> None:
            self._py_file = py_file
            self._lineno = py_func.__code__.co_firstlineno
            self._cache_path = str(Path(CACHE_DIR, _PACKAGE.name, inside.parent))
            self._stamp = _file_digest(py_file)

        def get_cache_path(self) -> str:
            return self._cache_path

        def get_source_stamp(self) -> str:
            return self._stamp

        def get_disambiguator(self) -> str:
            return str(self._lineno)

        @classmethod
        def from_function(cls, py_func: Any, py_file: str) -> ContentCacheLocator | None:
            try:
                inside = Path(py_file).resolve().relative_to(_PACKAGE)
            except (OSError, ValueError):
                return None  # not one of swivel's files: numba's own locators decide
            locator = cls(py_func, py_file, inside)
            try:
                locator.ensure_cache_path()
            except OSError:
                return None  # an unwritable cache: numba's own locators decide
            return locator

    return ContentCacheLocator


def _register(caching: ModuleType) -> None:
    """Put the content locator first in numba's list (``CacheImpl``, ``_CacheImpl`` before numba 0.61)."""
    impl = getattr(caching, "CacheImpl", None) or caching._CacheImpl
    if not any(cls.__name__ == "ContentCacheLocator" for cls in impl._locator_classes):
        impl._locator_classes = [_locator_class(caching), *impl._locator_classes]


class _RegisterWhenLoaded(importlib.abc.MetaPathFinder):
    """Finds nothing itself; wraps the loader of ``numba.core.caching`` so that the locator is registered
    right after that module runs (before any kernel module is decorated)."""

    def find_spec(self, name: str, path: Any = None, target: Any = None) -> importlib.machinery.ModuleSpec | None:
        if name != _CACHING:
            return None
        sys.meta_path.remove(self)
        spec = importlib.machinery.PathFinder.find_spec(name, path)
        if spec is None or spec.loader is None:
            return spec
        loader = spec.loader
        run = loader.exec_module

        def exec_module(module: ModuleType) -> None:
            run(module)
            _register(module)

        loader.exec_module = exec_module  # type: ignore[method-assign]
        return spec


if _CACHING in sys.modules:
    _register(sys.modules[_CACHING])
elif not any(isinstance(finder, _RegisterWhenLoaded) for finder in sys.meta_path):
    sys.meta_path.insert(0, _RegisterWhenLoaded())
# numba's own locators (other libraries' functions, or an unwritable cache) use the same directory.
os.environ.setdefault("NUMBA_CACHE_DIR", CACHE_DIR)
