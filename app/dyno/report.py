"""One self-contained HTML page for a correlation: provenance, the metrics table and the figures.

The page needs nothing from outside: the style sheet is inline and the four figures
(:data:`app.dyno.figures.FIGURES`) are embedded as PNG data URIs, so it can be saved, mailed or
opened offline. Every value taken from the correlation or the context is escaped.

Context keys printed in the provenance block (in this order, each only when given; any other key
except ``title`` and ``figure_url`` is printed after them under its own name):
``correlation_id``, ``dyno_file_id``, ``dyno_file_name``, ``dyno_file_sha256``, ``team_id``,
``damper_name``, ``damper_id``, ``damper_version``, ``settings``, ``model_version``,
``created_at``. ``log_warnings`` of the correlation (the characterisation's warnings about the
measured log) are listed under the summary. ``figure_url`` is a ``str.format`` pattern with ``{name}`` and ``{fmt}``
(for the service: ``/v1/correlations/{id}/figures/{name}.{fmt}``); when given, each figure links to
its PNG and SVG version.

A correlation of a force-velocity table (``kind: "table"``, :mod:`app.dyno.table_correlate`) has no
time series and so no figures: its page gives the figures per direction and a table of the
points, measured against model.
"""

from __future__ import annotations

import base64
import json
import math
from datetime import datetime
from html import escape
from typing import Any

from app.dyno.correlate import BANDS, KNEE_BAND
from app.dyno.figures import FIGURES, TITLES, render_figure

PROVENANCE = (
    ("correlation_id", "Correlation"),
    ("dyno_file_id", "Dyno file id"),
    ("dyno_file_name", "Dyno file"),
    ("dyno_file_sha256", "Dyno file SHA-256"),
    ("team_id", "Team"),
    ("damper_name", "Damper"),
    ("damper_id", "Damper id"),
    ("damper_version", "Damper version"),
    ("settings", "Adjuster settings"),
    ("model_version", "Model version"),
    ("created_at", "Created"),
)
"""Context keys of the provenance block and their labels, in the order printed."""

METRICS = (
    # key, header, unit, decimals
    ("n", "n", "-", None),
    ("ssw_n2", "SSW", "N²", 0),
    ("s_w2_n2", "s<sub>w</sub>²", "N²", 1),
    ("rmse_n", "RMSE", "N", 2),
    ("mae_n", "MAE", "N", 2),
    ("max_error_n", "max |error|", "N", 2),
    ("r2", "R²", "-", 4),
    ("bias_n", "bias", "N", 2),
)
"""Columns of the metrics table. Header cells are trusted markup; everything else is escaped."""

_NOT_CONTEXT = {"title", "figure_url"}

_CSS = """
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; color: #222;
       max-width: 1000px; margin: 2em auto; padding: 0 1em; line-height: 1.4; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.2em; margin-top: 1.8em; border-bottom: 1px solid #ccc; padding-bottom: 0.2em; }
dl.provenance { display: grid; grid-template-columns: max-content 1fr; gap: 0.2em 1.2em; }
dl.provenance dt { font-weight: 600; }
dl.provenance dd { margin: 0; font-family: ui-monospace, Menlo, Consolas, monospace; font-size: 0.9em;
                   word-break: break-all; }
table.metrics { border-collapse: collapse; font-size: 0.9em; width: 100%; }
table.metrics th, table.metrics td { border: 1px solid #ccc; padding: 0.25em 0.5em; }
table.metrics td { text-align: right; font-variant-numeric: tabular-nums; }
table.metrics th { background: #f3f3f3; }
table.metrics th[scope=row] { text-align: left; font-weight: normal; }
table.metrics tr.direction th[scope=row], table.metrics tr.overall th[scope=row] { font-weight: 600; }
table.metrics tr.overall td, table.metrics tr.overall th[scope=row] { background: #eef4fb; }
.unit { font-weight: normal; color: #666; font-size: 0.85em; }
.note { color: #555; font-size: 0.85em; }
figure { margin: 1.5em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #444; }
figcaption a { margin-left: 0.6em; }
"""

