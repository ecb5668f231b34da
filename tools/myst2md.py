"""Turn the MyST markup of a markdown cell into plain Markdown that JupyterLab renders.

The notebook editions (tools/editions.py) pass every markdown cell through
:func:`to_markdown`:

* directives (``:::{exercise}``, admonitions, ``{note}``, ``{figure}``, ``{image}``,
  ``{math}``, ``{code}``, any other) become block quotes with a bold title, images,
  ``$$`` math or fenced code; their ``:option:`` lines are dropped (an exercise's
  ``:label:`` becomes its title);
* roles become text: ``{cite:t}`` -> "Staicu and Chablat (2012)", ``{cite}`` and
  ``{cite:p}`` -> "(Staicu and Chablat 2012)", ``{eq}`` -> "(label)", ``{math}`` -> ``$x$``,
  ``{ref}``/``{numref}``/``{doc}`` -> their text;
* substitutions ``{{ name }}`` take their value;
* links to the book's other pages (``errata.md``, ``api.md``, ...) point at the
  published site (``site_url``) or, while it is unset, become plain text. Links
  between chapters are left to the caller (they point at the other notebooks).
"""
from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

DIRECTIVE = re.compile(r"^(?P<indent>\s*)(?P<fence>`{3,}|~{3,}|:{3,})\{(?P<name>[\w:-]+)\}\s*(?P<arg>.*)$")
_OPTION = re.compile(r"^\s*:(?P<key>[\w-]+):\s*(?P<value>.*)$")
_ROLE = re.compile(r"\{(?P<name>[\w:-]+)\}`(?P<text>[^`]*)`")
_SUBST = re.compile(r"\{\{\s*(?P<key>[\w-]+)\s*\}\}")
#: A link to one of the book's pages that is not a chapter: ``](errata.md`` (optional #anchor).
_PAGE_LINK = re.compile(r"\[(?P<text>[^\]]*)\]\((?P<page>(?!\d\d-)[\w-]+)\.md(?P<anchor>#[\w-]*)?\)")
ADMONITIONS = {"admonition", "note", "tip", "hint", "important", "warning", "caution", "attention",
               "danger", "error", "seealso", "margin", "sidebar", "topic"}


class MystError(ValueError):
    """Markup the converter cannot turn into Markdown (an unknown citation or substitution)."""


@lru_cache(maxsize=4)
def _bibliography(path):
    from pybtex.database import parse_file
    out = {}
    for key, entry in parse_file(path).entries.items():
        names = [re.sub(r"[{}\\'`\"^~]", "", " ".join(p.last_names)) for p in entry.persons.get("author", [])]
        if len(names) > 2:
            who = f"{names[0]} et al."
        else:
            who = " and ".join(names)
        out[key] = (who, entry.fields.get("year", "n.d."))
    return out


def _fence_closes(line, fence):
    s = line.strip()
    return len(s) >= len(fence) and set(s) == {fence[0]}


def _quote(title, body):
    lines = [f"> **{title}**"] if title else []
    body = body.strip("\n")
    if body:
        if lines:
            lines.append(">")
        lines += [f"> {line}".rstrip() for line in body.splitlines()]
    return "\n".join(lines)


def _directive(name, arg, options, body):
    if name == "exercise":
        label = options.get("label", "").removeprefix("ex-")
        return _quote(f"Exercise {label}".strip() + (f": {arg}" if arg else ""), body)
    if name in ADMONITIONS:
        title = arg if (arg or name == "admonition") else name.capitalize()
        if name == "seealso" and not arg:
            title = "See also"
        return _quote(title, body)
    if name in ("figure", "image"):
        caption = " ".join(body.split())
        alt = options.get("alt", caption or Path(arg).stem)
        text = f"![{alt}]({arg})"
        return text + (f"\n\n*{caption}*" if caption and name == "figure" else "")
    if name == "math":
        return f"$$\n{body.strip()}\n$$"
    if name in ("code", "code-block", "sourcecode"):
        return f"```{arg}\n{body.rstrip()}\n```"
    if name == "bibliography":
        return "*(The bibliography is a page of the book's site.)*"
    if name == "eval-rst":
        return ""
    return _quote(f"{name.replace('-', ' ').capitalize()}" + (f": {arg}" if arg else ""), body)


