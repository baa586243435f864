from http import HTTPStatus
from typing import Any
from urllib.parse import quote

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.get_simulation_characteristic_dpr_force_unit import GetSimulationCharacteristicDprForceUnit
from ...models.get_simulation_characteristic_dpr_length_unit import GetSimulationCharacteristicDprLengthUnit
from ...models.get_simulation_characteristic_dpr_positive_velocity import GetSimulationCharacteristicDprPositiveVelocity
from ...models.problem import Problem
from ...types import UNSET, Response, Unset


def _get_kwargs(
    job_id: str,
    *,
    length_unit: GetSimulationCharacteristicDprLengthUnit | Unset = GetSimulationCharacteristicDprLengthUnit.MM,
    force_unit: GetSimulationCharacteristicDprForceUnit | Unset = GetSimulationCharacteristicDprForceUnit.NEWTON,
    positive_velocity: GetSimulationCharacteristicDprPositiveVelocity
    | Unset = GetSimulationCharacteristicDprPositiveVelocity.EXTENSION,
) -> dict[str, Any]:

    params: dict[str, Any] = {}

    json_length_unit: str | Unset = UNSET
    if not isinstance(length_unit, Unset):
        json_length_unit = length_unit.value

    params["length_unit"] = json_length_unit

    json_force_unit: str | Unset = UNSET
    if not isinstance(force_unit, Unset):
        json_force_unit = force_unit.value

    params["force_unit"] = json_force_unit

    json_positive_velocity: str | Unset = UNSET
    if not isinstance(positive_velocity, Unset):
        json_positive_velocity = positive_velocity.value

    params["positive_velocity"] = json_positive_velocity

    params = {k: v for k, v in params.items() if v is not UNSET and v is not None}

    _kwargs: dict[str, Any] = {
        "method": "get",
        "url": "/v1/simulations/{job_id}/characteristic.dpr".format(
            job_id=quote(str(job_id), safe=""),
        ),
        "params": params,
    }

    return _kwargs


