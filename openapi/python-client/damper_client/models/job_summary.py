from __future__ import annotations

import datetime
from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.job_summary_kind import JobSummaryKind
from ..models.job_summary_status import JobSummaryStatus
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.damper_used import DamperUsed
    from ..models.job_summary_links import JobSummaryLinks


T = TypeVar("T", bound="JobSummary")


@_attrs_define
class JobSummary:
    """A job in a list: what it is, how it stands and where its result is (``GET /v1/jobs/{id}``
    adds the progress, timing and attempts).

        Attributes:
            created_at (datetime.datetime):
            damper (DamperUsed):
            finished_at (datetime.datetime | None):
            id (str):
            kind (JobSummaryKind):
            links (JobSummaryLinks):
            model_version (str):
            started_at (datetime.datetime | None):
            status (JobSummaryStatus):
            error_title (None | str | Unset): Title of a failed job's problem.
    """

    created_at: datetime.datetime
    damper: DamperUsed
    finished_at: datetime.datetime | None
    id: str
    kind: JobSummaryKind
    links: JobSummaryLinks
    model_version: str
    started_at: datetime.datetime | None
    status: JobSummaryStatus
    error_title: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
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

        started_at: None | str
        if isinstance(self.started_at, datetime.datetime):
            started_at = self.started_at.isoformat()
        else:
            started_at = self.started_at

        status = self.status.value

        error_title: None | str | Unset
        if isinstance(self.error_title, Unset):
            error_title = UNSET
        else:
            error_title = self.error_title

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "created_at": created_at,
                "damper": damper,
                "finished_at": finished_at,
                "id": id,
                "kind": kind,
                "links": links,
                "model_version": model_version,
                "started_at": started_at,
                "status": status,
            }
        )
        if error_title is not UNSET:
            field_dict["error_title"] = error_title

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.damper_used import DamperUsed  # noqa: PLC0415
        from ..models.job_summary_links import JobSummaryLinks  # noqa: PLC0415

        d = dict(src_dict)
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

        kind = JobSummaryKind(d.pop("kind"))

        links = JobSummaryLinks.from_dict(d.pop("links"))

        model_version = d.pop("model_version")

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

        status = JobSummaryStatus(d.pop("status"))

        def _parse_error_title(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        error_title = _parse_error_title(d.pop("error_title", UNSET))

        job_summary = cls(
            created_at=created_at,
            damper=damper,
            finished_at=finished_at,
            id=id,
            kind=kind,
            links=links,
            model_version=model_version,
            started_at=started_at,
            status=status,
            error_title=error_title,
        )

        job_summary.additional_properties = d
        return job_summary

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
