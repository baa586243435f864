from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.damper_out import DamperOut
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    damper_id: str,
    *,
    version: int | None | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_version: int | None | Unset
    if isinstance(version, Unset):
        json_version = UNSET
    else:
        json_version = version
    params["version"] = json_version

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/dampers/{damper_id}".format(
            damper_id=quote(str(damper_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> DamperOut | Problem | None:
    if response.status_code == 200:
        response_200 = DamperOut.from_dict(response.json())

        return response_200

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())

        return response_404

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
    version: int | None | Unset = UNSET,
) -> Response[DamperOut | Problem]:
    """A damper at its latest or a given version

    Args:
        damper_id (str):
        version (int | None | Unset): Version [-]; latest if omitted.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[DamperOut | Problem]
    """

    kwargs = _get_kwargs(
        damper_id=damper_id,
        version=version,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    damper_id: str,
    *,
    client: AuthenticatedClient,
    version: int | None | Unset = UNSET,
) -> DamperOut | Problem | None:
    """A damper at its latest or a given version

    Args:
        damper_id (str):
        version (int | None | Unset): Version [-]; latest if omitted.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        DamperOut | Problem
    """

    return sync_detailed(
        damper_id=damper_id,
        client=client,
        version=version,
    ).parsed


async def asyncio_detailed(
    damper_id: str,
    *,
    client: AuthenticatedClient,
    version: int | None | Unset = UNSET,
) -> Response[DamperOut | Problem]:
    """A damper at its latest or a given version

    Args:
        damper_id (str):
        version (int | None | Unset): Version [-]; latest if omitted.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[DamperOut | Problem]
    """

    kwargs = _get_kwargs(
        damper_id=damper_id,
        version=version,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    damper_id: str,
    *,
    client: AuthenticatedClient,
    version: int | None | Unset = UNSET,
) -> DamperOut | Problem | None:
    """A damper at its latest or a given version

    Args:
        damper_id (str):
        version (int | None | Unset): Version [-]; latest if omitted.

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
            version=version,
        )
    ).parsed
