"""The browser viewer's bundled files and its launcher (``swivel view``).

``static/`` is built from ``viewer/`` at the repository root by ``make viewer`` and committed, so installing
needs no node; swivel/service/viewer.py serves it at ``/viewer``, with the offline manual at ``/docs``, ``/redoc``.
"""

from pathlib import Path

STATIC = Path(__file__).parent / "static"

__all__ = ["STATIC"]
