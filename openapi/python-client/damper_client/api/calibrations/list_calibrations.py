from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.calibration_list import CalibrationList
from ...models.list_calibrations_status_type_0 import ListCalibrationsStatusType0
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    *,
    status: ListCalibrationsStatusType0 | None | Unset = UNSET,
    damper_id: None | str | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_status: None | str | Unset
    if isinstance(status, Unset):
        json_status = UNSET
    elif isinstance(status, ListCalibrationsStatusType0):
        json_status = status.value
    else:
        json_status = status
    params["status"] = json_status

    json_damper_id: None | str | Unset
    if isinstance(damper_id, Unset):
        json_damper_id = UNSET
    else:
        json_damper_id = damper_id
    params["damper_id"] = json_damper_id

    params["limit"] = limit

    params["offset"] = offset

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/calibrations",
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> CalibrationList | Problem | None:
    if response.status_code == 200:
        response_200 = CalibrationList.from_dict(response.json())

        return response_200

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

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


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[CalibrationList | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    status: ListCalibrationsStatusType0 | None | Unset = UNSET,
    damper_id: None | str | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> Response[CalibrationList | Problem]:
    """The team's calibrations, oldest first, by status or damper

    Args:
        status (ListCalibrationsStatusType0 | None | Unset):
        damper_id (None | str | Unset): An id to filter by.
        limit (int | Unset): Page size [-]. Default: 100.
        offset (int | Unset): Items to skip [-]. Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CalibrationList | Problem]
    """

    kwargs = _get_kwargs(
        status=status,
        damper_id=damper_id,
        limit=limit,
        offset=offset,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient,
    status: ListCalibrationsStatusType0 | None | Unset = UNSET,
    damper_id: None | str | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> CalibrationList | Problem | None:
    """The team's calibrations, oldest first, by status or damper

    Args:
        status (ListCalibrationsStatusType0 | None | Unset):
        damper_id (None | str | Unset): An id to filter by.
        limit (int | Unset): Page size [-]. Default: 100.
        offset (int | Unset): Items to skip [-]. Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CalibrationList | Problem
    """

    return sync_detailed(
        client=client,
        status=status,
        damper_id=damper_id,
        limit=limit,
        offset=offset,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    status: ListCalibrationsStatusType0 | None | Unset = UNSET,
    damper_id: None | str | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> Response[CalibrationList | Problem]:
    """The team's calibrations, oldest first, by status or damper

    Args:
        status (ListCalibrationsStatusType0 | None | Unset):
        damper_id (None | str | Unset): An id to filter by.
        limit (int | Unset): Page size [-]. Default: 100.
        offset (int | Unset): Items to skip [-]. Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CalibrationList | Problem]
    """

    kwargs = _get_kwargs(
        status=status,
        damper_id=damper_id,
        limit=limit,
        offset=offset,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    status: ListCalibrationsStatusType0 | None | Unset = UNSET,
    damper_id: None | str | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> CalibrationList | Problem | None:
    """The team's calibrations, oldest first, by status or damper

    Args:
        status (ListCalibrationsStatusType0 | None | Unset):
        damper_id (None | str | Unset): An id to filter by.
        limit (int | Unset): Page size [-]. Default: 100.
        offset (int | Unset): Items to skip [-]. Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CalibrationList | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            status=status,
            damper_id=damper_id,
            limit=limit,
            offset=offset,
        )
    ).parsed
