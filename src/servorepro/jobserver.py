"""A pre-imported process that runs a local workflow run's jobs, so no job pays the imports.

Every job imports numpy, scipy, pandas and matplotlib, and the railway's also
python-control and cvxpy: 1 to 2.5 s of start-up, most of a typical 2-3 s job. A local
Snakemake run therefore starts one server (``workflow/Snakefile``, ``onstart``), which
imports every builder module once and then forks a child per job; the child inherits the
imports. A job's client (:mod:`servorepro.jobclient`) sends its request
(:mod:`servorepro.jobs`), working directory, environment and stdout/stderr over a Unix
socket, and exits with the child's exit status.

Each child is a fresh fork of the pristine server, so nothing one job does reaches
another; the server runs one thread only (forking is safe) and holds the code as it was
when the run started. A job runs in its own process instead whenever no server answers or
the server is not the same Python, package and thread settings as the job: on another node
of a cluster, while the server is still importing, or when ``SERVOREPRO_JOB_SERVER`` is not
set (``servorepro build``, cluster runs). When Snakemake cancels a job, the closed
connection makes the server kill the child; when Snakemake dies, the server exits.

Snakemake's ``benchmark:`` file of a served job counts the client only (its wall time is
the job's); the child's CPU time and peak memory are appended to the job's log.
"""

from __future__ import annotations

import contextlib
import json
import os
import pickle
import select
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time
import traceback
from pathlib import Path
from typing import Any

from . import jobs

ENV = "SERVOREPRO_JOB_SERVER"
"""Environment variable naming the server of this run: ``<hostname>:<socket path>``."""

# Environment that must be equal in server and job (it takes effect at import time).
_IMPORT_TIME_ENV = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                    "PYTHONHASHSEED", "MPLBACKEND")
_HEADER = struct.Struct("!Q")


# ------------------------------------------------------------------------------ client

def run(request: jobs.Request) -> int:
    """Run a job in this run's server if one answers, else in this process.

    Parameters
    ----------
    request : dict
        The job (:mod:`servorepro.jobs`).

    Returns
    -------
    int
        The exit status for the job's command: 0 on success; a served job's non-zero status
        (its traceback is already on stderr and in its log).

    Raises
    ------
    Exception
        Whatever the job raises when it runs in this process.
    RuntimeError
        When the server dies while it runs the job.
    """
    path = server_socket()
    if path is not None:
        status = _run_served(path, request)
        if status is not None:
            return status
    jobs.execute(request)
    return 0


def server_socket() -> Path | None:
    """The socket of this run's server when ``SERVOREPRO_JOB_SERVER`` names one on this
    host that is ready (it appears once the server has imported everything)."""
    host, _, path = os.environ.get(ENV, "").partition(":")
    if not path or host != socket.gethostname() or not Path(path).exists():
        return None
    return Path(path)


def _identity() -> dict[str, Any]:
    """What server and job must share for a served job to equal an unserved one."""
    return {"python": os.path.realpath(sys.executable),
            "package": os.path.realpath(Path(__file__).parent),
            "env": {k: os.environ.get(k) for k in _IMPORT_TIME_ENV}}


def _run_served(path: Path, request: jobs.Request) -> int | None:
    """Exit status of the served job, or None when the server did not take it."""
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    with sock:
        try:
            sock.connect(str(path))
            payload = pickle.dumps({"request": request, "cwd": os.getcwd(),
                                    "env": dict(os.environ), "identity": _identity()})
            socket.send_fds(sock, [_HEADER.pack(len(payload))],
                            [sys.stdout.fileno(), sys.stderr.fileno()])
            sock.sendall(payload)
            reader = sock.makefile("rb")
            started = _read_reply(reader)
        except OSError:
            return None
        if started is None or "pid" not in started:
            return None  # refused (another Python or package) or gone before the fork
        done = _read_reply(reader)
    if done is None:
        raise RuntimeError(f"the job server at {path} stopped while it ran {request['kind']} "
                           f"{request['rule']} (child pid {started['pid']})")
    with open(request["log"], "a", encoding="utf-8") as log:
        log.write(f"job ran in the job server's child (pid {started['pid']}): CPU "
                  f"{done['cpu_s']:.2f} s, max RSS {done['maxrss_mb']:.0f} MB\n")
    return int(done["status"])


