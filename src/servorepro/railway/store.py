"""H-infinity designs written to and read from a JSON file, exactly.

A design made once (a pipeline step) is read by every figure that uses it; the matrices
and levels are written with ``repr`` precision, so a design read back is bit-identical to
the one written and every result computed from it is the same as from the original.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import control as ct
import numpy as np

from ..fileio import InputError
from .design import HinfDesign
from .plant import VehicleParameters


@dataclass(frozen=True)
class DesignKey:
    """What identifies a stored design: type, weight gain, vehicle, method, LMI backend."""

    ctype: int
    gamma: float                 # the paper's weight gain [-]
    vehicle: VehicleParameters   # the vehicle designed for
    method: str                  # "riccati" or "lmi"
    backend: str = "cvxpy"       # LMI backend ("cvxpy" for the Riccati designs too)


def _record(key: DesignKey, design: HinfDesign) -> dict[str, Any]:
    K = design.controller
    mats = {name: np.asarray(getattr(K, name), dtype=float).tolist()
            for name in ("A", "B", "C", "D")}
    return {"type": key.ctype, "gamma": key.gamma, "vehicle": asdict(key.vehicle),
            "method": key.method, "backend": key.backend, "gamma_opt": design.gamma_opt,
            "gamma_achieved": design.gamma_achieved, "states": K.nstates,
            "inputs": K.ninputs, **mats}


def _matrix(values: list, rows: int, cols: int) -> np.ndarray:
    return np.asarray(values, dtype=float).reshape(rows, cols)


def _design(rec: dict[str, Any]) -> HinfDesign:
    n, ny = int(rec["states"]), int(rec["inputs"])
    K = ct.ss(_matrix(rec["A"], n, n), _matrix(rec["B"], n, ny), _matrix(rec["C"], 1, n),
              _matrix(rec["D"], 1, ny))
    return HinfDesign(K, float(rec["gamma_opt"]), float(rec["gamma_achieved"]),
                      str(rec["method"]), int(rec["type"]), float(rec["gamma"]))


def save_designs(path: str | Path, designs: dict[DesignKey, HinfDesign]) -> None:
    """Write ``designs`` to the JSON file ``path`` (in the given order).

    Parameters
    ----------
    path : str or Path
        The file written.
    designs : dict of DesignKey to HinfDesign
        The designs (controllers ``y -> u``, levels [-]).
    """
    text = json.dumps([_record(k, d) for k, d in designs.items()], indent=1)
    Path(path).write_text(text + "\n", encoding="utf-8")


def load_designs(path: str | Path) -> dict[DesignKey, HinfDesign]:
    """The designs of a file written by :func:`save_designs`, bit-identical.

    Parameters
    ----------
    path : str or Path
        The file read.

    Returns
    -------
    dict of DesignKey to HinfDesign
        The designs, in the order written (no timings).

    Raises
    ------
    servorepro.fileio.InputError
        When the file is not a list of design records.
    """
    data = json.loads(Path(path).read_text(encoding="utf-8"))
    if not isinstance(data, list):
        raise InputError(f"{path}: expected a list of design records, got {type(data).__name__}")
    out = {}
    for rec in data:
        key = DesignKey(int(rec["type"]), float(rec["gamma"]),
                        VehicleParameters(**rec["vehicle"]), str(rec["method"]),
                        str(rec["backend"]))
        out[key] = _design(rec)
    return out
