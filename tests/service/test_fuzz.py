"""Property-based fuzzing of the whole OpenAPI document with schemathesis against the live stack.

For every operation, requests generated from the schema (positive: what the schema allows) and
against it (negative) are sent, and every answer must

- never be a 5xx (``not_a_server_error``);
- have a status, a content type, a body and headers the document declares for the operation
  (``status_code_conformance``, ``content_type_conformance``, ``response_schema_conformance``,
  ``response_headers_conformance``: Location of a 201 or 202, WWW-Authenticate of a 401);
- for a schema-valid request, not be refused as invalid (:func:`schema_valid_is_accepted`, the
  ``positive_data_acceptance`` check made to know the rules a schema cannot state): a 400 or 413
  is a failure, and so is a 422 unless its problem is one of :data:`SEMANTIC_RULES` or a
  validation error made only of rules across fields (:func:`is_rule_error`).

Every job the fuzzing got accepted (202) is then followed to its end: none may fail with an
internal error (a 5xx problem) instead of a readable reason. Jobs still running after
FUZZ_JOB_WAIT_S are canceled and counted apart; at least one must have ended for the check to
say anything.

Schemathesis's own pytest plugin does not run under this pytest, so each operation's case
strategy is driven by Hypothesis directly. FUZZ_EXAMPLES raises the depth by hand.
"""

from __future__ import annotations

import collections
import json
import os
import time
import typing

import jsonschema_rs
import requests
import schemathesis
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis.errors import Unsatisfiable
from pydantic_core.core_schema import ErrorType
from schemathesis import GenerationMode
from schemathesis.checks import not_a_server_error
from schemathesis.specs.openapi.checks import (
    content_type_conformance,
    response_headers_conformance,
    response_schema_conformance,
    status_code_conformance,
)

from app.cli import openapi_document
from app.physics import AdjusterSettings, preset_data

from .test_api import wait
from .test_dyno_api import slider_crank_log

EXAMPLES_PER_OPERATION = int(os.environ.get("FUZZ_EXAMPLES", "15"))
"""Per operation and generation mode; FUZZ_EXAMPLES=300 for a deeper run by hand."""
JOB_WAIT_S = float(os.environ.get("FUZZ_JOB_WAIT_S", "60"))
"""How long the accepted jobs are waited for, all together [s]."""

SEMANTIC_RULES = {
    "limit-exceeded": "a configured limit of the deployment (MAX_STEPS_PER_SOLVE, MAX_SWEEP_CONFIGURATIONS, "
    "MAX_SWEEP_STEP_SOLVES ...): the schema bounds each field, not their product or the settings",
    "invalid-damper-input": "the physics across fields: a rod narrower than the piston, settings within the "
    "damper's adjusters, overrides naming real parameter paths, a motion the damper can reach",
    "invalid-dyno-file": "the content of an uploaded dyno file",
    "dyno-file-unusable": "a dyno log too short or too flat to characterise",
    "invalid-setup-sheet": "the cells of an uploaded setup sheet",
    "invalid-test-series": "the runs of a test series against the stored files: segments they have, duplicates",
    "number-out-of-range": "arithmetic that overflows on numbers each valid alone",
    "unstorable-value": "a character the database cannot store (NUL on PostgreSQL)",
    "not-converged": "a solve that does not converge at submit time",
    "vehicle-not-converged": "a quarter-car integration that does not converge",
    "not-exportable": "a characteristic asked of a simulation whose motion is not a peak-velocity series",
}
"""Problem types of 422s that a schema-valid request may get: rules a JSON schema cannot express."""

PYDANTIC_ERRORS = set(typing.get_args(ErrorType))
RULE_ERRORS = {"value_error", "assertion_error"}
SCHEMA_ERRORS = {"damper_choice"}


def is_rule_error(error_type: str) -> bool:
    """Whether a validation error is a rule across fields, which a schema cannot state: what model
    validators raise (value_error, assertion_error) and the service's own error types (a quarter
    car's stiffness ratio ...). Pydantic's other types (missing, extra_forbidden, greater_than,
    union_tag_not_found ...) and the damper's exactly-one-of (a oneOf in the schema) are checks
    the schema states, so a schema-valid request that gets one shows the two disagreeing."""
    if error_type in SCHEMA_ERRORS:
        return False
    return error_type in RULE_ERRORS or error_type not in PYDANTIC_ERRORS


INTERNAL = {"internal-error", "unknown-job-kind", "stored-inputs-invalid"}


def problem_type(response) -> str:
    try:
        return json.loads(response.content)["type"].rsplit("/", 1)[-1]
    except (ValueError, KeyError, AttributeError, TypeError):
        return ""


def is_semantic_rule(response) -> bool:
    """Whether a 422 is one of the documented rules a schema cannot express."""
    slug = problem_type(response)
    if slug in SEMANTIC_RULES:
        return True
    if slug == "validation-error":
        errors = json.loads(response.content).get("errors") or []
        return bool(errors) and all(is_rule_error(e.get("type", "")) for e in errors)
    return False


