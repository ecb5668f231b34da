#!/usr/bin/env python3
"""Set up the grading kernel of an nbgrader course directory written by tools/course.py (run as root).

Usage::

    python -m tools.course_setup [--course _build/course] [--user prp3-kernel] [--no-lock-instructor]

It makes the operating-system boundary between a submission and the grader:

1. the kernel's user (``useradd --system``, no home, no login shell, its own group);
2. the kernel's environment, ``kernel/env``: a virtual environment of a Python the
   kernel's user may run, with the exact pins of the book for what the notebooks
   import (no JupyterLab) and the STUDENT KIT's prp3lib (tools/kit.py's wheel, whose
   exercise data hold the course's numbers and no answer: its ``check`` accepts
   nothing, there is no ``reference`` to import); it is kept while its pins are
   unchanged (``kernel/env/.prp3-pins``);
3. the kernelspec ``kernel/share/kernels/prp3-grading`` (the course's config puts
   ``kernel/share`` on ``JUPYTER_PATH``): tools/kernel_launch.py, which starts the
   kernel as that user in a scratch copy of the submission;
4. the permissions: ``kernel/`` readable by all, everything else in the course
   directory its owner's only (prp3_grading.lock_course), and the instructor's
   environment (this interpreter's prefix, the instructor's prp3lib and the answer
   keys under ``_build/answers``) closed to other users;
5. a check, as the kernel's user, that the boundary holds (:func:`boundary_problems`):
   it must fail to open the gradebook, list ``source/``, read a submission, read
   the instructor's prp3lib, and it must find the kit's prp3lib, without
   ``reference``. Any failure of the boundary stops the set-up with its list.
"""
from __future__ import annotations

import argparse
import functools
import json
import os
import pwd
import re
import shutil
import stat
import subprocess
import sys
from pathlib import Path

TOOLS = Path(__file__).resolve().parent
ROOT = TOOLS.parent
USER = "prp3-kernel"
KERNEL_NAME = "prp3-grading"
#: What the grading kernel needs of the kit's requirements (the kit also has JupyterLab).
NOT_IN_KERNEL = ("jupyterlab",)


class SetupError(RuntimeError):
    """The course's grading kernel cannot be set up (the message says what and how to fix it)."""


def _tool(name):
    """A module of this package, imported when first needed (``kit`` and the grader import much)."""
    import importlib
    return importlib.import_module(f".{name}", __package__)


def as_user(user, argv, **kwargs):
    """Run ``argv`` as ``user`` (its own group only, a minimal environment), from ``/``.

    The same drop of privileges as the kernel's launcher (``subprocess`` with ``user``,
    ``group``, ``extra_groups=[]``): a path the user may not reach fails here as there.
    """
    pw = pwd.getpwnam(user)
    env = {"PATH": "/usr/bin:/bin", "HOME": "/nonexistent", "LANG": "C.UTF-8", "PYTHONNOUSERSITE": "1"}
    try:
        return subprocess.run(argv, cwd="/", env=env, capture_output=True, text=True, user=pw.pw_uid,
                              group=pw.pw_gid, extra_groups=[], **kwargs)
    except PermissionError as err:
        return subprocess.CompletedProcess(argv, 126, "", str(err))


def ensure_user(user):
    """Create the kernel's user (system user, no home, no login) unless it exists."""
    try:
        return pwd.getpwnam(user)
    except KeyError:
        pass
    if os.geteuid() != 0:
        raise SetupError(f"the kernel's user {user!r} does not exist and only root can create it "
                         "(run the course set-up as root)")
    res = subprocess.run(["useradd", "--system", "--user-group", "--no-create-home", "--home-dir", "/nonexistent",
                          "--shell", "/usr/sbin/nologin", user], capture_output=True, text=True)
    try:            # a course set up at the same time may have created it first (useradd then fails)
        return pwd.getpwnam(user)
    except KeyError:
        raise SetupError(f"useradd {user} failed: {res.stderr.strip()[-500:]}") from None


