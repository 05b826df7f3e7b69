"""The README's two set-up commands pass on a machine without Chromium: the browser tests of
``fm report`` (tests/test_report_browser.py) then skip, saying why and what to install; under
``CI=true`` they fail instead (``.ci/run`` installs Chromium). Each case runs that module in a
fresh pytest with a PATH that holds no ``chromium`` and no ``chromedriver``."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from .conftest import ROOT

REASON = "chromium not found (apt-get install -y chromium chromium-driver)"
BROWSER_TESTS = 4  # the screenshot, the text, the PDF on A4 and on Letter


def _browser_tests(folder, ci: bool) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    env["PATH"] = str(folder)  # an empty folder: no browser, no driver
    if ci:
        env["CI"] = "true"
    argv = [sys.executable, "-m", "pytest", "-p", "no:cacheprovider", "-rs",
            "tests/test_report_browser.py"]  # fmt: skip
    return subprocess.run(argv, cwd=ROOT, env=env, capture_output=True, text=True, timeout=900)


@pytest.fixture(scope="module")
def bare(tmp_path_factory):
    return tmp_path_factory.mktemp("bare-path")


def test_without_chromium_the_browser_tests_skip_with_their_reason(bare):
    r = _browser_tests(bare, ci=False)
    assert r.returncode == 0, r.stdout + r.stderr
    skipped = [line for line in r.stdout.splitlines() if line.startswith("SKIPPED [")]
    assert skipped and all(line.endswith(REASON) for line in skipped), r.stdout
    assert f"1 passed, {BROWSER_TESTS} skipped" in r.stdout  # the check of the checker runs


def test_in_ci_without_chromium_the_browser_tests_fail(bare):
    r = _browser_tests(bare, ci=True)
    assert r.returncode == 1, r.stdout + r.stderr
    assert f"the browser tests must run in CI: {REASON}" in r.stdout, r.stdout
    assert f"1 passed, {BROWSER_TESTS} errors" in r.stdout and "skipped" not in r.stdout, r.stdout