_CHECK_SCRIPT = """<script>
window.addEventListener("load", function () {
  var images = Array.prototype.slice.call(document.images);
  var loaded = images.filter(function (img) { return img.complete && img.naturalWidth > 0; });
  document.body.dataset.images = String(images.length);
  document.body.dataset.loaded = String(loaded.length);
});
</script>"""


def format_value(value: object, decimals: int | None) -> str:
    """A metric as printed in the table: ``decimals`` after the point with thousands separators,
    an integer when ``decimals`` is None, scientific notation outside [1e-3, 1e9), an em dash for
    a missing or non-finite value."""
    if value is None or isinstance(value, bool) or not isinstance(value, (int, float)):
        return "—"
    if not math.isfinite(value):
        return "—"
    if decimals is None:
        return f"{int(value):,}"
    magnitude = abs(value)
    if magnitude and (magnitude < 1e-3 or magnitude >= 1e9):
        return f"{value:.3e}"
    return f"{value:,.{decimals}f}"


def _text(value: object) -> str:
    if isinstance(value, datetime):
        return value.isoformat()
    if isinstance(value, (dict, list, tuple)):
        return json.dumps(value, sort_keys=True, default=str)
    return str(value)


def _provenance(context: dict[str, Any]) -> str:
    rows = [(label, context[key]) for key, label in PROVENANCE if context.get(key) is not None]
    known = {key for key, _ in PROVENANCE} | _NOT_CONTEXT
    rows += [(str(key), value) for key, value in context.items() if key not in known and value is not None]
    if not rows:
        return '<p class="note">No provenance given.</p>'
    items = "\n".join(f"  <dt>{escape(label)}</dt><dd>{escape(_text(value))}</dd>" for label, value in rows)
    return f'<dl class="provenance">\n{items}\n</dl>'


def _band_label(band: str, knee_m_s: object) -> str:
    lo, hi = KNEE_BAND
    if isinstance(knee_m_s, (int, float)) and math.isfinite(knee_m_s):
        edges = f"{lo * knee_m_s:.3f}", f"{hi * knee_m_s:.3f}"
        return {
            "below_knee": f"below the knee (|v| &lt; {edges[0]} m/s)",
            "knee": f"knee ({edges[0]} to {edges[1]} m/s)",
            "above_knee": f"above the knee (|v| &gt; {edges[1]} m/s)",
        }.get(band, escape(band))
    return {"below_knee": "below the knee", "knee": "knee", "above_knee": "above the knee"}.get(band, escape(band))


def _metric_rows(correlation: dict[str, Any]) -> list[tuple[str, str, dict[str, Any] | None]]:
    """(row class, row label markup, metrics) in table order: overall, then each direction and its
    bands, then any further band keys the correlation carries."""
    by_band = correlation.get("by_band") or {}
    rows = [("overall", "all samples", correlation.get("overall"))]
    seen = set()
    for direction in ("compression", "rebound"):
        knee = correlation.get(f"knee_velocity_{direction}_m_s")
        if direction in by_band:
            rows.append(("direction", f"{direction}, all", by_band[direction]))
            seen.add(direction)
        for band in BANDS:
            key = f"{direction}.{band}"
            if key in by_band:
                rows.append(("band", f"{direction}, {_band_label(band, knee)}", by_band[key]))
                seen.add(key)
    rows += [("band", escape(str(key)), value) for key, value in by_band.items() if key not in seen]
    return rows


def _metrics_table(correlation: dict[str, Any]) -> str:
    header = "".join(
        f'<th scope="col">{title}<br><span class="unit">[{unit}]</span></th>' for _, title, unit, _ in METRICS
    )
    body = []
    for css, label, metrics in _metric_rows(correlation):
        if isinstance(metrics, dict):
            cells = "".join(
                f'<td data-metric="{key}">{escape(format_value(metrics.get(key), decimals))}</td>'
                for key, _, _, decimals in METRICS
            )
        else:
            cells = f'<td colspan="{len(METRICS)}" class="note">fewer than two samples</td>'
        body.append(f'<tr class="{css}"><th scope="row">{label}</th>{cells}</tr>')
    rows = "\n".join(body)
    return (
        f'<table class="metrics">\n<thead><tr><th scope="col">samples</th>{header}</tr></thead>\n'
        f"<tbody>\n{rows}\n</tbody>\n</table>"
    )