def kernel_python(user):
    """A Python >= 3.11 that ``user`` may run (the grader's own base interpreter first)."""
    base = Path(getattr(sys, "_base_executable", sys.executable)).resolve()
    candidates = [base, shutil.which("python3.11"), "/usr/bin/python3.11", "/usr/bin/python3"]
    for cand in dict.fromkeys(str(c) for c in candidates if c):
        res = as_user(user, [cand, "-c", "import sys, venv; print(sys.version_info >= (3, 11))"])
        if res.returncode == 0 and res.stdout.strip() == "True":
            return cand
    raise SetupError(f"no Python >= 3.11 that user {user!r} may run (tried {', '.join(map(str, candidates))}); "
                     "install python3.11 system-wide")


def kernel_requirements(seed=None):
    """The kernel's pins (the kit's requirements without JupyterLab), and its wheel (name, bytes)."""
    kit = _tool("kit")
    name, data = _grading_wheel(seed)
    lines = [ln for ln in kit.requirements(name).splitlines()
             if ln and not ln.startswith("#") and not ln.startswith("./")
             and re.match(r"[A-Za-z0-9_.-]+", ln).group(0).lower() not in NOT_IN_KERNEL]
    return lines, name, data


@functools.lru_cache(maxsize=4)
def _grading_wheel(seed):
    """The kernel's wheel (name, bytes) for ``seed``, built once per process (its data are the
    references of every exercise: a course set up twice in one process, as the tests do, builds it once)."""
    kit = _tool("kit")
    return kit.wheel_bytes(grading_data(kit, seed))


def _no_hashes(value):
    """``value`` with every list of hashes emptied (a list of lists keeps one empty list per element)."""
    if isinstance(value, list) and value and all(isinstance(v, list) for v in value):
        return [_no_hashes(v) for v in value]
    if isinstance(value, list) and all(isinstance(v, str) for v in value):
        return []
    return value


def grading_data(kit, seed=None):
    """The kit's exercise data for ``seed`` with every answer hash removed: the kernel's check accepts nothing."""
    data = kit.answer_data(seed, iterations=1)
    for entry in data["exercises"].values():
        if entry["kind"] != "numeric":
            continue
        for key in ("ref", "abs"):
            if entry.get(key) is not None:
                entry[key] = _no_hashes(entry[key])
        entry.update(mistakes=[], nonzero=False, hint="This kernel does not judge answers: the grader does.")
    return data


def build_env(course, python, pins, wheel_name, wheel):
    """``kernel/env``: a venv of ``python`` with ``pins`` (kept while unchanged) and the kit's wheel."""
    env = Path(course) / "kernel" / "env"
    stamp = env / ".prp3-pins"
    want = "\n".join([python, *pins]) + "\n"
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check", "-q", "--python", str(env / "bin" / "python"),
           "install"]
    if not (stamp.is_file() and stamp.read_text() == want and (env / "bin" / "python").exists()):
        shutil.rmtree(env, ignore_errors=True)
        _run([python, "-m", "venv", "--without-pip", str(env)])
        _run([*pip, *pins])
        stamp.write_text(want)
    wheels = Path(course) / "kernel" / "wheel"
    shutil.rmtree(wheels, ignore_errors=True)
    wheels.mkdir(parents=True)
    (wheels / wheel_name).write_bytes(wheel)
    _run([*pip, "--no-deps", "--force-reinstall", str(wheels / wheel_name)])
    return env


def _run(argv):
    res = subprocess.run(argv, capture_output=True, text=True)
    if res.returncode != 0:
        raise SetupError(f"{' '.join(argv[:6])} ... failed:\n{res.stdout[-2000:]}{res.stderr[-2000:]}")


def hidden_tops(course, python):
    """The folders the kernel's mount namespace hides: those that hold the course, the grader, the instructor's prp3lib.

    Each is :func:`hiding_folder` of one of them (the launcher keeps the system folders).
    """
    import prp3lib
    system = _tool("kernel_launch").SYSTEM
    paths = (course, sys.prefix, prp3lib.__file__, ROOT)
    return sorted({str(top) for p in paths if (top := hiding_folder(p, python, system)) is not None})