def _blocks(text, roles):
    """Convert the directives of ``text`` (recursively), then the roles of the plain lines."""
    lines = text.splitlines()
    out, plain = [], []
    in_code = None

    def flush():
        if plain:
            out.append(roles("\n".join(plain)))
            plain.clear()

    i = 0
    while i < len(lines):
        line = lines[i]
        if in_code:                                 # inside a plain ``` code block: copy as is
            plain_code.append(line)
            if _fence_closes(line, in_code):
                out.append("\n".join(plain_code))
                in_code = None
            i += 1
            continue
        m = DIRECTIVE.match(line)
        if not m:
            fence = re.match(r"^\s*(`{3,}|~{3,})", line)
            if fence:
                flush()
                in_code, plain_code = fence.group(1), [line]
            else:
                plain.append(line)
            i += 1
            continue
        flush()
        fence, name, arg = m.group("fence"), m.group("name"), m.group("arg").strip()
        j = i + 1
        options = {}
        while j < len(lines) and _OPTION.match(lines[j]):
            o = _OPTION.match(lines[j])
            options[o.group("key")] = o.group("value").strip()
            j += 1
        body = []
        depth = 0
        while j < len(lines):
            inner = DIRECTIVE.match(lines[j])
            if inner and inner.group("fence")[0] == fence[0] and len(inner.group("fence")) == len(fence):
                depth += 1
            elif _fence_closes(lines[j], fence) and len(lines[j].strip()) == len(fence):
                if depth == 0:
                    break
                depth -= 1
            body.append(lines[j])
            j += 1
        inner_text = _blocks("\n".join(body), roles) if name not in ("math", "code", "code-block") else "\n".join(body)
        out.append(_directive(name, roles(arg), options, inner_text))
        i = j + 1
    if in_code:
        out.append("\n".join(plain_code))
    flush()
    return "\n".join(out)


def to_markdown(text, substitutions=None, bibfile=None, site_url="", where="markdown"):
    """The Markdown that JupyterLab shows for the MyST ``text`` of one cell.

    Raises
    ------
    MystError
        For a citation key missing from ``bibfile`` or an unknown substitution.
    """
    subs = substitutions or {}
    bib = _bibliography(str(bibfile)) if bibfile else {}

    def cite(name, keys):
        found = []
        for key in re.split(r"[,;]\s*", keys.strip()):
            if key not in bib:
                raise MystError(f"{where}: citation {key!r} is not in {bibfile}")
            found.append(bib[key])
        if name == "cite:t":
            return "; ".join(f"{who} ({year})" for who, year in found)
        return "(" + "; ".join(f"{who} {year}" for who, year in found) + ")"

    def role(m):
        name, body = m.group("name"), m.group("text")
        if name.startswith("cite"):
            return cite(name, body)
        if name == "math":
            return f"${body}$"
        if name == "eq":
            return f"({body})"
        target = re.match(r"^(?P<text>.*?)\s*<(?P<target>[^>]+)>$", body)
        return target.group("text") if target else body

    def subst(m):
        key = m.group("key")
        if key not in subs:
            raise MystError(f"{where}: no value for the substitution {{{{ {key} }}}}")
        return subs[key]

    def page(m):
        if not site_url:
            return m.group("text")
        return f"[{m.group('text')}]({site_url}/book/{m.group('page')}.html{m.group('anchor') or ''})"

    def roles(chunk):
        chunk = _ROLE.sub(role, chunk)
        return _PAGE_LINK.sub(page, chunk)

    text = _SUBST.sub(subst, text)
    return _blocks(text, roles)
