from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.damper_out import DamperOut
from ...models.damper_update import DamperUpdate
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    damper_id: str,
    *,
    body: DamperUpdate,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "put",
        "url": "/v1/dampers/{damper_id}".format(
            damper_id=quote(str(damper_id), safe=""),
        ),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> DamperOut | Problem | None:
    if response.status_code == 200:
        response_200 = DamperOut.from_dict(response.json())

        return response_200

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())

        return response_400

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())

        return response_404

    if response.status_code == 413:
        response_413 = Problem.from_dict(response.json())

        return response_413

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())

        return response_422

    if response.status_code == 500:
        response_500 = Problem.from_dict(response.json())

        return response_500

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[DamperOut | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    damper_id: str,
    *,
    client: AuthenticatedClient,
    body: DamperUpdate,
) -> Response[DamperOut | Problem]:
    """Save a new version of a damper

    Args:
        damper_id (str):
        body (DamperUpdate): A new version: new parameters, a new name, or both.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[DamperOut | Problem]
    """

    kwargs = _get_kwargs(
        damper_id=damper_id,
        body=body,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    damper_id: str,
    *,
    client: AuthenticatedClient,
    body: DamperUpdate,
) -> DamperOut | Problem | None:
    """Save a new version of a damper

    Args:
        damper_id (str):
        body (DamperUpdate): A new version: new parameters, a new name, or both.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        DamperOut | Problem
    """

    return sync_detailed(
        damper_id=damper_id,
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    damper_id: str,
    *,
    client: AuthenticatedClient,
    body: DamperUpdate,
) -> Response[DamperOut | Problem]:
    """Save a new version of a damper

    Args:
        damper_id (str):
        body (DamperUpdate): A new version: new parameters, a new name, or both.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[DamperOut | Problem]
    """

    kwargs = _get_kwargs(
        damper_id=damper_id,
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    damper_id: str,
    *,
    client: AuthenticatedClient,
    body: DamperUpdate,
) -> DamperOut | Problem | None:
    """Save a new version of a damper

    Args:
        damper_id (str):
        body (DamperUpdate): A new version: new parameters, a new name, or both.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        DamperOut | Problem
    """

    return (
        await asyncio_detailed(
            damper_id=damper_id,
            client=client,
            body=body,
        )
    ).parsed
