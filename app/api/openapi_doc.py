"""What FastAPI's generated OpenAPI document leaves out, added once when the document is built.

- The ``Problem`` schema (and its ``ValidationIssue``) in the components: every error response
  refers to it under ``application/problem+json``, and FastAPI's ``model=`` would have put it
  under ``application/json`` instead.
- The discriminator property required in each alternative it picks: pydantic leaves a tag with a
  default (``kind: "needle"``) out of ``required``, yet its discriminated union refuses a value
  without the tag, so a request the schema allowed was answered 422. OpenAPI requires it too.
- No ``null`` in the fields of a multipart form: a form has no null, an optional field is left
  out; a client that sent the text ``null`` for ``velocity_unit`` was answered 422.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from fastapi import FastAPI

from app.schemas.common import Problem

REF = "#/components/schemas/"


def install(app: FastAPI) -> None:
    generate = app.openapi

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            complete(generate())
        assert app.openapi_schema is not None  # FastAPI's openapi() keeps what it built there
        return app.openapi_schema

    # FastAPI's documented way to extend the document; its type (a method) cannot say so
    app.openapi = openapi  # type: ignore[method-assign]


def complete(document: dict[str, Any]) -> dict[str, Any]:
    schemas = document.setdefault("components", {}).setdefault("schemas", {})
    problem = Problem.model_json_schema(ref_template=REF + "{model}")
    schemas.update(problem.pop("$defs", {}))
    schemas["Problem"] = problem
    for name in _form_schemas(document):
        for field in schemas.get(name, {}).get("properties", {}).values():
            _drop_null(field)
    for choice in _discriminated(document):
        name = choice["discriminator"]["propertyName"]
        for alternative in choice["oneOf"]:
            target = schemas.get(alternative.get("$ref", "").removeprefix(REF), alternative)
            if name in target.get("properties", {}) and name not in target.setdefault("required", []):
                target["required"].append(name)
    return document


def _discriminated(node: object) -> Iterator[dict[str, Any]]:
    if isinstance(node, dict):
        if "discriminator" in node and "oneOf" in node:
            yield node
        for value in node.values():
            yield from _discriminated(value)
    elif isinstance(node, list):
        for value in node:
            yield from _discriminated(value)


def _form_schemas(document: dict[str, Any]) -> Iterator[str]:
    for item in document.get("paths", {}).values():
        for operation in item.values():
            content = (operation.get("requestBody") or {}).get("content", {}) if isinstance(operation, dict) else {}
            ref = content.get("multipart/form-data", {}).get("schema", {}).get("$ref", "")
            if ref.startswith(REF):
                yield ref.removeprefix(REF)


def _drop_null(field: dict[str, Any]) -> None:
    alternatives = [a for a in field.get("anyOf", []) if a != {"type": "null"}]
    if "anyOf" in field and len(alternatives) < len(field["anyOf"]):
        del field["anyOf"]
        if len(alternatives) == 1:
            field.update(alternatives[0])
        else:
            field["anyOf"] = alternatives
