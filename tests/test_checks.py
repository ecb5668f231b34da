"""The one input contract: its helpers are public, and no module of prp3lib reaches into another's private names."""

import ast
import pathlib

import numpy as np
import pytest

import prp3lib
from prp3lib import checks, trajectory

SRC = pathlib.Path(prp3lib.__file__).parent

def _private(name):
    return name.startswith("_") and not name.startswith("__")


def _module_name(path, root):
    parts = list(path.relative_to(root.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def private_uses(root, also=(), objects=True):
    """(module, what, line) for every private name of another module of the package under ``root``.

    Three forms: ``from .x import _y`` (relative or absolute), ``x._y`` where ``x``
    names a module of the package (or of the packages ``also``), and, with ``objects``,
    an attribute ``obj._y`` (or ``getattr(obj, "_y")``) that the module itself never
    defines (a private attribute of an object made by another module). ``self._y`` and
    ``cls._y`` are the class's own, also when a base class in another module defines them.
    """
    pkg = root.name
    ours = {pkg, *also}
    found = []
    for path in sorted(root.rglob("*.py")):
        mod = _module_name(path, root)
        here = mod.split(".") if path.name == "__init__.py" else mod.split(".")[:-1]
        tree = ast.parse(path.read_text(encoding="utf-8"))
        modules, defined = {}, set()
        for n in ast.walk(tree):
            if isinstance(n, ast.ImportFrom):
                base = n.module or ""
                if n.level:
                    parent = here[:len(here) - (n.level - 1)]
                    base = ".".join(parent + ([base] if base else []))
                if base.split(".")[0] not in ours:
                    continue
                for a in n.names:
                    if _private(a.name):
                        found.append((mod, f"{base}.{a.name}", n.lineno))
                    modules[a.asname or a.name] = f"{base}.{a.name}"
            elif isinstance(n, ast.Import):
                for a in n.names:
                    if a.name.split(".")[0] in ours:
                        modules[a.asname or a.name.split(".")[0]] = a.name if a.asname else a.name.split(".")[0]
            elif isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                defined.add(n.name)
            elif isinstance(n, ast.Name) and isinstance(n.ctx, ast.Store):
                defined.add(n.id)
            elif isinstance(n, ast.Attribute) and isinstance(n.ctx, ast.Store):
                defined.add(n.attr)
            elif isinstance(n, ast.arg):
                defined.add(n.arg)
            elif isinstance(n, ast.Assign) and any(isinstance(t, ast.Name) and t.id == "__slots__"
                                                   for t in n.targets):
                defined.update(c.value for c in ast.walk(n.value)
                               if isinstance(c, ast.Constant) and isinstance(c.value, str))
        for n in ast.walk(tree):
            if isinstance(n, ast.Attribute) and _private(n.attr):
                owner = n.value.id if isinstance(n.value, ast.Name) else None
                if owner in modules and owner not in defined:
                    found.append((mod, f"{modules[owner]}.{n.attr}", n.lineno))
                elif objects and owner not in ("self", "cls") and n.attr not in defined:
                    found.append((mod, f"{ast.unparse(n.value)}.{n.attr}", n.lineno))
            elif (objects and isinstance(n, ast.Call) and isinstance(n.func, ast.Name)
                  and n.func.id in ("getattr", "hasattr", "setattr") and len(n.args) > 1
                  and isinstance(n.args[1], ast.Constant) and isinstance(n.args[1].value, str)
                  and _private(n.args[1].value) and n.args[1].value not in defined):
                found.append((mod, f"{ast.unparse(n.args[0])}.{n.args[1].value}", n.lineno))
    return found


def test_no_module_uses_a_private_name_of_another():
    bad = [f"{m} line {line}: {what}" for m, what, line in private_uses(SRC)]
    assert not bad, "private names used across modules:\n" + "\n".join(bad)


def test_the_tools_use_no_private_name_of_the_library_or_of_each_other():
    # the tools' modules import each other (``editions``, the kit's ``_core``) and prp3lib;
    # attributes of other objects (``sys._base_executable``, ``os._exit``) are the standard
    # library's, not the project's, so only the imports and the modules' attributes count
    tools = SRC.parent.parent / "tools"
    bad = [f"{m} line {line}: {what}" for m, what, line in
           private_uses(tools, also=("prp3lib", "editions", "myst2md", "bookconfig", "prp3_grading",
                                     "answers", "kit", "kit_hash"), objects=False)]
    assert not bad, "private names used across modules:\n" + "\n".join(bad)


def test_the_detector_finds_each_form(tmp_path):
    # a package made for the test: each of the forms the rule forbids, and what it allows
    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "sub" / "__init__.py").write_text("")
    (pkg / "a.py").write_text("def _helper():\n    return 1\n\nclass A:\n    def _m(self):\n        return 2\n")
    (pkg / "b.py").write_text(
        "from .a import _helper\n"            # a private import
        "from . import a\n"
        "from .a import A as _A\n"            # a public name under a private alias: allowed
        "x = a._helper()\n"                   # a private attribute of a module
        "y = getattr(_A(), '_m')()\n"        # a private method reached by name
        "class B:\n    def __init__(self):\n        self._own = 1\n"
        "    def f(self, other):\n        return other._own + self._own\n")   # its own: allowed
    (pkg / "sub" / "c.py").write_text("from ..a import _helper as h\nfrom pkg.a import A\n"
                                      "z = A()._m()\n")
    got = {(m, what) for m, what, _ in private_uses(pkg)}
    assert got == {("pkg.b", "pkg.a._helper"), ("pkg.b", "_A()._m"),
                   ("pkg.sub.c", "pkg.a._helper"), ("pkg.sub.c", "A()._m")}


def test_trajectory_takes_its_array_checks_from_checks():
    # one implementation, shared: the trajectory module uses the contract's functions
    assert trajectory.as_time is checks.as_time
    assert trajectory.real_array is checks.real_array
    with pytest.raises(TypeError, match=r"PoseTrajectory: q must be an array of real numbers, got a boolean True"):
        trajectory.PoseTrajectory([True, 0.0, 0.0])
    with pytest.raises(TypeError, match=r"f: q must be an array of real numbers, got dtype complex128"):
        checks.real_array(np.array([1j, 0.0, 0.0]), "q", "f")
