# Shared helpers of the rule files: catalog, reference validation, output naming.

from pathlib import Path

from servorepro.catalog import load_catalog, load_documents
from servorepro.pipeline import output_paths
from servorepro.reference import load_reference

CATALOG = load_catalog("config/catalog.yaml")
DOC_TITLES = {doc: meta["title_en"]
              for doc, meta in load_documents("config/catalog.yaml").items()}
RESULTS = config["results_dir"]

# Every reference file is validated when the workflow is parsed, so a malformed file
# fails before any computation.
REFERENCES = {
    doc: load_reference(f"config/reference/{doc}.yaml")
    for doc in sorted({item.doc for item in CATALOG.values()})
    if Path(f"config/reference/{doc}.yaml").exists()
}


def target_outputs(target):
    """Output files of a figure/table target, keyed by extension; the PNG goes into the
    HTML report (snakemake --report), captioned by the file the ledger rule writes."""
    outputs = {ext.replace(".", "_"): str(p) for ext, p in output_paths(target, RESULTS).items()}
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


def code_files(doc):
    """The library code a document's targets run: every module of the package except the
    other documents' figure builders. Listed as inputs so a code change reruns them."""
    def own(p):
        return p.stem == doc or p.stem.startswith(doc + "_") or p.name == "__init__.py"

    return sorted(str(p) for p in Path("src/servorepro").rglob("*.py")
                  if "targets" not in p.parts or own(p))


def check_inputs(wildcards):
    """Named inputs {target: check file} of every implemented target."""
    return {t: target_outputs(t)["check_csv"] for t in implemented_targets()}
