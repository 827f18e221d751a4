"""Routes of the viewer page, its assets and the offline manual (Swagger UI and ReDoc from bundled files).

With ``SWIVEL_API_KEYS`` set the viewer needs a key like ``/v1``: as ``Authorization: Bearer <key>`` or as the
``swivel_key`` cookie (path ``/viewer``) that the key prompt sets; without one, ``/viewer`` answers 401 with
that prompt (a small self-contained page). The page then sends the key as a Bearer header on every API call.
The manual stays open, as the README says.
"""

from __future__ import annotations

import html
from pathlib import Path
from urllib.parse import unquote

from fastapi import FastAPI, HTTPException, Request
from fastapi.openapi.docs import get_redoc_html, get_swagger_ui_html
from fastapi.responses import FileResponse, HTMLResponse, Response

from swivel.service.auth import CHALLENGE, bearer_token, key_matches
from swivel.viewer import STATIC
from swivel.viewer.routes import router as viewer_api

KEY_COOKIE = "swivel_key"
#: Swagger UI's validator badge would call validator.swagger.io; the manual must work offline.
SWAGGER_PARAMETERS = {"validatorUrl": None}
_MEDIA_TYPES = {
    ".js": "text/javascript",
    ".css": "text/css",
    ".png": "image/png",
    ".json": "application/json",
    ".txt": "text/plain; charset=utf-8",
}


def _asset(folder: Path, name: str) -> FileResponse:
    path = (folder / name).resolve()
    if not path.is_file() or folder.resolve() not in path.parents or path.suffix not in _MEDIA_TYPES:
        raise HTTPException(404, f"no asset {name!r}")
    return FileResponse(path, media_type=_MEDIA_TYPES[path.suffix], headers={"cache-control": "no-cache"})


def viewer_key_ok(request: Request) -> bool:
    """Whether the request may see the viewer: no keys configured, or a valid Bearer header or key cookie."""
    keys = tuple(key.encode() for key in request.app.state.settings.api_key_list)
    if not keys:
        return True
    token = bearer_token(request.scope)
    if token is None and KEY_COOKIE in request.cookies:
        token = unquote(request.cookies[KEY_COOKIE]).encode()
    return token is not None and key_matches(token, keys)


def _base_href(request: Request) -> str:
    return html.escape(request.scope.get("root_path", "") + "/", quote=True)


def key_prompt(request: Request) -> HTMLResponse:
    """The 401 page: asks for the key, keeps it for this tab (sessionStorage) and as a cookie, reloads."""
    wrong = KEY_COOKIE in request.cookies or bearer_token(request.scope) is not None
    page = (STATIC / "key.html").read_text()
    page = page.replace("{{base}}", _base_href(request))
    page = page.replace("{{message}}", "That key is not valid." if wrong else "This server needs an API key.")
    return HTMLResponse(page, status_code=401, headers={"www-authenticate": CHALLENGE})


def viewer_page(request: Request) -> Response:
    if not viewer_key_ok(request):
        return key_prompt(request)
    page = (STATIC / "index.html").read_text().replace("{{base}}", _base_href(request))
    return HTMLResponse(page, headers={"cache-control": "no-cache"})


def viewer_asset(name: str, request: Request) -> Response:
    if not viewer_key_ok(request):
        return key_prompt(request)
    return _asset(STATIC, name)


def docs_asset(name: str) -> FileResponse:
    return _asset(STATIC / "docs", name)


def install_viewer(app: FastAPI) -> None:
    """Add /viewer, its assets, its API route and the offline /docs and /redoc (create the app with
    docs_url=redoc_url=None)."""
    app.include_router(viewer_api)  # POST /v1/viewer/phi-grid
    openapi_url = app.openapi_url or "/openapi.json"

    def swagger(request: Request) -> HTMLResponse:
        root = request.scope.get("root_path", "")
        return get_swagger_ui_html(
            openapi_url=root + openapi_url,
            title=f"{app.title} - manual",
            swagger_js_url=f"{root}/docs/assets/swagger-ui-bundle.js",
            swagger_css_url=f"{root}/docs/assets/swagger-ui.css",
            swagger_favicon_url=f"{root}/docs/assets/favicon-32x32.png",
            swagger_ui_parameters=SWAGGER_PARAMETERS,
        )

    def redoc(request: Request) -> HTMLResponse:
        root = request.scope.get("root_path", "")
        return get_redoc_html(
            openapi_url=root + openapi_url,
            title=f"{app.title} - manual",
            redoc_js_url=f"{root}/docs/assets/redoc.standalone.js",
            redoc_favicon_url=f"{root}/docs/assets/favicon-32x32.png",
            with_google_fonts=False,
        )

    for path, endpoint in (
        ("/viewer", viewer_page),
        ("/viewer/assets/{name:path}", viewer_asset),
        ("/docs", swagger),
        ("/redoc", redoc),
        ("/docs/assets/{name:path}", docs_asset),
    ):
        app.add_api_route(path, endpoint, methods=["GET"], include_in_schema=False)
