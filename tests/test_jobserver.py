"""The pre-imported job server: a served job writes exactly what an unserved one writes,
failures reach the job's status, stderr and log, a job runs in its own process whenever
the server cannot take it, a cancelled job's child is killed, and the server ends with
its run."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from servorepro import jobserver
from servorepro.catalog import config_slice, load_catalog, load_steps
from servorepro.jobclient import main, request_json
from servorepro.paths import CATALOG_PATH, REFERENCE_DIR, REPO_ROOT
from servorepro.pipeline import OUTPUT_EXTENSIONS, load_config, output_paths

SERVED = "job ran in the job server's child"


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """One server for the module, started from the repository root as the workflow does;
    yields the environment that names it."""
    saved = os.environ.get(jobserver.ENV)
    log = tmp_path_factory.mktemp("server") / "jobserver.log"
    cwd = os.getcwd()
    os.chdir(REPO_ROOT)
    try:
        proc = jobserver.start(log)
    finally:
        os.chdir(cwd)
    env = dict(os.environ)
    assert jobserver.server_socket() is not None, log.read_text()
    yield {"env": env, "process": proc, "log": log}
    jobserver.stop(proc)
    if saved is not None:
        os.environ[jobserver.ENV] = saved
    assert proc.poll() is not None


def request(name: str, results: Path, logs: Path) -> dict:
    item = load_catalog()[name]
    paths = output_paths(name, results, item.doc)
    return {"kind": "target", "rule": name, "log": str(logs / f"{name}.log"),
            "settings": config_slice(load_config()[item.doc], item.build["config"]),
            "reference": str(REFERENCE_DIR / f"{item.doc}.yaml"), "catalog": str(CATALOG_PATH),
            "outputs": {ext: str(paths[ext]) for ext in OUTPUT_EXTENSIONS}, "inputs": {}}


def client(req: dict, env: dict, timeout: float = 300) -> subprocess.CompletedProcess:
    """The command a workflow job runs (workflow/rules/common.smk, JOB)."""
    return subprocess.run([sys.executable, "-m", "servorepro.jobclient", request_json(req)],
                          env=env, cwd=REPO_ROOT, capture_output=True, timeout=timeout)


def test_served_job_writes_what_an_unserved_job_writes(server, tmp_path):
    name = "hirai_fig3_2"
    served = request(name, tmp_path / "served", tmp_path)
    proc = client(served, server["env"])
    assert proc.returncode == 0, proc.stderr.decode()
    assert SERVED in Path(served["log"]).read_text()
    own_env = {k: v for k, v in server["env"].items() if k != jobserver.ENV}
    alone = request(name, tmp_path / "alone", tmp_path / "alone")
    (tmp_path / "alone").mkdir(exist_ok=True)
    proc = client(alone, own_env)
    assert proc.returncode == 0, proc.stderr.decode()
    assert SERVED not in Path(alone["log"]).read_text()
    for ext in OUTPUT_EXTENSIONS:
        assert (Path(served["outputs"][ext]).read_bytes()
                == Path(alone["outputs"][ext]).read_bytes()), ext


def test_failing_served_job_exits_non_zero_with_its_traceback(server, tmp_path):
    req = request("hirai_fig3_2", tmp_path / "r", tmp_path)
    req["rule"] = "no_such_target"
    proc = client(req, server["env"])
    assert proc.returncode == 1
    assert "no_such_target" in proc.stderr.decode()  # the child's stderr is the client's
    log = Path(req["log"]).read_text()
    assert "Traceback" in log and SERVED in log
    assert not any(Path(p).exists() for p in req["outputs"].values())


def test_server_socket_names_only_a_ready_socket_on_this_host(server, tmp_path,
                                                             monkeypatch):
    host, _, path = server["env"][jobserver.ENV].partition(":")
    monkeypatch.setenv(jobserver.ENV, f"{host}:{path}")
    assert jobserver.server_socket() == Path(path)
    for value in (f"not-{host}:{path}", f"{host}:{tmp_path / 'missing.sock'}", "", host):
        monkeypatch.setenv(jobserver.ENV, value)
        assert jobserver.server_socket() is None, value


def test_server_refuses_a_job_with_other_import_time_settings(server, tmp_path):
    env = {**server["env"], "OPENBLAS_NUM_THREADS": "2"}  # takes effect at import
    req = request("hirai_fig3_2", tmp_path / "r", tmp_path)
    proc = client(req, env)
    assert proc.returncode == 0, proc.stderr.decode()
    assert SERVED not in Path(req["log"]).read_text()  # it ran in its own process
    assert Path(req["outputs"]["check.csv"]).exists()
    assert "hirai_fig3_2 runs in its own process" in server["log"].read_text()


def _children(pid: int) -> set[int]:
    path = Path(f"/proc/{pid}/task/{pid}/children")
    return {int(p) for p in path.read_text().split()}


def test_cancelled_job_kills_its_child(server, tmp_path):
    # the γ sweep takes tens of seconds: long enough to cancel mid-way
    step = "railway_gamma_sweep"
    meta = load_steps()[step]
    settings = config_slice(load_config()[meta["doc"]], meta["config"])
    req = {"kind": "step", "rule": step, "log": str(tmp_path / "step.log"),
           "settings": settings, "outputs": {"sweep": str(tmp_path / "sweep.csv")}}
    proc = subprocess.Popen([sys.executable, "-m", "servorepro.jobclient", request_json(req)],
                            env=server["env"], cwd=REPO_ROOT, stderr=subprocess.DEVNULL)
    server_pid = server["process"].pid
    deadline = time.monotonic() + 60
    while not _children(server_pid) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert _children(server_pid), "the job never started in the server"
    proc.send_signal(signal.SIGTERM)
    proc.wait(timeout=30)
    deadline = time.monotonic() + 20
    while _children(server_pid) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not _children(server_pid)
    assert not (tmp_path / "sweep.csv").exists()


def _alive(pid: int) -> bool:
    """Running (a zombie waiting for a reaper has ended)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except FileNotFoundError:
        return False
    return stat.rpartition(")")[2].split()[0] != "Z"


