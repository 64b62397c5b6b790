"""The OCR seeds of the five documents and the verbatim check of reference quotes.

A reference entry quotes its document: ``source: {where, line, quote}`` where ``quote``
stands verbatim in the seed and begins on seed line ``line`` (1-based). Verbatim means
equal after one documented normalisation, applied to the seed and the quote alike
(:func:`normalise`):

1. TeX is mapped to what it prints: ``$`` and layout commands dropped (``\\left``,
   ``\\quad``, ``\\text``, ``\\mathrm`` ...), symbol commands mapped to their symbols
   (``\\alpha`` → α, ``\\times`` → ×, ``\\leq`` → ≤), ``\\frac{a}{b}`` → ``a/b``, accents to
   combining marks (``\\dot{θ}`` → θ̇), grouping braces and the sub/superscript marks
   ``_`` ``^`` dropped (``10^{-2}`` → ``10-2``, ``α_1`` → ``α1``);
2. Unicode NFKC (full-width forms, ligatures, ``…`` → ``...``);
3. every whitespace character removed;
4. small kana folded to their full-size forms (``っ`` → ``つ``), as the 1960s typesetting
   does not distinguish them.

A quote may elide with ``…`` (U+2026): each piece must stand verbatim, in order, within
:data:`ELISION_WINDOW` lines of ``line``. OCR errors stay in the quote as the seed has them;
the corrected reading goes into the entry's ``reading:`` field.

``python -m servorepro.seeds find <doc> <text>`` prints the lines where a text stands;
``python -m servorepro.seeds show <doc> <line>`` prints a line and its normalised form.
"""

from __future__ import annotations

import re
import sys
import unicodedata
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from .paths import SEED_DIR

ELISION = "…"
ELISION_WINDOW = 40  # lines: a figure caption or a page break inside one sentence

SEEDS = {
    "hydraulic": "000_bd3a6df4a22966c3.txt",
    "hirai": "001_3fcc3fa02757ccf6.txt",
    "rootshift": "002_5351b88547f337a4.txt",
    "sensitivity": "003_a6117e3e3841e478.txt",
    "railway": "004_e4219aca1ce8778e.txt",
}

_SYMBOLS = {
    "alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "epsilon": "ε",
    "varepsilon": "ε", "zeta": "ζ", "eta": "η", "theta": "θ", "vartheta": "θ", "iota": "ι",
    "kappa": "κ", "lambda": "λ", "mu": "μ", "nu": "ν", "xi": "ξ", "pi": "π", "rho": "ρ",
    "sigma": "σ", "tau": "τ", "upsilon": "υ", "phi": "φ", "varphi": "φ", "chi": "χ",
    "psi": "ψ", "omega": "ω", "Gamma": "Γ", "Delta": "Δ", "Theta": "Θ", "Lambda": "Λ",
    "Xi": "Ξ", "Pi": "Π", "Sigma": "Σ", "Phi": "Φ", "Psi": "Ψ", "Omega": "Ω",
    "times": "×", "cdot": "·", "leq": "≤", "le": "≤", "geq": "≥", "ge": "≥", "neq": "≠",
    "pm": "±", "mp": "∓", "infty": "∞", "approx": "≈", "sim": "~", "cong": "≅",
    "equiv": "≡", "ll": "≪", "gg": "≫", "partial": "∂", "sum": "∑", "prod": "∏",
    "int": "∫", "sqrt": "√", "angle": "∠", "circ": "°", "therefore": "∴", "because": "∵",
    "rightarrow": "→", "to": "→", "longrightarrow": "→", "leftarrow": "←", "oplus": "⊕",
    "ominus": "⊖", "dots": "...", "ldots": "...", "cdots": "...", "vdots": "⋮",
    "exp": "exp", "sin": "sin", "cos": "cos", "tan": "tan", "tanh": "tanh", "log": "log",
    "max": "max", "min": "min", "lim": "lim",
}
_ACCENTS = {"dot": "\u0307", "ddot": "\u0308", "bar": "\u0304", "overline": "\u0304",
            "hat": "\u0302", "tilde": "\u0303"}
# Commands that print nothing themselves (their argument, if any, is kept).
_LAYOUT = {"left", "right", "quad", "qquad", "text", "mathrm", "mathcal", "mathbb",
           "boldsymbol", "operatorname", "big", "Big", "bigg", "Bigg", "displaystyle",
           "vphantom", "tag", "begin", "end", "mathbf", "mathit"}
_SMALL_KANA = str.maketrans("ぁぃぅぇぉっゃゅょゎァィゥェォッャュョヮヵヶ",
                            "あいうえおつやゆよわアイウエオツヤユヨワカケ")
_ENVIRONMENTS = re.compile(r"\\(begin|end)\{[a-z*]+\}")
_ACCENT = re.compile(r"\\(" + "|".join(_ACCENTS) + r")\s*(\{([^{}]*)\}|\\?[A-Za-z])")
_FRAC = re.compile(r"\\frac\s*\{([^{}]*)\}\s*\{([^{}]*)\}")
_GROUP = re.compile(r"(?<!\\frac)\{([^{}]*)\}")
_COMMAND = re.compile(r"\\([A-Za-z]+)")
_SPACING = re.compile(r"\\[,;:!| ]|\\\\")


