"""The numbers in README.md and docs/ are those the runs give.

Every generated block (`cablerobot.docs`) is rendered again from this
session's scenario runs (the fixtures `s1_runs` ... shared with
test_scenarios.py), the S3 variants, the plant's accuracy run, the
committed model descriptions and the campaign rows of docs/data/, and must
equal the committed text; `python -m cablerobot.docs` rewrites them. The
campaign rows themselves take minutes to make, so a sample of them is run
again here: the paper's weights of the Pareto campaign are S2, run 0 of the
Monte-Carlo campaign is S3, and a few more rows (among them the worst run
the README shows) are rerun in this process; each must give the committed
figures to the digits the README shows (`python -m cablerobot.docs
--campaigns` makes new rows).
"""

from __future__ import annotations

import re

import pytest

from cablerobot import docs
from cablerobot.campaign import montecarlo, pareto, worker
from cablerobot.paths import ROOT
from cablerobot.scenarios import s2_sway, s3_tracking


@pytest.fixture(scope="module")
def sources(s1_runs, s2_runs, s3_runs, s4_runs):
    return docs.Sources(s1=s1_runs, s2=s2_runs, s3=s3_runs, s4=s4_runs)


def test_every_generated_block_is_what_the_runs_give(sources):
    diffs = docs.update(sources, write=False)
    assert not diffs, (
        "README.md or docs/ differ from what this build gives; regenerate them with "
        f"`{docs.COMMAND}` and review the change:\n" + "\n".join(diffs.values())
    )


def test_the_check_catches_a_changed_number(sources, tmp_path):
    """The check is not vacuous: one digit changed in a copy of the README is found."""
    for f in docs.FILES:
        (tmp_path / f).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / f).write_text((ROOT / f).read_text())
    readme = tmp_path / "README.md"
    text = readme.read_text()
    s1 = re.search(r"<!-- generated: s1 .*?-->\n(.*?)<!-- end: s1 -->", text, re.S)
    assert s1, "README.md has no generated S1 block"
    changed = s1.group(1).replace("4.62", "4.63", 1)
    assert changed != s1.group(1)
    readme.write_text(text.replace(s1.group(1), changed))
    diffs = docs.update(sources, root=tmp_path, write=False)
    assert list(diffs) == ["README.md"] and "4.63" in diffs["README.md"]


def g4(x) -> str:
    return f"{x:.4g}"


def test_pareto_rows_belong_to_this_build(sources, s2_runs):
    rows = sources.pareto
    for label, committed in pareto.default_energies(rows).items():
        fresh = s2_sway.energies(s2_runs[label])
        for key in ("E_u", "E_phi"):
            assert g4(fresh[key]) == g4(committed[key]), (
                f"{label} at the paper's weights: {key} {fresh[key]} now, {committed[key]} in docs/data/pareto.csv; "
                f"rerun the campaigns: `{docs.COMMAND} --campaigns`"
            )
    files = worker.local_files()
    digests = worker.add_files(files)
    try:
        for label in s2_sway.CONTROLLERS:  # the first and the last point of each front the README shows
            front = pareto.fronts(rows)[label]
            for r in (front[0], front[-1]):
                fresh = worker.run_task(pareto.task_from_params(r, digests))
                for key in pareto.METRICS:
                    assert g4(fresh[key]) == g4(r[key]), f"{label} {r['sway_scale']:.3g}/{r['input_scale']:.3g}: {key}"
    finally:
        worker.free_instances()


def test_montecarlo_rows_belong_to_this_build(sources, s3_runs):
    rows = sources.montecarlo
    by_mode = {c: label for label, c in s3_tracking.CONTROLLERS.items()}
    for r in rows:
        if r["run"] == 0:
            fresh = s3_tracking.summary(s3_runs[by_mode[r["mode"]]])
            for key in montecarlo.METRICS:
                assert g4(fresh[key]) == g4(r[key]), (
                    f"run 0, {r['controller']}: {key} {fresh[key]} now, {r[key]} in docs/data/montecarlo.csv; "
                    f"rerun the campaigns: `{docs.COMMAND} --campaigns`"
                )
    sample = [montecarlo.worst(rows, "J"), next(r for r in rows if r["run"] == 7 and r["mode"] == 2)]
    files = worker.local_files()
    digests = worker.add_files(files)
    try:
        for r in sample:
            fresh = worker.run_task(montecarlo.task_from_params(r, digests))
            assert fresh["status"] == "ok", fresh["message"]
            for key in montecarlo.METRICS:
                assert g4(fresh[key]) == g4(r[key]), f"run {r['run']}, {r['controller']}: {key}"
    finally:
        worker.free_instances()


def test_no_file_points_outside_the_repository():
    """The documentation the code and the docs cite is in docs/: no path of
    the original specification's folder is left anywhere in the sources."""
    import subprocess

    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    spec = re.compile(r"\bspec/[\w-]+\.md")
    bare = re.compile(r"(?<![\w/.-])(scenarios|cable-robot|fmu-interface)\.md")  # not docs/scenarios.md
    found = []
    for f in files:
        path = ROOT / f
        if path.suffix not in (".md", ".py", ".rs", ".toml", ".sh", ".txt") or not path.is_file():
            continue
        in_docs = f.startswith("docs/")  # there, a bare name is the file next door
        for i, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            hits = spec.findall(line)
            hits += [m.group(0) for m in bare.finditer(line) if not (in_docs and (ROOT / "docs" / m.group(0)).exists())]
            found += [f"{f}:{i}: {h}" for h in hits]
    assert not found, "references to files outside the repository:\n" + "\n".join(found)
