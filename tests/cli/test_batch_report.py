"""`lgp report results.jsonl --out report.html`: one self-contained page about a real batch.

The batch: seed_lab with seeds 0 and 1 (solved) and planar2r_relay whose worker is made to die
(the test-only hook), so the page has solved tasks, error tasks, costs and stage times.
"""

from __future__ import annotations

import base64
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest
from cli_in_process import lgp_cli

from lgp.batch.worker import CRASH_ENV

REPO = Path(__file__).resolve().parents[2]
LAB = str(REPO / "models" / "seed_lab")
RELAY = str(REPO / "models" / "planar2r_relay")


@pytest.fixture(scope="module")
def results(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("report")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(CRASH_ENV, "planar2r_relay")
        proc = lgp_cli("batch", LAB, RELAY, "--seeds", "2", "--jobs", "2", "--out", "r.jsonl", cwd=folder)
    assert proc.returncode == 1 and "2/4 solved (0 already in r.jsonl, 2 errors)" in proc.stdout, proc.stderr
    return folder / "r.jsonl"


def test_the_report_is_one_page_with_four_plots_and_a_row_per_problem(results: Path, tmp_path: Path) -> None:
    proc = lgp_cli("report", results, "--out", "report.html", cwd=tmp_path)
    assert proc.returncode == 0 and "report report.html: 2 problems, 4 tasks, 2 solved" in proc.stdout
    page = (tmp_path / "report.html").read_text()
    images = re.findall(r'<img alt="([^"]+)" src="data:image/png;base64,([^"]+)">', page)
    assert [alt for alt, _ in images] == [
        "Success rate per problem", "Time to the first certified solution (all tasks)",
        "Cost of the best solution per problem",
        "Stage times of the best skeleton (median over solved seeds)"]
    assert all(base64.b64decode(png).startswith(b"\x89PNG") and len(png) > 5000 for _, png in images)
    assert not re.search(r'(src|href)="(?!data:)', page)  # nothing to fetch: no file, no network
    rows = dict(re.findall(r"<tr><td>(\w+)</td>(.*?)</tr>", page))
    assert rows.keys() == {"seed_lab", "planar2r_relay"}
    assert rows["seed_lab"].startswith("<td>2</td><td>2</td><td>2 solved</td>")
    assert rows["planar2r_relay"].startswith("<td>2</td><td>0</td><td>2 error</td>")
    assert "worker exited with code 9" in rows["planar2r_relay"]


def test_the_report_counts_the_newest_record_of_each_task(results: Path, tmp_path: Path) -> None:
    lines = results.read_text().splitlines()
    solved = next(json.loads(line) for line in lines if json.loads(line)["status"] == "solved")
    error = {"problem": solved["problem"], "path": solved["path"], "seed": solved["seed"], "status": "error",
             "reason": "a newer record", "certified": False, "times": {}}
    (tmp_path / "r.jsonl").write_text("\n".join(lines + [json.dumps(error)]) + "\n")
    proc = lgp_cli("report", "r.jsonl", "--out", "report.html", cwd=tmp_path)
    assert proc.returncode == 0 and "2 problems, 4 tasks, 1 solved" in proc.stdout


def test_no_records_is_bad_input_and_import_lgp_loads_no_matplotlib(tmp_path: Path) -> None:
    (tmp_path / "empty.jsonl").write_text("")
    proc = lgp_cli("report", "empty.jsonl", "--out", "report.html", cwd=tmp_path)
    assert proc.returncode == 2 and "empty.jsonl: no records" in proc.stderr
    assert not (tmp_path / "report.html").exists()
    check = "import sys, lgp, lgp.cli, lgp.batch_report; assert 'matplotlib' not in sys.modules, 'eager'"
    imports = subprocess.run([sys.executable, "-c", check], capture_output=True, text=True, check=False)
    assert imports.returncode == 0, imports.stderr