def _figure(correlation: dict[str, Any], name: str, figure_url: str | None) -> str:
    png = base64.b64encode(render_figure(correlation, name, "png")).decode("ascii")
    title = TITLES[name]
    links = ""
    if figure_url:
        links = "".join(
            f' <a href="{escape(figure_url.format(name=name, fmt=fmt))}">{fmt.upper()}</a>' for fmt in ("png", "svg")
        )
    return (
        f'<figure id="figure-{name}">\n<img src="data:image/png;base64,{png}" alt="{escape(title)}, '
        f'measured and model">\n<figcaption>{escape(title)}{links}</figcaption>\n</figure>'
    )


def _log_warnings(warnings: list[object]) -> str:
    """The characterisation's warnings about the measured log (sanity checks, time base, cycles)."""
    if not warnings:
        return ""
    items = "\n".join(f"<li>{escape(str(w))}</li>" for w in warnings)
    return f'<h2>Warnings about the log</h2>\n<ul class="warnings">\n{items}\n</ul>'


def render_report(correlation: dict[str, Any], context: dict[str, Any], include_check_script: bool = False) -> str:
    """The HTML report of one correlation (the dict of ``Correlation.to_dict()``).

    ``context`` carries the provenance (keys in :data:`PROVENANCE`), an optional ``title`` and an
    optional ``figure_url`` pattern (see the module docstring). ``include_check_script`` adds a
    tiny inline script that, once the page has loaded, writes the number of images and of images
    that decoded into ``data-images`` and ``data-loaded`` on ``<body>``; the page itself needs no
    script, so this is for tests in a browser only.
    """
    title = context.get("title") or "Damper model correlation"
    if context.get("correlation_id") is not None and not context.get("title"):
        title = f"{title} {context['correlation_id']}"
    if correlation.get("kind") == "table":
        return _table_report(correlation, context, str(title), include_check_script)
    figure_url = context.get("figure_url")
    overall = correlation.get("overall") or {}
    summary = (
        f"<p>{escape(format_value(overall.get('n'), None))} samples; RMSE "
        f"{escape(format_value(overall.get('rmse_n'), 2))} N, R² "
        f"{escape(format_value(overall.get('r2'), 4))}, bias "
        f"{escape(format_value(overall.get('bias_n'), 2))} N (measured - model).</p>"
    )
    figures = "\n".join(_figure(correlation, name, figure_url) for name in FIGURES)
    log_warnings = _log_warnings(correlation.get("log_warnings") or [])
    script = _CHECK_SCRIPT if include_check_script else ""
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{escape(str(title))}</title>
<style>{_CSS}</style>
{script}
</head>
<body>
<h1>{escape(str(title))}</h1>
{summary}
{log_warnings}
<h2>Provenance</h2>
{_provenance(context)}
<h2>Metrics</h2>
<p class="note">Error = measured - model force, both without their static (gas) force (thesis section 5.3).
SSW is the sum of squared errors (eq 5.7, squared), s<sub>w</sub>² = SSW / (n - 1) (eq 5.8); bias is the mean
error. Velocity is positive in compression. The knee band spans {KNEE_BAND[0]:g} to {KNEE_BAND[1]:g} times the
model's knee velocity of each direction.</p>
{_metrics_table(correlation)}
<h2>Figures</h2>
{figures}
</body>
</html>
"""


POINT_METRICS = (
    # key, header, unit, decimals
    ("n", "n", "-", None),
    ("rmse_n", "RMSE", "N", 2),
    ("bias_n", "bias", "N", 2),
    ("max_error_n", "max |error|", "N", 2),
    ("mean_abs_error_percent", "mean |error|", "%", 1),
    ("max_abs_error_percent", "max |error|", "%", 1),
)
"""Columns of a table correlation's metrics table (``app.dyno.pvp_points`` summary keys)."""
POINT_COLUMNS = (
    ("velocity_m_s", "peak velocity", "m/s", 3),
    ("measured_force_n", "measured", "N", 1),
    ("model_force_n", "model", "N", 1),
    ("error_n", "error", "N", 1),
    ("error_percent", "error", "%", 1),
)
"""Columns of the points table: each point's speed and forces without the static force."""


