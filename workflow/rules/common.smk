# Shared helpers of the workflow (catalog, reference validation, output naming, code
# fingerprints).

import hashlib
import shlex
import sys
from pathlib import Path

from servorepro.catalog import config_slice, load_catalog, load_documents, load_steps
from servorepro.fileio import write_text
from servorepro.jobclient import request_json
from servorepro.pipeline import STEP_OUTPUT, output_paths
from servorepro.reference import load_reference
from servorepro.report import FILE_LABELS, LEDGER_SUBCATEGORY, subcategory

CATALOG = load_catalog("config/catalog.yaml")
DOCUMENTS = load_documents("config/catalog.yaml")
RESULTS = config["results_dir"]

# Every reference file is validated when the workflow is parsed, so a malformed file
# fails before any computation.
REFERENCES = {
    doc: load_reference(f"config/reference/{doc}.yaml", targets=CATALOG)
    for doc in sorted({item.doc for item in CATALOG.values()})
    if Path(f"config/reference/{doc}.yaml").exists()
}


# The shell command of every job: the job client with the request that the rule's params
# build from its own inputs and outputs (servorepro.jobs). It runs in the run's job server
# when there is one (servorepro.jobserver), else in its own process; the interpreter is
# Snakemake's own, as for a script directive.
JOB = f"{shlex.quote(sys.executable)} -m servorepro.jobclient {{params.request:q}}"


def job_request(kind, rule, log, **fields):
    """A job's request (servorepro.jobs) as the JSON argument of JOB."""
    return request_json({"kind": kind, "rule": rule, "log": log, **fields})


def output_files(target):
    """Output files of a figure/table target, keyed by extension (``check.csv`` ->
    ``check_csv``)."""
    paths = output_paths(target, RESULTS, CATALOG[target].doc)
    return {ext.replace(".", "_"): str(p) for ext, p in paths.items()}


def target_outputs(target):
    """The output files of a target's rule: the figure, its data and its reference checks
    go into the HTML report (snakemake --report) under the document's key and the target's
    subcategory (servorepro.report), captioned by the file the ledger rule writes. Other
    rules take these files as input through output_files (no report flag)."""
    item = CATALOG[target]
    outputs = output_files(target)
    for key, label in FILE_LABELS.items():
        outputs[key] = report(
            outputs[key],
            caption=str(Path(caption_file(target)).resolve()),
            category=item.doc,
            subcategory=subcategory(item),
            labels={"file": label},
        )
    return outputs


def caption_file(target):
    return f"{RESULTS}/report/{target}.rst"


def implemented_targets():
    """Catalog targets that have a rule of the same name, in catalog order."""
    names = {r.name for r in workflow.rules}
    return [t for t in CATALOG if t in names]


def reference_file(target):
    return f"config/reference/{CATALOG[target].doc}.yaml"


# The library code each document's targets run (beside the framework modules).
LIBRARIES = {doc: meta["library"] for doc, meta in DOCUMENTS.items()}


def code_files(doc):
    """Code a document's targets run: the framework modules at the package top level, the
    document's library modules or packages (LIBRARIES) and its figure builders."""
    pkg = Path("src/servorepro")
    libraries = {pkg / name for name in LIBRARIES[doc]}
    files = []
    for p in sorted(pkg.rglob("*.py")):
        top = pkg / p.relative_to(pkg).parts[0]
        if p.parent == pkg and p.stem not in _LIBRARY_MODULES | _NOT_RUN_BY_TARGETS:
            files.append(p)  # framework: pipeline, reference, figures, ...
        elif top in libraries or p in libraries:
            files.append(p)
        elif p.parent == pkg / "targets" and (
            p.stem == doc or p.stem.startswith(f"{doc}_") or p.name == "__init__.py"
        ):
            files.append(p)
    return [str(p) for p in files]


_LIBRARY_MODULES = {
    name.removesuffix(".py") for names in LIBRARIES.values() for name in names
}
_NOT_RUN_BY_TARGETS = {"cli", "ledger", "report", "seeds"}
_FINGERPRINTS = {}


def code_fingerprint(doc):
    """The code input of a document's rules: ``<results>/.code/<doc>.sha256`` lists the
    SHA-256 of each of its code files (``sha256sum`` format). It is written when the
    workflow is parsed, and only when its text changes, so a code change reruns exactly the
    documents that use it while a new mtime on unchanged code (a checkout) reruns nothing.
    """
    if doc not in _FINGERPRINTS:
        path = Path(RESULTS) / ".code" / f"{doc}.sha256"
        text = "".join(
            f"{hashlib.sha256(Path(name).read_bytes()).hexdigest()}  {name}\n"
            for name in code_files(doc)
        )
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            write_text(path, text)
        _FINGERPRINTS[doc] = str(path)
    return _FINGERPRINTS[doc]


def check_inputs(wildcards):
    """Named inputs {target: check file} of every implemented target."""
    return {t: output_files(t)["check_csv"] for t in implemented_targets()}