def _read_reply(reader: Any) -> dict[str, Any] | None:
    line = reader.readline()
    return json.loads(line) if line.endswith(b"\n") else None


# ------------------------------------------------------------------------- lifecycle

def start(log_file: str | Path, wait: float = 60.0) -> subprocess.Popen:
    """Start this run's server, wait until it is ready, and name it in
    ``SERVOREPRO_JOB_SERVER`` for the jobs.

    Waiting (a few seconds of imports) costs less than the first jobs importing everything
    themselves while the server does the same on the same cores.

    Parameters
    ----------
    log_file : str or Path
        Where the server writes its own messages (not the jobs').
    wait : float
        Longest wait for the server to be ready, s; after it (or when the server exits),
        the jobs run in their own processes until the socket appears.

    Returns
    -------
    subprocess.Popen
        The server process; stop it with :func:`stop`.
    """
    jobs.one_blas_thread()  # the server's setting, inherited by the jobs started after
    folder = Path(tempfile.mkdtemp(prefix="servorepro-jobs-"))  # private (mode 0700)
    path = folder / "jobs.sock"
    Path(log_file).parent.mkdir(parents=True, exist_ok=True)
    with open(log_file, "w", encoding="utf-8") as log:
        process = subprocess.Popen(
            [sys.executable, "-m", "servorepro.jobserver", str(path), str(os.getpid())],
            stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT,
            start_new_session=True)  # Ctrl-C reaches Snakemake and the jobs, not the server
    deadline = time.monotonic() + wait
    while not path.exists() and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    os.environ[ENV] = f"{socket.gethostname()}:{path}"
    return process


def stop(process: subprocess.Popen) -> None:
    """Stop a server started by :func:`start` and remove its socket folder.

    Parameters
    ----------
    process : subprocess.Popen
        What :func:`start` returned; terminated, killed after 10 s.
    """
    path = Path(os.environ.pop(ENV, "::").partition(":")[2])
    if process.poll() is None:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
    with contextlib.suppress(OSError):
        path.unlink()  # gone already when the server removed it
    with contextlib.suppress(OSError):
        path.parent.rmdir()


# ---------------------------------------------------------------------------- server

def serve(path: Path, parent: int) -> None:
    """Import every builder (:func:`servorepro.jobs.warm_up`), then serve jobs on the Unix
    socket ``path`` until terminated or until process ``parent`` (the Snakemake run) has
    gone.

    Parameters
    ----------
    path : Path
        Socket to create; it appears only once the imports are done.
    parent : int
        Process id of the run; the server exits within a second of its end.
    """
    if not hasattr(os, "pidfd_open") or not Path("/proc/self/task").is_dir():
        print("job server: needs Linux (pidfd_open, /proc); every job runs in its own "
              "process", flush=True)
        return
    jobs.one_blas_thread()  # as for the jobs, before numpy is imported
    jobs.warm_up()  # every builder module (all the heavy imports), catalog, references
    if threading.active_count() != 1 or len(os.listdir("/proc/self/task")) != 1:
        print("job server: the imports started threads; forking would be unsafe, so every "
              "job runs in its own process", flush=True)
        return
    identity = _identity()
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    partial = path.with_suffix(".partial")
    listener.bind(str(partial))
    listener.listen(64)
    partial.rename(path)
    stopping = []
    signal.signal(signal.SIGTERM, lambda *_: stopping.append(True))
    children: dict[int, tuple[int, socket.socket]] = {}  # pidfd -> (pid, connection)
    print(f"job server ready at {path} (pid {os.getpid()})", flush=True)
    try:
        while not stopping and os.getppid() == parent:
            watched = [listener, *children, *(c for _, c in children.values())]
            with contextlib.suppress(InterruptedError):
                ready, _, _ = select.select(watched, [], [], 1.0)
            for item in ready if not stopping else []:
                if item is listener:
                    _accept(listener, identity, children)
                elif isinstance(item, int):
                    _reap(item, children)
                else:
                    _drop_if_gone(item, children)
    finally:
        for pidfd, (pid, _) in list(children.items()):
            with contextlib.suppress(OSError):
                os.kill(pid, signal.SIGTERM)
            _reap(pidfd, children)
        listener.close()
        with contextlib.suppress(OSError):
            path.unlink()
        with contextlib.suppress(OSError):
            path.parent.rmdir()  # the folder start() made, when nothing else is in it


