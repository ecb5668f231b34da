"""Every symbol that a chapter's mathematics uses is listed in the notation appendix.

The check is a whitelist. The mathematics of a page is what sits between ``$...$`` or
``$$...$$`` in its Markdown (code cells, inline code and MyST directives' options are
left out). From it we take the *symbols*: every TeX macro (``\\lambda``, ``\\omega``) and
every single Latin letter, except the words of ``\\text{...}``, ``\\mathrm{...}``,
``\\operatorname{...}``, ``{\\rm ...}`` and environment names. A chapter passes when
each of its symbols is a symbol of the appendix's own mathematics, or one of the
typesetting macros of ``LAYOUT`` below (fractions, accents, spaces, relations), which
name nothing.

A symbol of the appendix has one meaning there; so a chapter that brings a new letter,
or a new Greek symbol, fails until the appendix lists it.
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
BOOK = ROOT / "book"
APPENDIX = BOOK / "appendix-notation.md"

#: TeX macros that typeset and name no quantity.
LAYOUT = frozenset(r"""
\frac \tfrac \dfrac \sqrt \left \right \big \Big \bigg \Bigg \begin \end \cdot \cdots \ldots \dots
\vdots \ddots \times \pm \mp \le \leq \ge \geq \ne \neq \approx \equiv \sim \propto \to \mapsto
\rightarrow \Rightarrow \infty \partial \sum \prod \int \max \min \sup \det \cos \sin \tan \cot \arctan
\atan \exp \log \ln \lim \quad \qquad \, \; \: \! \\ \vec \dot \ddot \hat \tilde \bar \mathring
\overline \underline \mathbf \boldsymbol \mathcal \mathsf \mathit \text \mathrm \rm \operatorname
\displaystyle \tag \label \nonumber \notag \pi \circ \prime \deg \mathbb \in \cap \cup \perp
\parallel \langle \rangle \lvert \rvert \lVert \rVert \vert \Vert \| \{ \} \% \# \_ \& \ \ast
\star \bullet \uparrow \downarrow \leftarrow \leftrightarrow \iff \implies \mathrel \over \not
\hphantom \phantom \vphantom \hspace \kern \bmod \pmod \arg \lfloor \rfloor \lceil \rceil \top
\checkmark \mathord \limits \nolimits \substack \forall \exists \setminus \subset \emptyset
\bigl \bigr \Bigl \Bigr \biggl \biggr \underbrace \overbrace \dddot \widehat \widetilde
""".split()) | {r"\,", r"\;", r"\:", r"\!", r"\\", r"\{", r"\}", r"\|", r"\%", r"\ "}

FENCE = re.compile(r"^(```|~~~).*?^\1\s*$", re.S | re.M)
DIRECTIVE_OPTIONS = re.compile(r"^:[a-z-]+:.*$", re.M)
INLINE_CODE = re.compile(r"`[^`\n]*`")
DISPLAY = re.compile(r"\$\$(.+?)\$\$", re.S)
INLINE = re.compile(r"(?<![\\$])\$(?!\$)(.+?)(?<![\\$])\$(?!\$)", re.S)
WORDS = re.compile(r"\\(?:text|mathrm|operatorname|begin|end|label|tag)\s*\{[^{}]*\}")
RM_GROUP = re.compile(r"\\rm\b[^{}$]*")
MACRO = re.compile(r"\\(?:[A-Za-z]+|.)")
LETTER = re.compile(r"[A-Za-z]")


def math_of(markdown: str) -> list[str]:
    """The TeX of every ``$...$`` and ``$$...$$`` of a MyST page, outside code."""
    text = FENCE.sub("", markdown)
    text = DIRECTIVE_OPTIONS.sub("", text)
    text = INLINE_CODE.sub("", text)
    out = DISPLAY.findall(text)
    out += INLINE.findall(DISPLAY.sub("", text))
    return out


def symbols(tex: str) -> set[str]:
    """The macros and single letters of one piece of TeX (words of text macros left out)."""
    tex = RM_GROUP.sub("", WORDS.sub("", tex))
    found = set(MACRO.findall(tex))
    found |= set(LETTER.findall(MACRO.sub(" ", tex)))
    return found


def page_symbols(markdown: str) -> set[str]:
    return set().union(*(symbols(m) for m in math_of(markdown))) if markdown else set()


def listed() -> set[str]:
    """The symbols the appendix itself typesets, and the layout macros."""
    return page_symbols(APPENDIX.read_text()) | LAYOUT


def unlisted(markdown: str, allowed: set[str]) -> list[str]:
    return sorted(page_symbols(markdown) - allowed)


CHAPTERS = sorted(BOOK.glob("[0-9][0-9]-*.md"))


def test_the_extractor_reads_math_only():
    page = (
        "A rail $e_i$ and $$\\vec F_k = -m_k g\\,\\vec u_2$$ with $\\omega_n$ in {\\rm text}.\n"
        "```{code-cell} ipython3\nzeta = 1  # $\\zeta$ in code is not math\n```\n"
        "Inline `$\\kappa$` is code. $x_{\\rm mach}$ and $\\text{set } Q$ and $5\\%$.\n"
    )
    found = page_symbols(page)
    assert found == {"e", "i", r"\vec", "F", "k", "m", "g", r"\,", "u", r"\omega", "n", "x",
                     "Q", r"\%"}


def test_a_synthetic_chapter_with_an_unlisted_symbol_fails():
    allowed = listed()
    good = "The slider moves by $\\lambda^i_{10}$ along $e_i$ with force $f^i_{10}$."
    assert unlisted(good, allowed) == []
    bad = good + " Its stiffness is $\\Upsilon$, its damping $\\zeta\\,\\Xi$."
    assert unlisted(bad, allowed) == [r"\Upsilon", r"\Xi", r"\zeta"]


def test_the_appendix_lists_the_control_symbols():
    allowed = listed()
    for sym in (r"\mathbf", "M", "K", "p", "d", r"\omega", "n", "F", r"\max", r"\sigma", r"\xi",
                r"\tau"):
        assert sym in allowed, sym


@pytest.mark.parametrize("path", CHAPTERS, ids=[p.name for p in CHAPTERS])
def test_every_symbol_of_a_chapter_is_in_the_appendix(path):
    missing = unlisted(path.read_text(), listed())
    assert not missing, (f"{path.name} uses symbols that book/appendix-notation.md does not list: "
                         f"{missing}")
