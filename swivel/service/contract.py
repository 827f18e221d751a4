"""The OpenAPI document as a contract: every operation lists the problem answers it can give.

Route modules declare their own errors (404 unknown model, 422 kinds); this adds the ones the service layer
gives everywhere (body cap, auth, deadline, malformed JSON) and serves every error as application/problem+json
with the ``Problem`` schema, so new routers get them without repeating them.
"""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI

from swivel.api.problems import KINDS, PROBLEM_MEDIA_TYPE
from swivel.api.work import BODY_MODELS

_PROBLEM_REF = {"$ref": "#/components/schemas/Problem"}
_MARK = "x-swivel-contract"


def _describe(*slugs: str) -> str:
    return "; ".join(f"`{KINDS[s].type}`: {KINDS[s].title.lower()}" for s in slugs)


def _problem(description: str) -> dict[str, Any]:
    return {"description": description, "content": {PROBLEM_MEDIA_TYPE: {"schema": _PROBLEM_REF}}}


def _add(responses: dict[str, Any], status: int, description: str) -> None:
    key = str(status)
    if key not in responses:
        responses[key] = _problem(description)


def shape_contract(spec: dict[str, Any]) -> dict[str, Any]:
    """Add the shared error responses to every operation and make every error body a problem (in place)."""
    for path, operations in spec.get("paths", {}).items():
        for operation in operations.values():
            responses: dict[str, Any] = operation.setdefault("responses", {})
            has_body = "requestBody" in operation
            has_params = bool(operation.get("parameters"))
            if has_body:
                _add(responses, 400, _describe("malformed-json"))
                _add(responses, 413, _describe("too-large") + " (body over SWIVEL_MAX_BODY_BYTES, or a count cap)")
                _add(responses, 415, _describe("unsupported-media-type"))
            if has_body or has_params:
                _add(responses, 422, _describe("validation"))
            if "{" in path:
                _add(responses, 404, "no such resource")
            if path.startswith("/v1/"):
                _add(responses, 401, _describe("unauthorised") + " (only when SWIVEL_API_KEYS is set)")
                operation.setdefault("security", [{"bearer": []}, {}])
            _add(responses, 504, _describe("deadline"))
            for status, response in responses.items():
                if status[0] in "45":
                    description = response.get("description") or KINDS["validation"].title
                    if status == "422" and description == "Validation Error":
                        description = _describe("validation", "invalid-model", "not-srs")
                    responses[status] = _problem(description)
    components = spec.setdefault("components", {})
    schemas = components.setdefault("schemas", {})
    for name, model in BODY_MODELS.items():  # bodies parsed off the event loop (swivel.api.work.json_body)
        schema = model.model_json_schema(ref_template="#/components/schemas/{model}")
        for sub_name, sub_schema in schema.pop("$defs", {}).items():
            schemas.setdefault(sub_name, sub_schema)
        schemas.setdefault(name, schema)
    for unused in ("HTTPValidationError", "ValidationError"):
        schemas.pop(unused, None)
    components.setdefault("securitySchemes", {})["bearer"] = {
        "type": "http",
        "scheme": "bearer",
        "description": "An API key from SWIVEL_API_KEYS; needed only when the server sets that variable.",
    }
    spec[_MARK] = True
    return spec


def install_contract(app: FastAPI) -> None:
    """Shape the document FastAPI generates (it regenerates it when routes change; we shape each new one)."""
    generate = app.openapi

    def openapi() -> dict[str, Any]:
        spec = generate()
        return spec if spec.get(_MARK) else shape_contract(spec)

    app.openapi = openapi  # type: ignore[method-assign]
