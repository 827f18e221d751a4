"""NDJSON answers (``Accept: application/x-ndjson``): one JSON value per line, streamed in chunks.

A client reading a trajectory of 100,000 samples or a batch of 10,000 results line by line starts at once and
never holds one huge document. The lines are made by a sync iterator, which Starlette runs in a worker thread
(off the event loop), from an answer whose size the request's budgets already bounded.
"""

from __future__ import annotations

import json
from collections.abc import Iterator, Mapping, Sequence
from typing import Any

from fastapi.responses import StreamingResponse
from starlette.requests import Request

NDJSON = "application/x-ndjson"
#: Lines per streamed chunk.
LINES_PER_CHUNK = 1000


def wants_ndjson(request: Request) -> bool:
    """Whether the client's ``Accept`` asks for NDJSON."""
    return NDJSON in request.headers.get("accept", "")


def ndjson_rows(header: Mapping[str, Any], columns: Mapping[str, Sequence[Any] | None]) -> StreamingResponse:
    """A first line ``header``, then one line per row of the equally long ``columns`` (``None`` ones left out).

    Args:
        header: What describes the whole answer (e.g. a trajectory's duration and joint names).
        columns: Per-row values by field name (e.g. ``t``, ``q``, ``qd``).
    """
    present = {name: values for name, values in columns.items() if values is not None}

    def lines() -> Iterator[bytes]:
        yield (json.dumps(header) + "\n").encode()
        count = min((len(v) for v in present.values()), default=0)
        for start in range(0, count, LINES_PER_CHUNK):
            rows = range(start, min(count, start + LINES_PER_CHUNK))
            yield "".join(json.dumps({k: v[i] for k, v in present.items()}) + "\n" for i in rows).encode()

    return StreamingResponse(lines(), media_type=NDJSON)
