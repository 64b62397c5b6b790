"""Every quote of every reference entry stands verbatim in its seed, at the line it cites
(PIPELINE.md "Reference entries"; the normalisation is documented in servorepro.seeds)."""

from __future__ import annotations

import filecmp

import pytest

from servorepro.paths import REFERENCE_DIR, REPO_ROOT, SEED_DIR
from servorepro.reference import load_reference
from servorepro.seeds import SEEDS, load_seed, normalise

REFERENCES = sorted(REFERENCE_DIR.glob("*.yaml"))


def quotes_of(path):
    """(where, quote, line) of every quote in a reference file."""
    ref = load_reference(path)
    for e in ref.entries:
        src = e["source"]
        if "quote" in src:
            yield f"entry {e['id']}", src["quote"], src["line"]
        for k, more in enumerate(src.get("more", [])):
            yield f"entry {e['id']} (more[{k}])", more["quote"], more["line"]
    for k, item in enumerate(ref.not_carried):
        yield f"not_carried[{k}]", item["quote"], item["line"]


@pytest.mark.parametrize("path", REFERENCES, ids=lambda p: p.stem)
def test_every_quote_stands_verbatim_at_its_line(path):
    seed = load_seed(path.stem)
    problems = [f"{where}: {reason}: 「{quote}」"
                for where, quote, line in quotes_of(path)
                if (reason := seed.check(quote, line)) is not None]
    assert not problems, f"{len(problems)} quotes of {path.name}:\n" + "\n".join(problems)


@pytest.mark.parametrize("doc", sorted(SEEDS))
def test_vendored_seed_matches_the_shared_one(doc):
    shared = REPO_ROOT.parent / "shared" / "seeds" / SEEDS[doc]
    if not shared.exists():
        pytest.skip(f"{shared} not present (the repository's copy is used)")
    assert filecmp.cmp(shared, SEED_DIR / SEEDS[doc], shallow=False)


@pytest.mark.parametrize("tex, plain", [
    (r"$j=8$ では ${}_8\alpha_1=8.5227496 \times 10^{-2}$", "j=8では8α1=8.5227496×10-2"),
    (r"$\frac{K_1}{2}$", "K1/2"),
    (r"$\frac{\dot{\theta}}{A}$", normalise("θ̇/A")),
    (r"$\left( \omega \leq 1 \right)$", "(ω≤1)"),
    ("ちょっと　ＡＢ", "ちよつとAB"),
])
def test_normalisation(tex, plain):
    assert normalise(tex) == plain


def test_elided_quote_and_wrong_line_are_told_apart():
    seed = load_seed("rootshift")
    quote = "計算回数 j=6 以後では α_i は一定値に収束し … 8α3=1.3120000×10^-1"
    assert seed.check(quote, 353) is None
    assert "begins on line(s) [353]" in seed.check(quote, 352)
    assert "not in the seed" in seed.check("以後では α_i は発散し", 353)
