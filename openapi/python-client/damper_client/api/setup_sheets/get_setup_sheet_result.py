from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.setup_sheet_result_format import SetupSheetResultFormat
from ...models.setup_sheet_result_out import SetupSheetResultOut
from ...types import UNSET, Response, Unset


def _get_kwargs(
    job_id: str,
    *,
    format_: None | SetupSheetResultFormat | Unset = UNSET,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_format_: None | str | Unset
    if isinstance(format_, Unset):
        json_format_ = UNSET
    elif isinstance(format_, SetupSheetResultFormat):
        json_format_ = format_.value
    else:
        json_format_ = format_
    params["format"] = json_format_

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/setup-sheets/{job_id}/result".format(
            job_id=quote(str(job_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | SetupSheetResultOut | None:
    if response.status_code == 200:
        response_200 = SetupSheetResultOut.from_dict(response.json())

        return response_200

    if response.status_code == 401:
        response_401 = Problem.from_dict(response.json())

        return response_401

    if response.status_code == 404:
        response_404 = Problem.from_dict(response.json())

        return response_404

    if response.status_code == 409:
        response_409 = Problem.from_dict(response.json())

        return response_409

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
) -> Response[Problem | SetupSheetResultOut]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient,
    format_: None | SetupSheetResultFormat | Unset = UNSET,
) -> Response[Problem | SetupSheetResultOut]:
    """The filled sheet: XLSX (default), CSV (Accept: text/csv or ?format=csv) or JSON

    Args:
        job_id (str):
        format_ (None | SetupSheetResultFormat | Unset): Response format; overrides Accept.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | SetupSheetResultOut]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
        format_=format_,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    job_id: str,
    *,
    client: AuthenticatedClient,
    format_: None | SetupSheetResultFormat | Unset = UNSET,
) -> Problem | SetupSheetResultOut | None:
    """The filled sheet: XLSX (default), CSV (Accept: text/csv or ?format=csv) or JSON

    Args:
        job_id (str):
        format_ (None | SetupSheetResultFormat | Unset): Response format; overrides Accept.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | SetupSheetResultOut
    """

    return sync_detailed(
        job_id=job_id,
        client=client,
        format_=format_,
    ).parsed


async def asyncio_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient,
    format_: None | SetupSheetResultFormat | Unset = UNSET,
) -> Response[Problem | SetupSheetResultOut]:
    """The filled sheet: XLSX (default), CSV (Accept: text/csv or ?format=csv) or JSON

    Args:
        job_id (str):
        format_ (None | SetupSheetResultFormat | Unset): Response format; overrides Accept.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | SetupSheetResultOut]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
        format_=format_,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    job_id: str,
    *,
    client: AuthenticatedClient,
    format_: None | SetupSheetResultFormat | Unset = UNSET,
) -> Problem | SetupSheetResultOut | None:
    """The filled sheet: XLSX (default), CSV (Accept: text/csv or ?format=csv) or JSON

    Args:
        job_id (str):
        format_ (None | SetupSheetResultFormat | Unset): Response format; overrides Accept.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | SetupSheetResultOut
    """

    return (
        await asyncio_detailed(
            job_id=job_id,
            client=client,
            format_=format_,
        )
    ).parsed
