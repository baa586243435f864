"""The HTTP contract: the committed openapi/openapi.json is the app's, operation ids are explicit and
stable, every number names its unit, and every endpoint but /v1/health needs the bearer key."""

from __future__ import annotations

import difflib
import json
import re
from pathlib import Path

import pytest
from fastapi.routing import APIRoute

from app.cli import openapi_document

ROOT = Path(__file__).resolve().parents[2]
COMMITTED = ROOT / "openapi" / "openapi.json"

# The contract: renaming, adding or removing an operation is a visible change of this table.
OPERATIONS = {
    "getHealth": "GET /v1/health",
    "getReadiness": "GET /v1/ready",
    "listPresets": "GET /v1/presets",
    "getPreset": "GET /v1/presets/{name}",
    "createDamper": "POST /v1/dampers",
    "listDampers": "GET /v1/dampers",
    "getDamper": "GET /v1/dampers/{damper_id}",
    "updateDamper": "PUT /v1/dampers/{damper_id}",
    "deleteDamper": "DELETE /v1/dampers/{damper_id}",
    "createSimulation": "POST /v1/simulations",
    "getSimulationResult": "GET /v1/simulations/{job_id}/result",
    "createSweep": "POST /v1/sweeps",
    "getSweepResult": "GET /v1/sweeps/{job_id}/result",
    "getSweepRunResult": "GET /v1/sweeps/{job_id}/runs/{index}/result",
    "getJob": "GET /v1/jobs/{job_id}",
    "cancelJob": "DELETE /v1/jobs/{job_id}",
    "uploadDynoFile": "POST /v1/dyno-files",
    "listDynoFiles": "GET /v1/dyno-files",
    "getDynoFile": "GET /v1/dyno-files/{file_id}",
    "getDynoFileContent": "GET /v1/dyno-files/{file_id}/content",
    "deleteDynoFile": "DELETE /v1/dyno-files/{file_id}",
    "createCorrelation": "POST /v1/correlations",
    "listCorrelations": "GET /v1/correlations",
    "getCorrelation": "GET /v1/correlations/{job_id}",
    "getCorrelationReport": "GET /v1/correlations/{job_id}/report",
    "getCorrelationFigure": "GET /v1/correlations/{job_id}/figures/{name}.{fmt}",
    "createCalibration": "POST /v1/calibrations",
    "getCalibration": "GET /v1/calibrations/{job_id}",
    "createDesign": "POST /v1/designs",
    "getDesign": "GET /v1/designs/{job_id}",
    "saveDesign": "POST /v1/designs/{job_id}/candidates/{rank}/save",
    "getSetupSheetTemplate": "GET /v1/setup-sheets/template.xlsx",
    "createSetupSheet": "POST /v1/setup-sheets",
    "getSetupSheetResult": "GET /v1/setup-sheets/{job_id}/result",
    "createVehicleSimulation": "POST /v1/vehicle-simulations",
    "getVehicleSimulationResult": "GET /v1/vehicle-simulations/{job_id}/result",
    "getVehicleSimulationFigure": "GET /v1/vehicle-simulations/{job_id}/figures/{name}.{fmt}",
}
PUBLIC_PATHS = {"/v1/health"}
BEARER = "HTTPBearer"

CAMEL_CASE = re.compile(r"^[a-z][a-z0-9]*(?:[A-Z][a-z0-9]+)*$")
UNIT = re.compile(r"\[[^\[\]\s][^\[\]]*\]")  # [m], [Pa], [-], [kg/m^3], [m per turn] ...
HTTP_METHODS = {"get", "put", "post", "delete", "patch", "head", "options", "trace"}

# FastAPI's own validation-error schemas: `loc` mixes names and list indices, which have no unit.
FRAMEWORK_SCHEMAS = {"HTTPValidationError", "ValidationError"}

# Physics model fields without a unit in their description. app/physics is owned by the physics
# core, not by the service: each entry is an xfail that turns into a failure (strict) once the
# description gains its unit, so that the entry is then removed here.
def serialise(document: dict) -> str:
    """Exactly what `damper openapi write` writes."""
    return json.dumps(document, indent=2, sort_keys=True) + "\n"


@pytest.fixture(scope="module")
def document() -> dict:
    return openapi_document()


def operations(document: dict):
    for path, item in document["paths"].items():
        for method, operation in item.items():
            if method in HTTP_METHODS:
                yield path, method, operation


# --- the committed document ------------------------------------------------------------------


def test_committed_openapi_document_is_current(document):
    assert COMMITTED.is_file(), f"{COMMITTED.relative_to(ROOT)} is missing: run `damper openapi write`"
    committed, fresh = COMMITTED.read_text(), serialise(document)
    if committed != fresh:
        diff = "".join(list(difflib.unified_diff(committed.splitlines(True), fresh.splitlines(True),
                                                 "openapi/openapi.json (committed)", "app (now)", n=1))[:60])
        pytest.fail(f"openapi/openapi.json is stale: run `damper openapi write` and commit it.\n{diff}")


# --- operation ids ---------------------------------------------------------------------------