def schema_valid_is_accepted(ctx, response, case) -> None:
    """positive_data_acceptance that knows the semantic rules: a request the schema allows is not
    refused as malformed (400), too large (413) or invalid (422) but for a documented rule."""
    if case.meta is None or not case.meta.generation.mode.is_positive:
        return None
    refused = response.status_code in (400, 413) or (response.status_code == 422 and not is_semantic_rule(response))
    if refused:
        raise AssertionError(
            f"a schema-valid request was refused with {response.status_code}: {response.content[:600]!r}"
        )
    return None


CHECKS = [
    not_a_server_error,
    status_code_conformance,
    content_type_conformance,
    response_schema_conformance,
    response_headers_conformance,
    schema_valid_is_accepted,
]


def fuzz_operation(operation, mode, headers, accepted: list[str]) -> None:
    @given(case=operation.as_strategy(generation_mode=mode))
    @settings(
        max_examples=EXAMPLES_PER_OPERATION,
        deadline=None,
        suppress_health_check=list(HealthCheck),
        database=None,
        phases=[Phase.explicit, Phase.generate],
    )  # no shrinking: its re-sends cost minutes
    def run(case):
        response = case.call(headers=headers, timeout=60)
        if response.status_code == 202:
            accepted.append(response.json()["id"])
        case.validate_response(response, checks=CHECKS)

    run()


def follow_jobs(base_url: str, headers: dict, ids: list[str]) -> tuple[dict[str, dict], list[str]]:
    """(job id -> the job as it ended, ids still running at the deadline and then canceled)."""
    deadline = time.monotonic() + JOB_WAIT_S
    ended: dict[str, dict] = {}
    for job_id in ids:
        left = deadline - time.monotonic()
        job = requests.get(
            f"{base_url}/v1/jobs/{job_id}", params={"wait": max(0.0, min(left, 30.0))}, headers=headers, timeout=90
        ).json()
        if job["status"] in ("succeeded", "failed", "canceled"):
            ended[job_id] = job
    running = [job_id for job_id in ids if job_id not in ended]
    for job_id in running:
        requests.delete(f"{base_url}/v1/jobs/{job_id}", headers=headers, timeout=60)
    return ended, running


def test_generated_requests_get_what_the_document_promises(stack):
    schema = schemathesis.openapi.from_dict(openapi_document())
    schema.config.update(base_url=stack.base_url)
    headers = {"Authorization": f"Bearer {stack.key('fuzz')}"}
    operations = [result.ok() for result in schema.get_all_operations()]
    assert len(operations) >= 30

    failures: list[str] = []
    accepted: list[str] = []
    seconds: dict[str, float] = {}
    for operation in operations:
        started = time.monotonic()
        for mode in (GenerationMode.POSITIVE, GenerationMode.NEGATIVE):
            try:
                fuzz_operation(operation, mode, headers, accepted)
            except Unsatisfiable:
                if mode is GenerationMode.POSITIVE:
                    raise
                # Nothing of the operation can be made invalid (GET /v1/health takes no input).
            except (Exception, BaseExceptionGroup) as exc:  # every operation fuzzed, the failures reported together
                failures.append(f"{operation.label} ({mode.value}): {type(exc).__name__}: {str(exc)[:1500]}")
        seconds[operation.label] = time.monotonic() - started

    ended, running = follow_jobs(stack.base_url, headers, accepted)
    internal = {
        job_id: job["error"]
        for job_id, job in ended.items()
        if job["status"] == "failed"
        and ((job["error"] or {}).get("status", 500) >= 500 or problem_type_of(job["error"]) in INTERNAL)
    }
    reasons = collections.Counter(problem_type_of(j["error"]) for j in ended.values() if j["status"] == "failed")
    print(
        f"fuzz: {len(operations)} operations, {len(accepted)} jobs accepted, {len(ended)} ended "
        f"(failed: {dict(reasons) or 0}), {len(running)} canceled at the deadline"
    )
    slowest = sorted(seconds.items(), key=lambda item: -item[1])[:5]
    print("fuzz: slowest operations " + ", ".join(f"{label} {s:.1f} s" for label, s in slowest))
    assert not failures, "\n\n".join(failures)
    assert not internal, f"accepted jobs that ended with an internal error: {internal}"
    assert ended or not accepted, (
        f"none of the {len(accepted)} accepted jobs ended within FUZZ_JOB_WAIT_S = {JOB_WAIT_S} s"
    )


def problem_type_of(error: dict | None) -> str:
    return ((error or {}).get("type") or "").rsplit("/", 1)[-1]


# --- real results against their typed schemas ----------------------------------------------------

PRESET = "cane-creek-double-barrel"
MOTION = {"kind": "sine", "amplitude_m": 0.013, "frequency_hz": 1.6, "steps_per_cycle": 200}


def response_schema(document: dict, path: str, method: str = "get", media: str = "application/json"):
    schema = document["paths"][path][method]["responses"]["200"]["content"][media]["schema"]
    return jsonschema_rs.Draft202012Validator({**schema, "components": document["components"]})


