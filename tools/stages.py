"""The table of ``make test``'s stages: when each started, how long it ran, how it ended.

Usage::

    python -m tools.stages _build/test-stages stage-unit stage-nbval ...

The Makefile's ``stage`` function writes one file per stage into the folder,
``_build/test-stages/NAME``, holding ``START END EXIT`` (seconds since the epoch and the
exit status), and ``make test`` writes ``.start`` when it begins. A stage that has no file
did not run (a stage it needs failed). This prints one line per stage, in the order they
started, then the wall time, and exits 0: the status of ``make test`` is make's own.
"""
from __future__ import annotations

import sys
from pathlib import Path


def read_stages(folder, names):
    """Each stage's ``(name, start, end, exit)``; ``None`` times for a stage that did not run.

    ``names`` may carry make's ``stage-`` prefix. A file that does not hold three numbers
    raises ``ValueError`` naming the file.
    """
    folder = Path(folder)
    rows = []
    for name in names:
        name = name.removeprefix("stage-")
        path = folder / name
        if not path.exists():
            rows.append((name, None, None, None))
            continue
        fields = path.read_text().split()
        try:
            start, end, rc = float(fields[0]), float(fields[1]), int(fields[2])
        except (IndexError, ValueError):
            raise ValueError(f"{path}: expected 'START END EXIT', found {path.read_text()!r}") from None
        rows.append((name, start, end, rc))
    return rows


def table(rows, origin):
    """The lines of the table: stage, start and duration in seconds after ``origin``, status."""
    ran = sorted((r for r in rows if r[1] is not None), key=lambda r: r[1])
    lines = [f"{'stage':<15}{'start':>8}{'time':>8}  status"]
    for name, start, end, rc in ran:
        status = "passed" if rc == 0 else f"FAILED (exit {rc})"
        lines.append(f"{name:<15}{start - origin:>7.0f}s{end - start:>7.0f}s  {status}")
    for name, start, _end, _rc in rows:
        if start is None:
            lines.append(f"{name:<15}{'':>8}{'':>8}  not run (a stage it needs failed)")
    if ran:
        lines.append(f"wall time: {max(r[2] for r in ran) - origin:.0f} s")
    return lines


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if not argv:
        print("usage: python -m tools.stages FOLDER STAGE...", file=sys.stderr)
        return 2
    folder, names = Path(argv[0]), argv[1:]
    rows = read_stages(folder, names)
    start_file = folder / ".start"
    starts = [r[1] for r in rows if r[1] is not None]
    origin = float(start_file.read_text()) if start_file.exists() else min(starts, default=0.0)
    print("---- make test: the stages")
    print("\n".join(table(rows, origin)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