def test_every_route_sets_its_operation_id_explicitly():
    from app.main import create_app

    implicit = [f"{sorted(r.methods)} {r.path}" for r in create_app(run_reaper=False).routes
                if isinstance(r, APIRoute) and r.include_in_schema and not r.operation_id]
    assert not implicit, f"routes without operation_id= (FastAPI would derive an unstable one): {implicit}"


def test_operation_ids_are_camel_case(document):
    bad = [(f"{m.upper()} {p}", o.get("operationId")) for p, m, o in operations(document)
           if not CAMEL_CASE.match(o.get("operationId") or "")]
    assert not bad, f"operationIds must be camelCase: {bad}"


def test_operation_ids_are_the_expected_contract(document):
    actual = {o.get("operationId"): f"{m.upper()} {p}" for p, m, o in operations(document)}
    assert len(actual) == sum(1 for _ in operations(document)), "operationIds are not unique"
    assert set(actual) == set(OPERATIONS), (
        f"operationIds changed (a contract change: update OPERATIONS in this test on purpose): "
        f"new {sorted(set(actual) - set(OPERATIONS))}, gone {sorted(set(OPERATIONS) - set(actual))}"
    )
    moved = {op: (OPERATIONS[op], actual[op]) for op in OPERATIONS if actual[op] != OPERATIONS[op]}
    assert not moved, f"operations moved to another method or path (expected, actual): {moved}"


# --- units -----------------------------------------------------------------------------------


def is_numeric(schema: dict) -> bool:
    """Number or integer, also nullable (anyOf with null), in a oneOf/allOf, as array items or as
    the values of a map."""
    kind = schema.get("type")
    if kind in ("number", "integer") or (isinstance(kind, list) and {"number", "integer"} & set(kind)):
        return True
    alternatives = [*schema.get("anyOf", []), *schema.get("oneOf", []), *schema.get("allOf", [])]
    return any(is_numeric(a) for a in alternatives) or any(
        isinstance(schema.get(key), dict) and is_numeric(schema[key]) for key in ("items", "additionalProperties")
    )


def inline_objects(schema: dict):
    """The schema and the inline object schemas inside its items, map values and alternatives."""
    if "properties" in schema:
        yield schema
    for key in ("items", "additionalProperties"):
        if isinstance(schema.get(key), dict):
            yield from inline_objects(schema[key])
    for key in ("anyOf", "oneOf", "allOf"):
        for alternative in schema.get(key, []):
            yield from inline_objects(alternative)


def numeric_properties(schema: dict, prefix: str):
    """(dotted name, property schema) of every numeric property, inside inline objects too."""
    for obj in inline_objects(schema):
        for name, prop in obj["properties"].items():
            if is_numeric(prop):
                yield f"{prefix}.{name}", prop
            yield from numeric_properties(prop, f"{prefix}.{name}")


def properties_without_unit(document: dict) -> dict[str, str]:
    missing = {}
    for schema_name, schema in document["components"]["schemas"].items():
        if schema_name in FRAMEWORK_SCHEMAS:
            continue
        for name, prop in numeric_properties(schema, schema_name):
            if not UNIT.search(prop.get("description", "")):
                missing[name] = prop.get("description", "")
    return missing


def test_numeric_properties_are_found(document):
    # Guards the walk itself: a few properties known to be numeric must be seen.
    found = {name for schema_name, schema in document["components"]["schemas"].items()
             for name, _ in numeric_properties(schema, schema_name)}
    for expected in ("SineMotion.amplitude_m", "DamperParameters.piston_diameter_m", "JobOut.progress",
                     "DisplacementHistory.t_s", "DamperRef.version"):
        assert expected in found, f"the walk over components.schemas missed {expected}"


def test_every_numeric_schema_property_states_its_unit(document):
    missing = properties_without_unit(document)
    assert not missing, (
        "numeric properties whose description has no [unit] ([-] when dimensionless), "
        f"name: description: {missing}"
    )


def test_every_numeric_parameter_states_its_unit(document):
    missing = [
        (f"{m.upper()} {p}", param["name"], param.get("description", ""))
        for p, m, o in operations(document)
        for param in o.get("parameters", [])
        if param.get("in") in ("query", "path") and is_numeric(param.get("schema", {}))
        and not UNIT.search(param.get("description") or param.get("schema", {}).get("description", ""))
    ]
    assert not missing, f"numeric query/path parameters without a [unit] in their description: {missing}"


# --- security --------------------------------------------------------------------------------


def test_bearer_scheme_is_declared(document):
    scheme = document.get("components", {}).get("securitySchemes", {}).get(BEARER)
    assert scheme is not None, f"components.securitySchemes has no {BEARER}"
    assert (scheme.get("type"), scheme.get("scheme")) == ("http", "bearer"), f"{BEARER} is {scheme}"


def test_every_endpoint_but_health_requires_the_bearer_key(document):
    unprotected = [f"{m.upper()} {p}" for p, m, o in operations(document)
                   if p not in PUBLIC_PATHS and {BEARER: []} not in (o.get("security") or [])]
    assert not unprotected, f"endpoints without the {BEARER} security requirement: {unprotected}"


def test_health_requires_no_authentication(document):
    for path in PUBLIC_PATHS:
        for method, operation in document["paths"][path].items():
            assert not operation.get("security"), (
                f"{method.upper()} {path} declares security {operation['security']}; it must answer without a key"
            )