def _accept(listener: socket.socket, identity: dict[str, Any],
            children: dict[int, tuple[int, socket.socket]]) -> None:
    conn, _ = listener.accept()
    conn.settimeout(10)
    fds: list[int] = []
    try:
        header, fds, _, _ = socket.recv_fds(conn, _HEADER.size, 2)
        size = _HEADER.unpack(header)[0]
        payload = bytearray()
        while len(payload) < size:
            chunk = conn.recv(min(size - len(payload), 1 << 20))
            if not chunk:
                raise ConnectionError("job request cut short")
            payload += chunk
        message = pickle.loads(payload)
    except (OSError, ValueError, struct.error, pickle.UnpicklingError) as exc:
        print(f"job server: bad request ({exc}); dropped", flush=True)
        for fd in fds:
            os.close(fd)
        conn.close()
        return
    if message["identity"] != identity or len(fds) != 2:
        differs = sorted(k for k in identity if message["identity"].get(k) != identity[k])
        print(f"job server: {message['request']['rule']} runs in its own process (it differs "
              f"in {differs or 'its file descriptors'})", flush=True)
        _reply(conn, {"refused": differs})
        for fd in fds:
            os.close(fd)
        conn.close()
        return
    pid = os.fork()
    if pid == 0:
        inherited = [listener.fileno(), conn.fileno(), *children,
                     *(c.fileno() for _, c in children.values())]
        _child(message, fds, inherited)
    for fd in fds:
        os.close(fd)
    conn.settimeout(None)
    children[os.pidfd_open(pid)] = (pid, conn)
    _reply(conn, {"pid": pid})


def _child(message: dict[str, Any], fds: list[int], inherited: list[int]) -> None:
    """Run one job in the forked child and exit with its status (never returns).

    The server's sockets are closed here, so a client sees the server's end only."""
    status = 1
    try:
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        os.setpgid(0, 0)
        for fd in inherited:
            os.close(fd)
        os.dup2(fds[0], 1)
        os.dup2(fds[1], 2)
        os.chdir(message["cwd"])
        os.environ.clear()
        os.environ.update(message["env"])
        jobs.execute(message["request"])
        status = 0
    except SystemExit as exc:
        status = exc.code if isinstance(exc.code, int) else 1
    except BaseException:
        traceback.print_exc()
    finally:
        with contextlib.suppress(Exception):
            import logging

            logging.shutdown()
            sys.stdout.flush()
            sys.stderr.flush()
        os._exit(status)


def _reap(pidfd: int, children: dict[int, tuple[int, socket.socket]]) -> None:
    pid, conn = children.pop(pidfd)
    _, status, usage = os.wait4(pid, 0)
    os.close(pidfd)
    code = os.waitstatus_to_exitcode(status)
    with contextlib.suppress(OSError):
        _reply(conn, {"status": code if code >= 0 else 128 - code,
                      "cpu_s": usage.ru_utime + usage.ru_stime,
                      "maxrss_mb": usage.ru_maxrss / 1024})
    conn.close()


def _drop_if_gone(conn: socket.socket, children: dict[int, tuple[int, socket.socket]]) -> None:
    """A job's connection is readable only when its client has gone: kill the child."""
    with contextlib.suppress(OSError):
        if conn.recv(1):
            return
    for pid, c in children.values():
        if c is conn:
            with contextlib.suppress(OSError):
                os.killpg(pid, signal.SIGTERM)
            return


def _reply(conn: socket.socket, message: dict[str, Any]) -> None:
    conn.sendall(json.dumps(message).encode() + b"\n")


if __name__ == "__main__":
    serve(Path(sys.argv[1]), int(sys.argv[2]))