def hiding_folder(path, python, system):
    """The folder to hide for ``path``: its shallowest holder that is neither a system folder nor the interpreter's.

    So the whole tree around ``path`` is hidden, any other checkout of the book there too:
    ``/work`` for ``/work/book/src``; ``/tmp/book`` for ``/tmp/book/src`` (``/tmp`` itself
    stays: the kernel's scratch folder is there); ``/root/book`` for ``/root/book/src`` where
    the kernel's interpreter ``python`` lives in ``/root/.pyenv/...``. None where ``path`` is in
    the interpreter's own tree (its prefix, ``python``'s grandparent) or in a system folder.

    Examples
    --------
    >>> hiding_folder("/tmp/book/src/prp3lib", "/usr/bin/python3.11", {"/", "/usr", "/tmp"})
    PosixPath('/tmp/book')
    >>> hiding_folder("/work/book/src", "/usr/bin/python3.11", {"/", "/usr", "/tmp"})
    PosixPath('/work')
    """
    parts, prefix = Path(path).resolve().parts, Path(python).resolve().parent.parent
    for n in range(2, len(parts) + 1):
        top = Path(*parts[:n])
        if top.is_relative_to(prefix):
            return None                     # the interpreter's own tree
        if prefix.is_relative_to(top) or str(top) == "/tmp":
            continue                        # holds the interpreter, or the shared /tmp: a level deeper
        return None if str(top) in system else top
    return None


def write_kernelspec(course, user, hide=()):
    """The kernelspec ``kernel/share/kernels/prp3-grading``: argv runs the launcher with the grader's Python."""
    spec = Path(course) / "kernel" / "share" / "kernels" / KERNEL_NAME
    spec.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(TOOLS / "kernel_launch.py", spec / "launch.py")
    # "python3" is replaced by the grader's own interpreter (jupyter_client); the launcher needs only
    # the standard library and starts the kernel with the absolute interpreter of kernel/env.
    (spec / "kernel.json").write_text(json.dumps({
        "argv": ["python3", "{resource_dir}/launch.py", "{connection_file}"],
        "display_name": "prp3 grading (student kit, unprivileged)", "language": "python",
        "interrupt_mode": "signal", "metadata": {"debugger": False}}, indent=1) + "\n")
    (spec / "launch.json").write_text(json.dumps({"user": user, "python": "../../../env/bin/python",
                                                  "hide": list(hide)}, indent=1) + "\n")
    return spec


def open_tree(path):
    """Make ``path`` readable (and its folders enterable) by all, writable by its owner only."""
    for root, dirs, files in os.walk(path):
        for p in [root, *(os.path.join(root, f) for f in files)]:
            if os.path.islink(p):
                continue
            mode = stat.S_IMODE(os.lstat(p).st_mode)
            extra = 0o055 if (os.path.isdir(p) or mode & 0o100) else 0o044
            os.chmod(p, (mode | extra) & ~0o022)


def instructor_paths():
    """What the kernel's user must not read: the grader's environment, its prp3lib, the answer keys."""
    import prp3lib
    paths = [Path(sys.prefix), Path(prp3lib.__file__).resolve().parent, ROOT / "_build" / "answers"]
    return [p for p in paths if p.exists()]


def lock_instructor(paths):
    """Remove the permissions of other users on ``paths``; returns those changed."""
    changed = []
    for p in paths:
        mode = stat.S_IMODE(p.stat().st_mode)
        if mode & 0o007:
            p.chmod(mode & ~0o007)
            changed.append(str(p))
    return changed


_PROBE = r"""
import json, os, sys
course, probes = sys.argv[1], json.loads(sys.argv[2])
out = {}
for name, path in probes.items():
    try:
        if os.path.isdir(path):
            os.listdir(path)
        else:
            open(path, "rb").read(1)
        out[name] = "allowed"
    except OSError as err:
        out[name] = type(err).__name__
try:
    import prp3lib.exercises as ex
    out["prp3lib"] = ex.__file__
    out["reference"] = hasattr(ex, "reference") or hasattr(ex, "get")
except Exception as err:
    out["prp3lib"] = "missing: " + repr(err)
    out["reference"] = False
print(json.dumps(out))
"""