def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Problem | str | None:
    if response.status_code == 200:
        response_200 = response.text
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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[Problem | str]:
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
    length_unit: GetSimulationCharacteristicDprLengthUnit | Unset = GetSimulationCharacteristicDprLengthUnit.MM,
    force_unit: GetSimulationCharacteristicDprForceUnit | Unset = GetSimulationCharacteristicDprForceUnit.NEWTON,
    positive_velocity: GetSimulationCharacteristicDprPositiveVelocity
    | Unset = GetSimulationCharacteristicDprPositiveVelocity.EXTENSION,
) -> Response[Problem | str]:
    """The peak-velocity characteristic of a finished simulation as an Adams/Car damper file (.dpr)

    Args:
        job_id (str):
        length_unit (GetSimulationCharacteristicDprLengthUnit | Unset): LENGTH of the file's
            [UNITS]: velocities are written in LENGTH per second. Default:
            GetSimulationCharacteristicDprLengthUnit.MM.
        force_unit (GetSimulationCharacteristicDprForceUnit | Unset): FORCE of the file's [UNITS].
            Default: GetSimulationCharacteristicDprForceUnit.NEWTON.
        positive_velocity (GetSimulationCharacteristicDprPositiveVelocity | Unset): Which
            direction the file's velocity and force are positive in: extension (rebound, the rate of
            change of the damper's length, as Adams/Car reads it) or compression (the thesis's sign).
            Default: GetSimulationCharacteristicDprPositiveVelocity.EXTENSION.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | str]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
        length_unit=length_unit,
        force_unit=force_unit,
        positive_velocity=positive_velocity,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    job_id: str,
    *,
    client: AuthenticatedClient,
    length_unit: GetSimulationCharacteristicDprLengthUnit | Unset = GetSimulationCharacteristicDprLengthUnit.MM,
    force_unit: GetSimulationCharacteristicDprForceUnit | Unset = GetSimulationCharacteristicDprForceUnit.NEWTON,
    positive_velocity: GetSimulationCharacteristicDprPositiveVelocity
    | Unset = GetSimulationCharacteristicDprPositiveVelocity.EXTENSION,
) -> Problem | str | None:
    """The peak-velocity characteristic of a finished simulation as an Adams/Car damper file (.dpr)

    Args:
        job_id (str):
        length_unit (GetSimulationCharacteristicDprLengthUnit | Unset): LENGTH of the file's
            [UNITS]: velocities are written in LENGTH per second. Default:
            GetSimulationCharacteristicDprLengthUnit.MM.
        force_unit (GetSimulationCharacteristicDprForceUnit | Unset): FORCE of the file's [UNITS].
            Default: GetSimulationCharacteristicDprForceUnit.NEWTON.
        positive_velocity (GetSimulationCharacteristicDprPositiveVelocity | Unset): Which
            direction the file's velocity and force are positive in: extension (rebound, the rate of
            change of the damper's length, as Adams/Car reads it) or compression (the thesis's sign).
            Default: GetSimulationCharacteristicDprPositiveVelocity.EXTENSION.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | str
    """

    return sync_detailed(
        job_id=job_id,
        client=client,
        length_unit=length_unit,
        force_unit=force_unit,
        positive_velocity=positive_velocity,
    ).parsed


async def asyncio_detailed(
    job_id: str,
    *,
    client: AuthenticatedClient,
    length_unit: GetSimulationCharacteristicDprLengthUnit | Unset = GetSimulationCharacteristicDprLengthUnit.MM,
    force_unit: GetSimulationCharacteristicDprForceUnit | Unset = GetSimulationCharacteristicDprForceUnit.NEWTON,
    positive_velocity: GetSimulationCharacteristicDprPositiveVelocity
    | Unset = GetSimulationCharacteristicDprPositiveVelocity.EXTENSION,
) -> Response[Problem | str]:
    """The peak-velocity characteristic of a finished simulation as an Adams/Car damper file (.dpr)

    Args:
        job_id (str):
        length_unit (GetSimulationCharacteristicDprLengthUnit | Unset): LENGTH of the file's
            [UNITS]: velocities are written in LENGTH per second. Default:
            GetSimulationCharacteristicDprLengthUnit.MM.
        force_unit (GetSimulationCharacteristicDprForceUnit | Unset): FORCE of the file's [UNITS].
            Default: GetSimulationCharacteristicDprForceUnit.NEWTON.
        positive_velocity (GetSimulationCharacteristicDprPositiveVelocity | Unset): Which
            direction the file's velocity and force are positive in: extension (rebound, the rate of
            change of the damper's length, as Adams/Car reads it) or compression (the thesis's sign).
            Default: GetSimulationCharacteristicDprPositiveVelocity.EXTENSION.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | str]
    """

    kwargs = _get_kwargs(
        job_id=job_id,
        length_unit=length_unit,
        force_unit=force_unit,
        positive_velocity=positive_velocity,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    job_id: str,
    *,
    client: AuthenticatedClient,
    length_unit: GetSimulationCharacteristicDprLengthUnit | Unset = GetSimulationCharacteristicDprLengthUnit.MM,
    force_unit: GetSimulationCharacteristicDprForceUnit | Unset = GetSimulationCharacteristicDprForceUnit.NEWTON,
    positive_velocity: GetSimulationCharacteristicDprPositiveVelocity
    | Unset = GetSimulationCharacteristicDprPositiveVelocity.EXTENSION,
) -> Problem | str | None:
    """The peak-velocity characteristic of a finished simulation as an Adams/Car damper file (.dpr)

    Args:
        job_id (str):
        length_unit (GetSimulationCharacteristicDprLengthUnit | Unset): LENGTH of the file's
            [UNITS]: velocities are written in LENGTH per second. Default:
            GetSimulationCharacteristicDprLengthUnit.MM.
        force_unit (GetSimulationCharacteristicDprForceUnit | Unset): FORCE of the file's [UNITS].
            Default: GetSimulationCharacteristicDprForceUnit.NEWTON.
        positive_velocity (GetSimulationCharacteristicDprPositiveVelocity | Unset): Which
            direction the file's velocity and force are positive in: extension (rebound, the rate of
            change of the damper's length, as Adams/Car reads it) or compression (the thesis's sign).
            Default: GetSimulationCharacteristicDprPositiveVelocity.EXTENSION.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | str
    """

    return (
        await asyncio_detailed(
            job_id=job_id,
            client=client,
            length_unit=length_unit,
            force_unit=force_unit,
            positive_velocity=positive_velocity,
        )
    ).parsed
