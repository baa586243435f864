from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.job_out_kind import JobOutKind
from ..models.job_out_status import JobOutStatus
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.damper_used import DamperUsed
    from ..models.job_error import JobError
    from ..models.job_out_links import JobOutLinks


T = TypeVar("T", bound="JobOut")


@_attrs_define
class JobOut:
    """
    Attributes:
        attempts (int): Most runs any one task needed [-]; above 1 after a lost worker.
        created_at (datetime.datetime):
        damper (DamperUsed):
        finished_at (datetime.datetime | None):
        id (str):
        kind (JobOutKind):
        links (JobOutLinks):
        model_version (str):
        progress (float): Fraction done [-], 0 to 1: finished tasks and what the running ones reported at their last
            heartbeat.
        started_at (datetime.datetime | None):
        status (JobOutStatus):
        tasks (int): Worker tasks the job was split into [-].
        elapsed_s (float | None | Unset): Time since the job started running, or that it ran for when it has ended [s];
            null before it started.
        error (JobError | None | Unset): Problem details (RFC 9457) of a failed job.
        eta_s (float | None | Unset): Estimated time left [s], from the elapsed time and the progress so far; 0 once
            succeeded; null when unknown (not running, or no progress reported yet).
    """

    attempts: int
    created_at: datetime.datetime
    damper: DamperUsed
    finished_at: datetime.datetime | None
    id: str
    kind: JobOutKind
    links: JobOutLinks
    model_version: str
    progress: float
    started_at: datetime.datetime | None
    status: JobOutStatus
    tasks: int
    elapsed_s: float | None | Unset = UNSET
    error: JobError | None | Unset = UNSET
    eta_s: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.job_error import JobError  # noqa: PLC0415

        attempts = self.attempts

        created_at = self.created_at.isoformat()

        damper = self.damper.to_dict()

        finished_at: None | str
        if isinstance(self.finished_at, datetime.datetime):
            finished_at = self.finished_at.isoformat()
        else:
            finished_at = self.finished_at

        id = self.id

        kind = self.kind.value

        links = self.links.to_dict()

        model_version = self.model_version

        progress = self.progress

        started_at: None | str
        if isinstance(self.started_at, datetime.datetime):
            started_at = self.started_at.isoformat()
        else:
            started_at = self.started_at

        status = self.status.value

        tasks = self.tasks

        elapsed_s: float | None | Unset
        if isinstance(self.elapsed_s, Unset):
            elapsed_s = UNSET
        else:
            elapsed_s = self.elapsed_s

        error: dict[str, Any] | None | Unset
        if isinstance(self.error, Unset):
            error = UNSET
        elif isinstance(self.error, JobError):
            error = self.error.to_dict()
        else:
            error = self.error

        eta_s: float | None | Unset
        if isinstance(self.eta_s, Unset):
            eta_s = UNSET
        else:
            eta_s = self.eta_s

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "attempts": attempts,
                "created_at": created_at,
                "damper": damper,
                "finished_at": finished_at,
                "id": id,
                "kind": kind,
                "links": links,
                "model_version": model_version,
                "progress": progress,
                "started_at": started_at,
                "status": status,
                "tasks": tasks,
            }
        )
        if elapsed_s is not UNSET:
            field_dict["elapsed_s"] = elapsed_s
        if error is not UNSET:
            field_dict["error"] = error
        if eta_s is not UNSET:
            field_dict["eta_s"] = eta_s

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.damper_used import DamperUsed  # noqa: PLC0415
        from ..models.job_error import JobError  # noqa: PLC0415
        from ..models.job_out_links import JobOutLinks  # noqa: PLC0415

        d = dict(src_dict)
        attempts = d.pop("attempts")

        created_at = datetime.datetime.fromisoformat(d.pop("created_at"))

        damper = DamperUsed.from_dict(d.pop("damper"))

        def _parse_finished_at(data: object) -> datetime.datetime | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                finished_at_type_0 = datetime.datetime.fromisoformat(data)

                return finished_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None, data)

        finished_at = _parse_finished_at(d.pop("finished_at"))

        id = d.pop("id")

        kind = JobOutKind(d.pop("kind"))

        links = JobOutLinks.from_dict(d.pop("links"))

        model_version = d.pop("model_version")

        progress = d.pop("progress")

        def _parse_started_at(data: object) -> datetime.datetime | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                started_at_type_0 = datetime.datetime.fromisoformat(data)

                return started_at_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(datetime.datetime | None, data)

        started_at = _parse_started_at(d.pop("started_at"))

        status = JobOutStatus(d.pop("status"))

        tasks = d.pop("tasks")

        def _parse_elapsed_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        elapsed_s = _parse_elapsed_s(d.pop("elapsed_s", UNSET))

        def _parse_error(data: object) -> JobError | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                error_type_0 = JobError.from_dict(data)

                return error_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(JobError | None | Unset, data)

        error = _parse_error(d.pop("error", UNSET))

        def _parse_eta_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        eta_s = _parse_eta_s(d.pop("eta_s", UNSET))

        job_out = cls(
            attempts=attempts,
            created_at=created_at,
            damper=damper,
            finished_at=finished_at,
            id=id,
            kind=kind,
            links=links,
            model_version=model_version,
            progress=progress,
            started_at=started_at,
            status=status,
            tasks=tasks,
            elapsed_s=elapsed_s,
            error=error,
            eta_s=eta_s,
        )

        job_out.additional_properties = d
        return job_out

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
