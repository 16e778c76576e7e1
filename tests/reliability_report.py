"""A pytest plugin: robustness tests record what they tried; --reliability-report writes it.

make reliability   # runs the suite and writes docs/reliability.md
"""

from __future__ import annotations

import datetime
import platform
from pathlib import Path

import pytest

RECORDS: dict = {}  # test nodeid -> list of (what, number)
OUTCOMES: dict = {}


def pytest_addoption(parser):
    parser.addoption("--reliability-report", default=None, help="write the robustness figures to this file")


@pytest.fixture
def reliability(request):
    """record(what, number): one figure for docs/reliability.md, e.g. ('fuzzed documents', 3000)."""

    def record(what, number):
        RECORDS.setdefault(request.node.nodeid, []).append((what, number))

    return record


def pytest_runtest_logreport(report):
    if report.when == "call" or (report.when == "setup" and report.outcome != "passed"):
        OUTCOMES[report.nodeid] = report.outcome


def pytest_sessionfinish(session, exitstatus):
    path = session.config.getoption("--reliability-report")
    if not path:
        return
    failed = [n for n, o in OUTCOMES.items() if o == "failed"]
    lines = [
        "# Reliability",
        "",
        f"Produced by `make reliability` on {datetime.date.today()} ({platform.machine()}, "
        f"{len(OUTCOMES)} tests run, {len(failed)} failed). Each row is what one robustness test tried.",
        "",
        "| test | what was tried | number | result |",
        "|---|---|---|---|",
    ]
    for nodeid, rows in sorted(RECORDS.items()):
        for what, number in rows:
            n = f"{number:g}" if isinstance(number, float) else str(number)
            lines.append(f"| `{nodeid.split('::')[-1]}` | {what} | {n} | {OUTCOMES.get(nodeid, 'not run')} |")
    lines += ["", "## Failures", ""] + ([f"- `{n}`" for n in failed] or ["none"])
    Path(path).write_text("\n".join(lines) + "\n")