def _header(columns: tuple[tuple[str, str, str, int | None], ...]) -> str:
    return "".join(
        f'<th scope="col">{title}<br><span class="unit">[{unit}]</span></th>' for _, title, unit, _ in columns
    )


def _point_metrics(correlation: dict[str, Any]) -> str:
    by_direction = correlation.get("by_direction") or {}
    rows = [("overall", "all points", correlation.get("overall") or {})]
    rows += [("direction", d, by_direction.get(d) or {}) for d in ("compression", "rebound")]
    body = "\n".join(
        f'<tr class="{css}"><th scope="row">{label}</th>'
        + "".join(
            f'<td data-metric="{key}">{escape(format_value(m.get(key), decimals))}</td>'
            for key, _, _, decimals in POINT_METRICS
        )
        + "</tr>"
        for css, label, m in rows
    )
    return (
        f'<table class="metrics">\n<thead><tr><th scope="col">points</th>{_header(POINT_METRICS)}</tr></thead>\n'
        f"<tbody>\n{body}\n</tbody>\n</table>"
    )


def _points_table(correlation: dict[str, Any]) -> str:
    points = correlation.get("points") or {}
    body = []
    for direction in ("compression", "rebound"):
        for point in points.get(direction) or []:
            cells = "".join(
                f'<td data-column="{key}">{escape(format_value(point.get(key), decimals))}</td>'
                for key, _, _, decimals in POINT_COLUMNS
            )
            body.append(f'<tr><th scope="row">{direction}</th>{cells}</tr>')
    rows = "\n".join(body)
    return (
        f'<table class="metrics points">\n<thead><tr><th scope="col">direction</th>{_header(POINT_COLUMNS)}</tr>'
        f"</thead>\n<tbody>\n{rows}\n</tbody>\n</table>"
    )


def _table_report(correlation: dict[str, Any], context: dict[str, Any], title: str, include_check_script: bool) -> str:
    """The page of a force-velocity table's correlation: metrics per direction and the points."""
    overall = correlation.get("overall") or {}
    setting = escape(str(correlation.get("table_setting") or correlation.get("label") or ""))
    summary = (
        f"<p>Table setting {setting}: {escape(format_value(overall.get('n'), None))} points; RMSE "
        f"{escape(format_value(overall.get('rmse_n'), 2))} N, bias {escape(format_value(overall.get('bias_n'), 2))} N, "
        f"mean |error| {escape(format_value(overall.get('mean_abs_error_percent'), 1))} % (measured - model).</p>"
    )
    dropped = correlation.get("dropped_points") or []
    notes = [str(correlation.get("static_force_note") or "")]
    if dropped:
        notes.append(f"{len(dropped)} point(s) at zero speed left out: no sine test has that peak velocity.")
    note_html = "".join(f'<p class="note">{escape(n)}</p>' for n in notes if n)
    amplitude = escape(format_value(correlation.get("amplitude_m"), 4))
    script = _CHECK_SCRIPT if include_check_script else ""
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{escape(title)}</title>
<style>{_CSS}</style>
{script}
</head>
<body>
<h1>{escape(title)}</h1>
{summary}
{_log_warnings(correlation.get("log_warnings") or [])}
<h2>Provenance</h2>
{_provenance(context)}
<h2>Metrics</h2>
<p class="note">Each point is the force at one peak velocity; the model's is that of its sine test of amplitude
{amplitude} m at the same peak velocity (thesis section 2.3). Error = measured - model force, both without the
static (gas) force; % of the measured force's magnitude. Forces are positive in compression.</p>
{note_html}
{_point_metrics(correlation)}
<h2>Points</h2>
{_points_table(correlation)}
</body>
</html>
"""
