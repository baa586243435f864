"""Property-based fuzzing of the whole OpenAPI with schemathesis against the live stack: no
generated request, valid or not, may get a 5xx answer.

Schemathesis's own pytest plugin does not run under this pytest, so each operation's case
strategy is driven by Hypothesis directly."""

from __future__ import annotations

import os

import requests
import schemathesis
from hypothesis import HealthCheck, given, settings
from schemathesis.checks import not_a_server_error

from app.cli import openapi_document

EXAMPLES_PER_OPERATION = int(os.environ.get("FUZZ_EXAMPLES", "30"))
"""Per operation; FUZZ_EXAMPLES=300 for a deeper run by hand."""


def test_no_server_error_on_any_generated_request(stack):
    schema = schemathesis.openapi.from_dict(openapi_document())
    schema.config.update(base_url=stack.base_url)
    headers = {"Authorization": f"Bearer {stack.key('fuzz')}"}
    operations = [result.ok() for result in schema.get_all_operations()]
    assert len(operations) >= 14

    for operation in operations:

        @given(case=operation.as_strategy())
        @settings(max_examples=EXAMPLES_PER_OPERATION, deadline=None, suppress_health_check=list(HealthCheck),
                  database=None)
        def no_server_error(case):
            response = case.call(headers=headers, timeout=60)
            case.validate_response(response, checks=[not_a_server_error])
            if response.status_code == 202:  # a generated job may be heavy: do not leave it to the workers
                requests.delete(f"{stack.base_url}/v1/jobs/{response.json()['id']}", headers=headers, timeout=60)

        no_server_error()
