"""The HTML report in a real browser (headless Chromium driven by Playwright): the front page
shows the introduction and the outcome counts at the top without scrolling, a figure names
the rule that made it, its data and checks sit beside it, figures are in numeric order, and
no request leaves the file.

The report comes from a real Snakemake run of a tiny results set: a scratch copy of the
workflow whose catalog keeps the build blocks of four cheap targets only (the others are
ledger rows without a rule), run completely (targets, ledger, checks), then
``snakemake --report`` as scripts/reproduce.sh runs it.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from servorepro.paths import REPO_ROOT

pytestmark = pytest.mark.production

SNAKEMAKE = [sys.executable, "-m", "snakemake"]
# Fig 1.6 and Fig 1.10 of hirai: a text sort would put 1.10 first.
BUILT = ["rootshift_fig1", "rootshift_fig3", "hirai_fig1_6", "hirai_fig1_10"]
VIEWPORT = {"width": 1400, "height": 900}
NAV = "nav.h-screen"  # the report's side menu
CHROMIUM = os.environ.get("SERVOREPRO_CHROMIUM") or shutil.which("chromium")
# Where a page may load from: the report itself and what it embeds.
LOCAL_SCHEMES = ("file:", "data:", "blob:", "about:")


def _tiny_workdir(dest: Path) -> Path:
    for name in ("Snakefile", "workflow", "config"):
        src = REPO_ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, dest / name)
    catalog_path = dest / "config" / "catalog.yaml"
    catalog = yaml.safe_load(catalog_path.read_text(encoding="utf-8"))
    for item in catalog["items"]:
        if item["target"] not in BUILT:
            item.pop("build", None)
    catalog_path.write_text(yaml.safe_dump(catalog, allow_unicode=True, sort_keys=False),
                            encoding="utf-8")
    return dest


def _snakemake(workdir: Path, *args: str) -> None:
    proc = subprocess.run([*SNAKEMAKE, *args], cwd=workdir, capture_output=True, text=True,
                          timeout=1200)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]


@pytest.fixture(scope="module")
def report(tmp_path_factory) -> Path:
    workdir = _tiny_workdir(tmp_path_factory.mktemp("tiny"))
    _snakemake(workdir, "-c2")
    _snakemake(workdir, "--report", "results/report.html",
               "--report-stylesheet", "workflow/report/style.css")
    return workdir / "results" / "report.html"


@pytest.fixture(scope="module")
def browser():
    if CHROMIUM is None:
        pytest.skip("no chromium on PATH (apt-get install chromium, or set "
                    "SERVOREPRO_CHROMIUM to its path)")
    sync_api = pytest.importorskip("playwright.sync_api",
                                   reason="playwright not installed (pip install playwright)")
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        yield browser
        browser.close()


@pytest.fixture
def page(browser, report):
    """The report opened in a fresh page; every request that is not local is refused and
    recorded in ``page.remote_requests``."""
    context = browser.new_context(viewport=VIEWPORT)
    remote: list[str] = []

    def route(r):
        if r.request.url.startswith(LOCAL_SCHEMES):
            r.continue_()
        else:
            remote.append(r.request.url)
            r.abort()

    context.route("**/*", route)
    page = context.new_page()
    page.remote_requests = remote
    page.goto(report.as_uri())
    page.locator(NAV).get_by_text("Workflow", exact=True).wait_for(timeout=120_000)
    yield page
    context.close()


def _in_viewport(locator) -> bool:
    box = locator.bounding_box()
    return (box is not None and box["y"] >= 0 and box["x"] >= 0
            and box["y"] + box["height"] <= VIEWPORT["height"]
            and box["x"] + box["width"] <= VIEWPORT["width"])


def _nav_entries(page) -> list[str]:
    return [t.strip() for t in page.locator(f"{NAV} ul li a span").all_inner_texts()]


def test_front_page_shows_intro_and_counts_without_scrolling(page):
    intro = page.get_by_text("Reproduction of five Japanese control-engineering reports")
    assert intro.is_visible() and _in_viewport(intro)
    table = page.locator("table", has_text="partly-reproduced").first
    assert table.is_visible() and _in_viewport(table)
    all_row = table.locator("tr", has_text="all").last
    assert _in_viewport(all_row)
    assert page.get_by_text("How to read it").is_visible()
    # The side menu leaves most of the window to the content (short category names).
    assert page.locator(NAV).bounding_box()["width"] < 0.3 * VIEWPORT["width"]
    assert page.remote_requests == []


def test_categories_are_the_documents_and_figures_sort_numerically(page):
    nav = page.locator(NAV)
    assert {"hirai", "rootshift"} <= set(_nav_entries(page))
    nav.get_by_text("hirai", exact=True).click()
    entries = _nav_entries(page)
    assert entries == ["Document ledger", "Fig 01.06", "Fig 01.10"], entries
    assert page.remote_requests == []


def test_figure_names_its_rule_and_has_its_data_and_checks_beside_it(page):
    nav = page.locator(NAV)
    nav.get_by_text("rootshift", exact=True).click()
    nav.get_by_text("Fig 03", exact=True).click()
    rows = nav.locator("tbody tr")
    assert rows.all_inner_texts() and [r.split("\n")[0].strip() for r in
                                       rows.all_inner_texts()] == [
        "1 figure", "2 data (CSV)", "3 reference checks (CSV)"]
    figure = nav.locator("tr", has_text="1 figure")
    figure.locator("a").nth(0).click()  # view
    image = page.locator("img[src^='data:image/png']")
    image.wait_for()
    assert image.evaluate("img => img.naturalWidth") > 100
    figure.locator("a").nth(1).click()  # information
    heading = nav.get_by_text("Snakemake rule", exact=True)
    heading.wait_for()
    assert nav.locator("li", has_text="rootshift_fig3").count() >= 1
    assert "rootshift_fig3" in nav.inner_text() and " all\n" not in nav.inner_text()
    assert "reproduced" in nav.inner_text()  # the caption states the outcome
    assert page.remote_requests == []


def test_document_ledger_opens_inside_the_report(page):
    nav = page.locator(NAV)
    nav.get_by_text("rootshift", exact=True).click()
    nav.get_by_text("Document ledger", exact=True).click()
    nav.locator("tr", has_text="ledger").locator("a").nth(0).click()
    frame = page.frame_locator("iframe")
    assert frame.get_by_text("Coverage:").first.is_visible()
    assert frame.locator("td", has_text="rootshift_fig3").count() == 1
    assert frame.locator("td", has_text="pending").count() >= 1  # rootshift_fig2, basin
    assert page.remote_requests == []