def test_finished_results_are_what_their_typed_schemas_say(stack):
    """Guards against typed result models that describe something else than the routes answer:
    the fuzzing above reaches results only through unknown ids (404), so one job of each kind is
    run to its end here and its answer checked against the document."""
    document = openapi_document()
    submits = {
        "/v1/simulations": ("/v1/simulations/{job_id}/result", {"damper": {"preset": PRESET}, "motion": MOTION}),
        "/v1/sweeps": (
            "/v1/sweeps/{job_id}/result",
            {"damper": {"preset": PRESET}, "motion": MOTION, "vary": {"settings.ls_compression_clicks": [0, 12]}},
        ),
        "/v1/vehicle-simulations": (
            "/v1/vehicle-simulations/{job_id}/result",
            {
                "car": {
                    "sprung_mass_kg": 60,
                    "unsprung_mass_kg": 12,
                    "spring_stiffness_n_m": 20000,
                    "tyre_stiffness_n_m": 120000,
                },
                "damper": {"kind": "linear", "coefficient_n_s_m": 1500},
                "excitation": {"kind": "step_force", "force_n": -300},
                "duration_s": 0.5,
            },
        ),
        "/v1/designs": (
            "/v1/designs/{job_id}",
            {
                "damper": {"preset": PRESET},
                "adjusters": {"turn_step": 2},
                "target": {
                    "compression": [{"velocity_m_s": 0.05, "force_n": 180}],
                    "rebound": [{"velocity_m_s": 0.05, "force_n": -150}],
                },
            },
        ),
    }
    sheet = (
        b"setup,damper,ls_compression_clicks,hs_compression_turns,ls_rebound_clicks,hs_rebound_turns\n"
        b"FL," + PRESET.encode() + b",12,2,12,2\n"
    )
    log = slider_crank_log(preset_data(PRESET), AdjusterSettings(), 1.6, cycles=4)
    checked = {}
    with stack.client("typed-results") as client:
        dyno = client.post("/v1/dyno-files", files={"file": ("typed.csv", log, "text/csv")})
        assert dyno.status_code == 201, dyno.text
        file_id = dyno.json()["id"]
        submits["/v1/correlations"] = (
            "/v1/correlations/{job_id}",
            {"dyno_file_id": file_id, "damper": {"preset": PRESET}, "effects": {"inertia": False}},
        )
        submits["/v1/calibrations"] = (
            "/v1/calibrations/{job_id}",
            {
                "damper": {"preset": PRESET},
                "cases": [{"dyno_file_id": file_id}],
                "effects": {"inertia": False},
                "parameters": {"valves.compression.bleed_discharge_coefficient": {"lower": 0.4, "upper": 0.95}},
            },
        )
        jobs = {}
        for submit, (_result_path, body) in submits.items():
            answer = client.post(submit, json=body)
            assert answer.status_code == 202, answer.text
            jobs[submit] = answer.json()["id"]
        answer = client.post("/v1/setup-sheets", files={"file": ("car.csv", sheet, "text/csv")})
        assert answer.status_code == 202, answer.text
        jobs["/v1/setup-sheets"] = answer.json()["id"]
        submits["/v1/setup-sheets"] = ("/v1/setup-sheets/{job_id}/result?format=json", None)
        for submit, job_id in jobs.items():
            done = wait(client, job_id, 120)
            assert done["status"] == "succeeded", done
            result_path = submits[submit][0]
            checked[result_path.split("?")[0]] = client.get(result_path.format(job_id=job_id)).json()
        checked["/v1/sweeps/{job_id}/runs/{index}/result"] = client.get(
            f"/v1/sweeps/{jobs['/v1/sweeps']}/runs/1/result"
        ).json()
        checked["/v1/ready"] = client.get("/v1/ready").json()
    wrong = {}
    for path, body in checked.items():
        errors = [f"{e.instance_path}: {e.message}"[:300] for e in response_schema(document, path).iter_errors(body)]
        if errors:
            wrong[path] = errors[:5]
    assert not wrong, f"answers that do not fit their documented schema: {wrong}"


def test_an_integer_beyond_64_bits_is_read_as_an_integer(stack):
    """Guards against a schema-valid integer beyond 64 bits being refused by POST /v1/simulations
    (found by the fuzzing): orjson read `cycles` = 18321762805264553401647104 as a float and the
    model refused it as 'Unable to parse input string as an integer', while POST /v1/sweeps read
    the same motion and answered with the limit it exceeds."""
    motion = {
        "kind": "sine",
        "amplitude_m": 0.013,
        "frequency_hz": 1.6,
        "steps_per_cycle": 100,
        "cycles": 18321762805264553401647104,
    }
    with stack.client("big-integers") as client:
        sweep = client.post(
            "/v1/sweeps",
            json={"damper": {"preset": PRESET}, "motion": motion, "vary": {"settings.ls_compression_clicks": [0]}},
        )
        simulation = client.post("/v1/simulations", json={"damper": {"preset": PRESET}, "motion": motion})
    assert sweep.status_code == 422 and sweep.json()["limit"] == "MAX_STEPS_PER_SOLVE", sweep.text
    assert simulation.status_code == 422 and simulation.json().get("limit") == "MAX_STEPS_PER_SOLVE", simulation.text