def _accent(match: re.Match) -> str:
    body = match.group(3) if match.group(3) is not None else match.group(2)
    return body + _ACCENTS[match.group(1)]


def _command(match: re.Match) -> str:
    name = match.group(1)
    if name in _LAYOUT:
        return ""
    return _SYMBOLS.get(name, name)


def _detex(text: str) -> str:
    text = _ENVIRONMENTS.sub("", text)
    text = _SPACING.sub("", text)
    text = _COMMAND.sub(lambda m: m.group(0) if m.group(1) in _ACCENTS or m.group(1) == "frac"
                        else _command(m), text)
    while True:  # innermost groups first, so nested fractions and accents resolve
        new = _ACCENT.sub(_accent, text)
        new = _FRAC.sub(r"\1/\2", new)
        new = _GROUP.sub(r"\1", new)
        if new == text:
            break
        text = new
    return re.sub(r"[${}_^&]|\\frac", "", text)


def normalise(text: str) -> str:
    """The documented normalisation (module docstring) of a seed line or a quote.

    Parameters
    ----------
    text : str
        A seed line or a quote.

    Returns
    -------
    str
        The text without TeX markup, NFKC-normalised, without whitespace, small kana made
        full size.
    """
    text = unicodedata.normalize("NFKC", _detex(text))
    return re.sub(r"\s+", "", text).translate(_SMALL_KANA)


@dataclass(frozen=True)
class Seed:
    """A seed's lines and their normalised concatenation, with the line of each char."""

    doc: str
    lines: tuple[str, ...]
    text: str
    line_of: tuple[int, ...]  # 1-based line number of every character of ``text``

    def find_all(self, quote: str) -> list[int]:
        """Lines where ``quote`` (each piece of an elided quote in order) begins.

        Parameters
        ----------
        quote : str
            The quote; ``…`` separates the pieces of an elided quote.

        Returns
        -------
        list of int
            1-based line numbers, in order of occurrence; empty when not found.
        """
        pieces = _pieces(quote)
        if not pieces:
            return []
        found = []
        for m in re.finditer(re.escape(pieces[0]), self.text):
            if self._rest_follows(pieces[1:], m.end(), self.line_of[m.start()]):
                line = self.line_of[m.start()]
                if line not in found:
                    found.append(line)
        return found

    def _rest_follows(self, pieces: list[str], pos: int, line: int) -> bool:
        for piece in pieces:
            at = self.text.find(piece, pos)
            if at < 0 or self.line_of[at] > line + ELISION_WINDOW:
                return False
            pos = at + len(piece)
        return True

    def check(self, quote: str, line: int) -> str | None:
        """Whether ``quote`` stands verbatim beginning on ``line``.

        Parameters
        ----------
        quote : str
            The quote.
        line : int
            1-based line where it should begin.

        Returns
        -------
        str or None
            None when it does; else the reason (where it begins, or which piece is missing).
        """
        if not _pieces(quote):
            return "empty quote"
        lines = self.find_all(quote)
        if line in lines:
            return None
        if lines:
            return f"quote begins on line(s) {lines}, not on line {line}"
        missing = [p for p in _pieces(quote) if p not in self.text]
        if missing:
            return f"not in the seed: 「{missing[0]}」 (normalised)"
        return f"pieces not in order within {ELISION_WINDOW} lines"


def _pieces(quote: str) -> list[str]:
    return [p for p in (normalise(s) for s in quote.split(ELISION)) if p]


@cache
def load_seed(doc: str, seed_dir: Path = SEED_DIR) -> Seed:
    """The seed of ``doc``, normalised for quote checks.

    Parameters
    ----------
    doc : str
        One of :data:`SEEDS`.
    seed_dir : Path
        Folder of the seed files.

    Returns
    -------
    Seed
        Its lines and their normalised concatenation.

    Raises
    ------
    KeyError
        For an unknown document.
    """
    if doc not in SEEDS:
        raise KeyError(f"unknown document '{doc}'; allowed: {sorted(SEEDS)}")
    raw = (seed_dir / SEEDS[doc]).read_text(encoding="utf-8").splitlines()
    parts, owner = [], []
    for number, line in enumerate(raw, start=1):
        norm = normalise(line)
        parts.append(norm)
        owner.extend([number] * len(norm))
    return Seed(doc, tuple(raw), "".join(parts), tuple(owner))


def main(argv: list[str]) -> int:
    """``python -m servorepro.seeds find <doc> <text>`` | ``show <doc> <line>``.

    Parameters
    ----------
    argv : list of str
        The command-line arguments (without the program name).

    Returns
    -------
    int
        Exit status: 0 found/shown, 1 not found, 2 usage error.
    """
    if len(argv) >= 3 and argv[0] == "find":
        seed = load_seed(argv[1])
        lines = seed.find_all(" ".join(argv[2:]))
        for n in lines:
            print(f"{n}: {seed.lines[n - 1]}")
        return 0 if lines else 1
    if len(argv) == 3 and argv[0] == "show":
        seed = load_seed(argv[1])
        n = int(argv[2])
        print(seed.lines[n - 1])
        print(normalise(seed.lines[n - 1]))
        return 0
    print(__doc__.split("``python -m")[0].strip().splitlines()[0])
    print("usage: python -m servorepro.seeds find <doc> <text> | show <doc> <line>")
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
