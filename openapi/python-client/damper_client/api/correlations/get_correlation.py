from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.correlation_result_out import CorrelationResultOut
from ...models.problem import Problem
from ...models.series_correlation_result_out import SeriesCorrelationResultOut
from ...models.table_correlation_result_out import TableCorrelationResultOut
from ...types import Response


def _get_kwargs(
    job_id: str,
) -> dict[str, Any]:

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/correlations/{job_id}".format(
            job_id=quote(str(job_id), safe=""),
        ),
    }

    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> CorrelationResultOut | SeriesCorrelationResultOut | TableCorrelationResultOut | Problem | None:
    if response.status_code == 200:

        def _parse_response_200(
            data: object,
        ) -> CorrelationResultOut | SeriesCorrelationResultOut | TableCorrelationResultOut:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_any_correlation_result_out_type_0 = CorrelationResultOut.from_dict(data)

                return componentsschemas_any_correlation_result_out_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_any_correlation_result_out_type_1 = TableCorrelationResultOut.from_dict(data)

                return componentsschemas_any_correlation_result_out_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_any_correlation_result_out_type_2 = SeriesCorrelationResultOut.from_dict(data)

            return componentsschemas_any_correlation_result_out_type_2

        response_200 = _parse_response_200(response.json())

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
) -> Response[CorrelationResultOut | SeriesCorrelationResultOut | TableCorrelationResultOut | Problem]:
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
) -> Response[CorrelationResultOut | SeriesCorrelationResultOut | TableCorrelationResultOut | Problem]:
    """Metrics, series and provenance of a correlation (of a dyno file, or of a test series' points)

    Args:
        job_id (str):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CorrelationResultOut | SeriesCorrelationResultOut | TableCorrelationResultOut | Problem]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    job_id: str,
    *,
    client: AuthenticatedClient,
) -> CorrelationResultOut | SeriesCorrelationResultOut | TableCorrelationResultOut | Problem | None:
    """Metrics, series and provenance of a correlation (of a dyno file, or of a test series' points)

    Args:
        job_id (str):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CorrelationResultOut | SeriesCorrelationResultOut | TableCorrelationResultOut | Problem
    """

    return sync_detailed(
        job_id=job_id,
        client=client,
    ).parsed


async def asyncio_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient,
) -> Response[CorrelationResultOut | SeriesCorrelationResultOut | TableCorrelationResultOut | Problem]:
    """Metrics, series and provenance of a correlation (of a dyno file, or of a test series' points)

    Args:
        job_id (str):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[CorrelationResultOut | SeriesCorrelationResultOut | TableCorrelationResultOut | Problem]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    job_id: str,
    *,
    client: AuthenticatedClient,
) -> CorrelationResultOut | SeriesCorrelationResultOut | TableCorrelationResultOut | Problem | None:
    """Metrics, series and provenance of a correlation (of a dyno file, or of a test series' points)

    Args:
        job_id (str):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        CorrelationResultOut | SeriesCorrelationResultOut | TableCorrelationResultOut | Problem
    """

    return (
        await asyncio_detailed(
            job_id=job_id,
            client=client,
        )
    ).parsed
