from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.correlation_list import CorrelationList
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    *,
    damper_id: None | str | Unset = UNSET,
    dyno_file_id: None | str | Unset = UNSET,
    test_series_id: None | str | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_damper_id: None | str | Unset
    if isinstance(damper_id, Unset):
        json_damper_id = UNSET
    else:
        json_damper_id = damper_id
    params["damper_id"] = json_damper_id

    json_dyno_file_id: None | str | Unset
    if isinstance(dyno_file_id, Unset):
        json_dyno_file_id = UNSET
    else:
        json_dyno_file_id = dyno_file_id
    params["dyno_file_id"] = json_dyno_file_id

    json_test_series_id: None | str | Unset
    if isinstance(test_series_id, Unset):
        json_test_series_id = UNSET
    else:
        json_test_series_id = test_series_id
    params["test_series_id"] = json_test_series_id

    params["limit"] = limit

    params["offset"] = offset

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/correlations",
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> CorrelationList | Problem | None:
    if response.status_code == 200:
        response_200 = CorrelationList.from_dict(response.json())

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
) -> Response[CorrelationList | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    damper_id: None | str | Unset = UNSET,
    dyno_file_id: None | str | Unset = UNSET,
    test_series_id: None | str | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> Response[CorrelationList | Problem]:
    """The team's correlations (of dyno files and of test series), by damper, dyno file or test series

    Args:
        damper_id (None | str | Unset): An id to filter by.
        dyno_file_id (None | str | Unset): An id to filter by.
        test_series_id (None | str | Unset): An id to filter by.
        limit (int | Unset): Page size [-]. Default: 100.
        offset (int | Unset): Items to skip [-]. Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CorrelationList | Problem]
    """

    kwargs = _get_kwargs(
        damper_id=damper_id,
        dyno_file_id=dyno_file_id,
        test_series_id=test_series_id,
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
    damper_id: None | str | Unset = UNSET,
    dyno_file_id: None | str | Unset = UNSET,
    test_series_id: None | str | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> CorrelationList | Problem | None:
    """The team's correlations (of dyno files and of test series), by damper, dyno file or test series

    Args:
        damper_id (None | str | Unset): An id to filter by.
        dyno_file_id (None | str | Unset): An id to filter by.
        test_series_id (None | str | Unset): An id to filter by.
        limit (int | Unset): Page size [-]. Default: 100.
        offset (int | Unset): Items to skip [-]. Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CorrelationList | Problem
    """

    return sync_detailed(
        client=client,
        damper_id=damper_id,
        dyno_file_id=dyno_file_id,
        test_series_id=test_series_id,
        limit=limit,
        offset=offset,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    damper_id: None | str | Unset = UNSET,
    dyno_file_id: None | str | Unset = UNSET,
    test_series_id: None | str | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> Response[CorrelationList | Problem]:
    """The team's correlations (of dyno files and of test series), by damper, dyno file or test series

    Args:
        damper_id (None | str | Unset): An id to filter by.
        dyno_file_id (None | str | Unset): An id to filter by.
        test_series_id (None | str | Unset): An id to filter by.
        limit (int | Unset): Page size [-]. Default: 100.
        offset (int | Unset): Items to skip [-]. Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CorrelationList | Problem]
    """

    kwargs = _get_kwargs(
        damper_id=damper_id,
        dyno_file_id=dyno_file_id,
        test_series_id=test_series_id,
        limit=limit,
        offset=offset,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient,
    damper_id: None | str | Unset = UNSET,
    dyno_file_id: None | str | Unset = UNSET,
    test_series_id: None | str | Unset = UNSET,
    limit: int | Unset = 100,
    offset: int | Unset = 0,
) -> CorrelationList | Problem | None:
    """The team's correlations (of dyno files and of test series), by damper, dyno file or test series

    Args:
        damper_id (None | str | Unset): An id to filter by.
        dyno_file_id (None | str | Unset): An id to filter by.
        test_series_id (None | str | Unset): An id to filter by.
        limit (int | Unset): Page size [-]. Default: 100.
        offset (int | Unset): Items to skip [-]. Default: 0.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CorrelationList | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            damper_id=damper_id,
            dyno_file_id=dyno_file_id,
            test_series_id=test_series_id,
            limit=limit,
            offset=offset,
        )
    ).parsed
