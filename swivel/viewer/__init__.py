"""The browser viewer (``GET /viewer``) and the offline API manual (``/docs``, ``/redoc``), served from bundled files.

The front-end source is in ``viewer/`` at the repository root; ``make viewer`` bundles it into ``static/``.
"""

from swivel.viewer.routes import STATIC, install_viewer

__all__ = ["STATIC", "install_viewer"]