def boundary_problems(course, user, instructor=()):
    """What the kernel's user can reach and must not (empty: the boundary holds), checked as that user."""
    course = Path(course).resolve()
    probes = {"the gradebook": course / "gradebook.db", "source/": course / "source",
              "submitted/": course / "submitted", "autograded/": course / "autograded",
              "feedback/": course / "feedback", "the course settings": course / "prp3_course.json",
              "the course secret": course / "prp3-secret.txt",
              "the nbgrader config": course / "nbgrader_config.py"}
    for sub in sorted((course / "submitted").glob("*/*/*.ipynb")) if os.geteuid() == 0 else []:
        probes[f"a submission ({sub.relative_to(course)})"] = sub
    for p in instructor:
        probes[f"the instructor's {p}"] = p
    probes = {k: str(v) for k, v in probes.items() if v.exists()}
    env_python = course / "kernel" / "env" / "bin" / "python"
    res = as_user(user, [str(env_python), "-c", _PROBE, str(course), json.dumps(probes)])
    if res.returncode != 0:
        return [f"the kernel's Python does not run as {user!r} (exit {res.returncode}): {res.stderr.strip()[-500:]}"]
    seen = json.loads(res.stdout)
    problems = [f"{user!r} can read {name} ({probes[name]})" for name in probes if seen[name] == "allowed"]
    if not str(seen["prp3lib"]).startswith(str(course / "kernel" / "env")):
        problems.append(f"the kernel's prp3lib is not the kit's in kernel/env: {seen['prp3lib']}")
    if seen["reference"]:
        problems.append("the kernel's prp3lib.exercises has reference answers (reference/get)")
    return problems


def setup(course, user=USER, lock=True):
    """Everything above; returns the boundary check's probes that were tried (raises SetupError on a hole)."""
    course = Path(course).resolve()
    if not (course / "nbgrader_config.py").is_file():
        raise SetupError(f"{course} is not a course directory of tools/course.py (no nbgrader_config.py)")
    if os.geteuid() != 0:
        raise SetupError("the grading kernel runs as another user: run the course set-up (and nbgrader "
                         "autograde) as root, or grade in a container (book/instructors.md)")
    ensure_user(user)
    python = kernel_python(user)
    settings = json.loads((course / "prp3_course.json").read_text())
    pins, wheel_name, wheel = kernel_requirements(settings.get("seed"))
    build_env(course, python, pins, wheel_name, wheel)
    write_kernelspec(course, user, hidden_tops(course, python))
    settings["kernel_user"] = user
    (course / "prp3_course.json").write_text(json.dumps(settings, indent=1) + "\n")
    open_tree(course / "kernel")
    _tool("prp3_grading").lock_course(course)
    instructor = instructor_paths()
    changed = lock_instructor(instructor) if lock else []
    problems = boundary_problems(course, user, instructor)
    if problems:
        raise SetupError("the grading boundary does not hold:\n  " + "\n  ".join(problems))
    return changed


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--course", type=Path, default=ROOT / "_build" / "course")
    ap.add_argument("--user", default=USER, help=f"the kernel's user (default {USER})")
    ap.add_argument("--no-lock-instructor", action="store_true",
                    help="do not close the instructor's environment to other users (the check still runs)")
    args = ap.parse_args(argv)
    try:
        changed = setup(args.course, args.user, lock=not args.no_lock_instructor)
    except SetupError as err:
        print(f"course set-up: {err}", file=sys.stderr)
        return 1
    for path in changed:
        print(f"course set-up: closed to other users: {path}")
    print(f"course set-up: kernel {KERNEL_NAME!r} runs as {args.user!r} with the student kit "
          f"({args.course}/kernel); the boundary check passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
