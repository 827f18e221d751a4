"""Schemathesis against the live server: every operation, positive and negative data, bounded and seeded.

Checks: no 5xx, the response valid against its documented schema, a documented status code and content type.
``make fuzz`` runs the same test with many more examples (SWIVEL_FUZZ_EXAMPLES).
"""

import os

import schemathesis
from hypothesis import HealthCheck, settings
from schemathesis import GenerationMode
from schemathesis.checks import not_a_server_error
from schemathesis.specs.openapi.checks import (
    content_type_conformance,
    response_schema_conformance,
    status_code_conformance,
)

from swivel.service import create_app

EXAMPLES = int(os.environ.get("SWIVEL_FUZZ_EXAMPLES", "12"))
CHECKS = [not_a_server_error, response_schema_conformance, status_code_conformance, content_type_conformance]


# The document is generated in-process at collection time (pytest 9 breaks schemathesis's lazy fixture loader);
# test_the_live_server_serves_this_document checks it is byte for byte what the live server serves, and every
# case is sent to the live server.
DOCUMENT = create_app().openapi()
_config = schemathesis.Config()
_config.projects.default.generation.update(
    modes=[GenerationMode.POSITIVE, GenerationMode.NEGATIVE], max_examples=EXAMPLES, deterministic=True
)
schema = schemathesis.openapi.from_dict(DOCUMENT, config=_config)


def test_the_live_server_serves_this_document(client):
    assert client.get("/openapi.json").json() == DOCUMENT


@schema.parametrize()
@settings(
    max_examples=EXAMPLES,
    deadline=None,
    derandomize=True,  # the same cases every run: a failure here is reproducible, not a flake
    database=None,
    suppress_health_check=list(HealthCheck),
)
def test_every_operation_honours_its_contract(case, server_url):
    case.call_and_validate(base_url=server_url, checks=CHECKS, timeout=60)
