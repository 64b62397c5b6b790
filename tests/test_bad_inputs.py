"""Bad inputs are refused before any computation, with a message that names the field
(issue 15: the count of silent acceptances stays at 0). One row per probe."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from servorepro.fileio import InputError, load_yaml
from servorepro.paths import CONFIG_PATH, REPO_ROOT
from servorepro.pipeline import load_config

CONFIG_TEXT = CONFIG_PATH.read_text(encoding="utf-8")


def _config_with(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "config.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def _replace(old: str, new: str) -> str:
    assert CONFIG_TEXT.count(old) == 1, old
    return CONFIG_TEXT.replace(old, new)


@pytest.mark.parametrize("text, message", [
    (CONFIG_TEXT + "results_dir: other\n", r"config.yaml:\d+:1: .*'results_dir' given twice"),
    (CONFIG_TEXT.replace("results_dir: results", "results_dir: &r results\nx: *r"),
     r"alias \*r is not allowed"),
    (_replace("results_dir: results", "results_dir: /tmp/out"), "results_dir"),
    (_replace("results_dir: results", "results_dir: ''"), "results_dir"),
    (_replace("results_dir: results", "results_dir: ../elsewhere"), "results_dir"),
    (_replace("results_dir: results", "results_dir: ."), "results_dir"),
    (_replace("results_dir: results", "results_dir: config"), "results_dir"),
    (CONFIG_TEXT.replace("results_dir: results", "results_dir: [results"),
     r"config.yaml:\d+:\d+: not valid YAML"),
])
def test_bad_config_is_refused_naming_the_place(tmp_path, text, message):
    with pytest.raises(InputError, match=message):
        load_config(_config_with(tmp_path, text))


def _edited(edit) -> str:
    data = yaml.safe_load(CONFIG_TEXT)
    edit(data)
    return yaml.safe_dump(data, allow_unicode=True)


def _set(path: str, value):
    """An edit setting the dotted config field ``path`` (list indices as numbers)."""
    *parents, last = path.split(".")

    def edit(data):
        node = data
        for key in parents:
            node = node[int(key)] if isinstance(node, list) else node[key]
        node[int(last) if isinstance(node, list) else last] = value

    return edit


# Values the schema allows one by one but that cannot mean what they say, or that ask for
# hours of work: refused by servorepro.config_checks before anything is computed.
@pytest.mark.parametrize("edit, message", [
    (_set("hirai.ch1_2.fig1_7.omega.start", 10.0), r"'hirai.ch1_2.fig1_7.omega': a grid "
     r"must increase; got start = 10.0 and stop = 10.0"),
    (_set("hirai.ch3.omega.stop", 0.01), r"'hirai.ch3.omega': a grid must increase"),
    (_set("sensitivity.frequency.log10_max", -3.0), r"'sensitivity.frequency': a grid "
     r"must increase; got log10_min = -3.0 and log10_max = -3.0"),
    (_set("railway.mass.ratio.stop", 0.1), r"'railway.mass.ratio': a grid must increase"),
    (_set("hydraulic.grid.tau", [0.3, 0.1, 0.2]), r"'hydraulic.grid.tau': the values of a "
     r"grid must increase strictly"),
    (_set("hydraulic.grid.R_f", [0.0, 0.5, 0.5]), r"'hydraulic.grid.R_f'"),
    (_set("hydraulic.sweep_chunks", 10000), r"'hydraulic.sweep_chunks': 10000 chunks for "
     r"2340 cases; allowed: 1 to 2340"),
    (_set("hydraulic.grid.tau", [0.1 * i for i in range(1, 300)]), r"'hydraulic.grid.tau': "
     r"299 values exceed limits.max_items = 200"),
    (lambda d: (d["rootshift"]["basin"]["alpha1"].update(num=2000),
                d["rootshift"]["basin"]["alpha2"].update(num=2000)),
     r"'rootshift.basin': alpha1 2000 x alpha2 2000 = 4,000,000 cases exceed "
     r"limits.max_points = 500,000"),
    (_set("limits", {"max_pointz": 10}), r"field 'limits': Additional properties"),
])
def test_config_that_cannot_mean_what_it_says_is_refused(tmp_path, edit, message):
    with pytest.raises(InputError, match=message):
        load_config(_config_with(tmp_path, _edited(edit)))


def test_a_deliberate_large_run_raises_the_limits(tmp_path):
    def edit(data):
        data["rootshift"]["basin"]["alpha1"]["num"] = 2000
        data["rootshift"]["basin"]["alpha2"]["num"] = 2000
        data["limits"] = {"max_points": 4_000_000}

    assert load_config(_config_with(tmp_path, _edited(edit)))["limits"]["max_points"]


def test_schema_messages_do_not_embed_huge_values(tmp_path):
    text = _edited(_set("rootshift.example1.K0", "x" * 100_000))
    with pytest.raises(InputError) as exc:
        load_config(_config_with(tmp_path, text))
    assert "rootshift/example1/K0" in str(exc.value) and len(str(exc.value)) < 2000


@pytest.mark.parametrize("value", [".nan", ".inf", "-.inf"])
def test_non_finite_numbers_are_refused_in_any_field(tmp_path, value):
    data = yaml.safe_load(CONFIG_TEXT)
    section = data["rootshift"]["example1"]
    section["K0"] = "PLACEHOLDER"
    text = yaml.safe_dump(data, allow_unicode=True).replace("PLACEHOLDER", value)
    with pytest.raises(InputError, match="rootshift/example1/K0' must be a finite number"):
        load_config(_config_with(tmp_path, text))


def test_alias_bomb_is_refused_at_once(tmp_path):
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{i}: &a{i} [*a{i-1}, *a{i-1}, *a{i-1}, *a{i-1}, *a{i-1}, *a{i-1}]"
              for i in range(1, 12)]
    path = _config_with(tmp_path, "\n".join(lines) + "\n")
    with pytest.raises(InputError, match=r"config.yaml:2:\d+: .*alias \*a0 is not allowed"):
        load_yaml(path)


def test_snakemake_path_reports_file_line_and_column(tmp_path):
    """The Snakefile reads the config with the same strict loader as the CLI."""
    for name in ("Snakefile", "workflow", "config"):
        src = REPO_ROOT / name
        dest = tmp_path / name
        if src.is_dir():
            subprocess.run(["cp", "-r", str(src), str(dest)], check=True)
        else:
            dest.write_bytes(src.read_bytes())
    (tmp_path / "config" / "config.yaml").write_text(CONFIG_TEXT + "results_dir: x\n",
                                                      encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-n"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode != 0
    assert "config/config.yaml:" in proc.stderr + proc.stdout
    assert "'results_dir' given twice" in proc.stderr + proc.stdout


def test_cli_refuses_outputs_locked_by_a_snakemake_run(tmp_path, monkeypatch, capsys):
    from servorepro import cli
    monkeypatch.chdir(tmp_path)
    locks = tmp_path / ".snakemake" / "locks"
    locks.mkdir(parents=True)
    (locks / "0.output.lock").write_text("results/rootshift/rootshift_fig1.csv\n")
    assert cli.main(["build", "rootshift_fig1"]) == 2
    assert "a Snakemake run holds" in capsys.readouterr().err
    assert not (tmp_path / "results").exists()


def test_cli_build_holds_a_snakemake_lock_while_it_writes(tmp_path, monkeypatch):
    from servorepro import cli
    monkeypatch.chdir(tmp_path)
    outputs = [tmp_path / "results" / "x.csv"]
    with cli.snakemake_lock(outputs):
        held = (tmp_path / ".snakemake" / "locks" / "0.output.lock").read_text()
        assert str(outputs[0]) in held
    assert not (tmp_path / ".snakemake" / "locks").exists()


def test_outputs_get_the_umask_mode_not_0600(tmp_path):
    import os

    from servorepro.fileio import write_text
    old = os.umask(0o022)
    try:
        write_text(tmp_path / "x.txt", "data")
    finally:
        os.umask(old)
    assert (tmp_path / "x.txt").stat().st_mode & 0o777 == 0o644


def test_temporaries_of_a_killed_writer_are_removed_and_user_files_kept(tmp_path):
    from servorepro.fileio import atomic_path

    target = tmp_path / "doc_fig1.check.csv"
    stale = tmp_path / ".doc_fig1.check.csv.k1ll3d_x.csv"  # what mkstemp names them
    mine = tmp_path / ".doc_fig1.check.csv.my-notes.csv"
    stale.write_text("half a file")
    mine.write_text("a user's file")
    with atomic_path(target) as tmp:
        tmp.write_text("id,status\n")
    assert target.read_text() == "id,status\n"
    assert not stale.exists() and mine.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == [mine.name, target.name]


def test_snakemake_path_runs_the_config_checks_before_any_job(tmp_path):
    """What the schema cannot say is refused at parse time too, with the CLI's message."""
    override = tmp_path / "override.yaml"
    override.write_text("hydraulic:\n  sweep_chunks: 9999\n", encoding="utf-8")
    proc = subprocess.run([sys.executable, "-m", "snakemake", "-n", "--configfile",
                           str(override)], cwd=REPO_ROOT, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode != 0
    assert "'hydraulic.sweep_chunks': 9999 chunks for 2340 cases" in proc.stderr + proc.stdout
