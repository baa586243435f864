from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.dyno_file_out import DynoFileOut
from ...models.dyno_interpretation_create import DynoInterpretationCreate
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    file_id: str,
    *,
    body: DynoInterpretationCreate,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/dyno-files/{file_id}/interpretations".format(
            file_id=quote(str(file_id), safe=""),
        ),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> DynoFileOut | Problem | None:
    if response.status_code == 201:
        response_201 = DynoFileOut.from_dict(response.json())

        return response_201

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())

        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())

        return response_404

    if response.status_code == 409:
        response_409 = Problem.from_dict(response.json())

        return response_409

    if response.status_code == 413:
        response_413 = Problem.from_dict(response.json())

        return response_413

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())

        return response_422

    if response.status_code == 500:
        response_500 = Problem.from_dict(response.json())

        return response_500

    if response.status_code == 503:
        response_503 = Problem.from_dict(response.json())

        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[DynoFileOut | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    file_id: str,
    *,
    client: AuthenticatedClient,
    body: DynoInterpretationCreate,
) -> Response[DynoFileOut | Problem]:
    """Read a stored dyno file again with other parse options (a new dyno file of the same bytes)

    Args:
        file_id (str):
        body (DynoInterpretationCreate): Parse options for reading a stored dyno file again: the
            names and meanings of the upload's
            form fields, the mappings as JSON objects rather than JSON text.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[DynoFileOut | Problem]
    """

    kwargs = _get_kwargs(
        file_id=file_id,
        body=body,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    file_id: str,
    *,
    client: AuthenticatedClient,
    body: DynoInterpretationCreate,
) -> DynoFileOut | Problem | None:
    """Read a stored dyno file again with other parse options (a new dyno file of the same bytes)

    Args:
        file_id (str):
        body (DynoInterpretationCreate): Parse options for reading a stored dyno file again: the
            names and meanings of the upload's
            form fields, the mappings as JSON objects rather than JSON text.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        DynoFileOut | Problem
    """

    return sync_detailed(
        file_id=file_id,
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    file_id: str,
    *,
    client: AuthenticatedClient,
    body: DynoInterpretationCreate,
) -> Response[DynoFileOut | Problem]:
    """Read a stored dyno file again with other parse options (a new dyno file of the same bytes)

    Args:
        file_id (str):
        body (DynoInterpretationCreate): Parse options for reading a stored dyno file again: the
            names and meanings of the upload's
            form fields, the mappings as JSON objects rather than JSON text.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[DynoFileOut | Problem]
    """

    kwargs = _get_kwargs(
        file_id=file_id,
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    file_id: str,
    *,
    client: AuthenticatedClient,
    body: DynoInterpretationCreate,
) -> DynoFileOut | Problem | None:
    """Read a stored dyno file again with other parse options (a new dyno file of the same bytes)

    Args:
        file_id (str):
        body (DynoInterpretationCreate): Parse options for reading a stored dyno file again: the
            names and meanings of the upload's
            form fields, the mappings as JSON objects rather than JSON text.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        DynoFileOut | Problem
    """

    return (
        await asyncio_detailed(
            file_id=file_id,
            client=client,
            body=body,
        )
    ).parsed
