# Shared helpers of the rule files: catalog, reference validation, output naming.

from pathlib import Path

from servorepro.catalog import config_slice, load_catalog, load_documents, load_steps
from servorepro.pipeline import output_paths
from servorepro.reference import load_reference

CATALOG = load_catalog("config/catalog.yaml")
DOCUMENTS = load_documents("config/catalog.yaml")
DOC_TITLES = {doc: meta["title_en"] for doc, meta in DOCUMENTS.items()}
RESULTS = config["results_dir"]

# Every reference file is validated when the workflow is parsed, so a malformed file
# fails before any computation.
REFERENCES = {
    doc: load_reference(f"config/reference/{doc}.yaml", targets=CATALOG)
    for doc in sorted({item.doc for item in CATALOG.values()})
    if Path(f"config/reference/{doc}.yaml").exists()
}


def target_outputs(target):
    """Output files of a figure/table target, keyed by extension; the PNG goes into the
    HTML report (snakemake --report), captioned by the file the ledger rule writes."""
    outputs = {ext.replace(".", "_"): str(p) for ext, p in output_paths(target, RESULTS, CATALOG[target].doc).items()}
    item = CATALOG[target]
    outputs["png"] = report(outputs["png"], caption=str(Path(caption_file(target)).resolve()),
                            category=f"{item.doc}: {DOC_TITLES[item.doc]}",
                            labels={"target": target, "original": item.original})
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
    document's library modules or packages (LIBRARIES) and its figure builders. Listed as
    rule inputs so that a code change reruns exactly the documents that use it."""
    pkg = Path("src/servorepro")
    libraries = {pkg / name for name in LIBRARIES[doc]}
    files = []
    for p in sorted(pkg.rglob("*.py")):
        top = pkg / p.relative_to(pkg).parts[0]
        if p.parent == pkg and p.stem not in _LIBRARY_MODULES | _NOT_RUN_BY_TARGETS:
            files.append(p)  # framework: pipeline, reference, figures, ...
        elif top in libraries or p in libraries:
            files.append(p)
        elif p.parent == pkg / "targets" and (p.stem == doc or p.stem.startswith(doc + "_")
                                              or p.name == "__init__.py"):
            files.append(p)
    return [str(p) for p in files]


_LIBRARY_MODULES = {name.removesuffix(".py") for names in LIBRARIES.values() for name in names}
_NOT_RUN_BY_TARGETS = {"cli", "ledger", "report", "seeds"}


def check_inputs(wildcards):
    """Named inputs {target: check file} of every implemented target."""
    return {t: target_outputs(t)["check_csv"] for t in implemented_targets()}