@pytest.mark.production
def test_server_ends_with_its_run(tmp_path):
    starter = ("import sys\nfrom servorepro import jobserver\n"
               f"p = jobserver.start({str(tmp_path / 'server.log')!r})\n"
               "print(p.pid, flush=True)\n")
    out = subprocess.run([sys.executable, "-c", starter], cwd=REPO_ROOT, capture_output=True,
                         text=True, timeout=120, check=True)
    pid = int(out.stdout.split()[-1])
    deadline = time.monotonic() + 10
    while _alive(pid) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not _alive(pid), "the server outlived the process that ran it"
    assert "ready" in (tmp_path / "server.log").read_text()


def test_check_job_fails_on_an_incomplete_check_file(tmp_path, own_logging):
    from servorepro import jobs
    from servorepro.reference import CHECK_COLUMNS

    header_only = tmp_path / "rootshift_fig3.check.csv"
    header_only.write_text(",".join(CHECK_COLUMNS) + "\n")
    req = {"kind": "check", "rule": "check", "log": str(tmp_path / "check.log"),
           "checks": {"rootshift_fig3": str(header_only)},
           "references": [str(REFERENCE_DIR / "rootshift.yaml")]}
    with pytest.raises(SystemExit) as exc:
        jobs.execute(req)
    assert exc.value.code == 1
    assert "rootshift_fig3" in (tmp_path / "check.log").read_text()


def test_unknown_job_kind_is_refused(tmp_path, own_logging):
    from servorepro import jobs

    with pytest.raises(ValueError, match=r"unknown; allowed: \['target', 'step', .*'gather'\]"):
        jobs.execute({"kind": "report", "rule": "x", "log": str(tmp_path / "x.log")})


@pytest.mark.parametrize("bad, where", [
    ({"settings": {"grid": (1, 2)}}, "request.settings.grid"),
    ({"settings": {0.3: 1}}, "request.settings: key 0.3"),
    ({"outputs": [Path("x")]}, r"request.outputs\[0\]"),
])
def test_job_request_refuses_what_json_would_change(bad, where):
    with pytest.raises(TypeError, match=where):
        request_json({"kind": "step", "rule": "x", "log": "x.log", **bad})


def test_job_request_round_trips():
    req = {"kind": "step", "rule": "x", "log": "x.log",
           "settings": {"tau": [0.3, 1e-300, 2.0 / 3.0], "n": 7, "on": True, "c_l": None,
                        "name": "減衰"}}
    assert json.loads(request_json(req)) == req


@pytest.mark.parametrize("argv", [[], ["{"], ['{"kind": "report"}'], ["{}", "{}"]])
def test_job_client_refuses_a_bad_command_line(argv):
    with pytest.raises(SystemExit, match="servorepro.jobclient"):
        main(argv)
