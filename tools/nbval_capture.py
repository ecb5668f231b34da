"""A pytest plugin: nbval's run of a notebook edition, kept as the executed notebooks the builds show.

Loaded with ``-p tools.nbval_capture`` beside ``--nbval-lax --nbval-current-env``:

- ``--executed-out DIR``: every notebook whose cells all passed is written to ``DIR``
  (the same name) with the outputs nbval recorded (``IPyNbCell.test_outputs``), an
  execution count per executed cell, the widgets' state (the kernel's ``comm`` messages,
  as nbclient stores it) and its key (:func:`tools.execute.notebook_key`) in
  ``metadata.prp3_execution``. A notebook with a failing cell is not written (an older
  executed notebook of it is removed).
- A notebook whose key equals the one stored in ``DIR`` is deselected at collection: not
  executed again (each chapter once per edition; the builds reuse it).
- ``--nbval-run-skipped``: the cells tagged ``nbval-skip`` run too (the student edition's
  answer placeholders and checks, whose output the student site shows); what skipping them
  proved is checked on the code (:func:`tools.execute.skip_only_names`).

Runs under pytest-xdist with ``--dist loadfile`` (each notebook's cells in one worker, in order).
"""
from __future__ import annotations

import base64
import copy
import time
from pathlib import Path

import nbformat
import pytest

from . import execute

WIDGET_STATE = "application/vnd.jupyter.widget-state+json"


def pytest_addoption(parser):
    group = parser.getgroup("nbval_capture", "executed notebooks from nbval's run (tools.nbval_capture)")
    group.addoption("--executed-out", default=None, type=Path,
                    help="write each notebook whose cells all pass here, with its outputs; "
                         "a notebook already there with the same key is not executed again")
    group.addoption("--nbval-run-skipped", action="store_true",
                    help="run the cells tagged nbval-skip too (their outputs are kept)")


def _is_cell(item) -> bool:
    return type(item).__name__ == "IPyNbCell" and hasattr(item, "test_outputs")


class _Widgets:
    """The widgets' state from the kernel's ``comm_open``/``comm_msg`` messages (nbclient's format)."""

    def __init__(self):
        self.state, self.buffers = {}, {}

    def see(self, msg):
        if msg.get("msg_type") not in ("comm_open", "comm_msg"):
            return
        content = msg.get("content") or {}
        data = content.get("data") or {}
        if "state" not in data:                      # a custom message, not a state update
            return
        comm = content["comm_id"]
        self.state.setdefault(comm, {}).update(data["state"])
        for path, buf in zip(data.get("buffer_paths") or [], msg.get("buffers") or []):
            self.buffers.setdefault(comm, {})[tuple(path)] = {
                "data": base64.b64encode(bytes(buf)).decode("ascii"), "encoding": "base64", "path": path}

    def metadata(self):
        models = {}
        for comm, state in self.state.items():
            if "_model_name" not in state:
                continue
            models[comm] = {"model_name": state["_model_name"], "model_module": state.get("_model_module"),
                            "model_module_version": state.get("_model_module_version"), "state": state}
            if self.buffers.get(comm):
                models[comm]["buffers"] = list(self.buffers[comm].values())
        return {WIDGET_STATE: {"state": models, "version_major": 2, "version_minor": 0}} if models else None


def _with_history(kernel):
    """nbval's execute request, with the history on, as in Jupyter (nbval's has it off).

    IPython reads a trailing ``;`` (no result shown) from the history: without it, a cell
    ``plt.plot(x);`` would show its ``[<Line2D ...>]``, which the book's notebooks do not.
    """
    def execute_cell_input(cell_input, allow_stdin=None):
        return kernel.kc.execute(cell_input, store_history=True, allow_stdin=allow_stdin, stop_on_error=False)
    return execute_cell_input


class Capture:
    def __init__(self, config):
        self.out = Path(config.option.executed_out)
        self.run_skipped = config.option.nbval_run_skipped
        self.keys, self.failed, self.started, self.widgets = {}, set(), {}, {}
        self.deselected = 0

    # ------------------------------------------------------------- collection
    @pytest.hookimpl(trylast=True)
    def pytest_collection_modifyitems(self, session, config, items):
        library = execute.library_digest()
        keep, drop = [], []
        for item in items:
            if not _is_cell(item):
                keep.append(item)
                continue
            nb_file = item.parent
            name = Path(str(nb_file.fspath)).name
            if nb_file not in self.keys:
                self.keys[nb_file] = key = execute.notebook_key(nb_file.nb, library)
                if execute.stored_execution(self.out / name).get("key") != key:
                    self._listen(nb_file)
            if execute.stored_execution(self.out / name).get("key") == self.keys[nb_file]:
                drop.append(item)
                continue
            if self.run_skipped and item.options.get("skip"):
                item.options["skip"] = False
            keep.append(item)
        if drop:
            self.deselected = len({i.parent for i in drop})
            config.hook.pytest_deselected(items=drop)
            items[:] = keep

    def _listen(self, nb_file):
        widgets = self.widgets[nb_file] = _Widgets()
        read = nb_file.get_kernel_message

        def get_kernel_message(*args, **kwargs):
            msg = read(*args, **kwargs)
            widgets.see(msg)
            return msg
        nb_file.get_kernel_message = get_kernel_message

    # ------------------------------------------------------------- the run
    @pytest.hookimpl(hookwrapper=True)
    def pytest_runtest_makereport(self, item, call):
        outcome = yield
        report = outcome.get_result()
        if _is_cell(item) and report.failed:
            self.failed.add(item.parent)

    @pytest.hookimpl(hookwrapper=True)
    def pytest_runtest_setup(self, item):
        yield                                        # the notebook's kernel started (its first cell)
        if _is_cell(item) and item.parent not in self.started:
            self.started[item.parent] = time.perf_counter()
            kernel = item.parent.kernel
            if kernel is not None:
                kernel.execute_cell_input = _with_history(kernel)

    @pytest.hookimpl(trylast=True)
    def pytest_runtest_teardown(self, item, nextitem):
        if not _is_cell(item) or (nextitem is not None and nextitem.parent is item.parent):
            return
        nb_file = item.parent
        target = self.out / Path(str(nb_file.fspath)).name
        if nb_file in self.failed:
            target.unlink(missing_ok=True)
            return
        self.write(nb_file, [i for i in nb_file.session.items if i.parent is nb_file], target)

    def write(self, nb_file, cells, target):
        nb = copy.deepcopy(nb_file.nb)
        code = [c for c in nb.cells if c.cell_type == "code"]
        count = 0
        for item in cells:
            cell = code[item.cell_num]
            if item.test_outputs is None:            # skipped (nbval-skip): not run
                cell.outputs, cell.execution_count = [], None
                continue
            count += 1
            cell.execution_count = count
            cell.outputs = [nbformat.from_dict(dict(o)) for o in item.test_outputs]
            for out in cell.outputs:
                if out.output_type == "execute_result":
                    out.execution_count = count
                elif out.output_type in ("display_data",):
                    out.setdefault("metadata", {})
        widgets = self.widgets.get(nb_file)
        if widgets and widgets.metadata():
            nb.metadata.widgets = widgets.metadata()
        seconds = time.perf_counter() - self.started.get(nb_file, time.perf_counter())
        nb.metadata[execute.META] = {"key": self.keys[nb_file], "seconds": round(seconds, 2)}
        nbformat.validate(nb)
        self.out.mkdir(parents=True, exist_ok=True)
        tmp = target.with_name(target.name + ".tmp")
        nbformat.write(nb, tmp)
        tmp.replace(target)

    @pytest.hookimpl(trylast=True)
    def pytest_sessionfinish(self, session, exitstatus):
        # every notebook unchanged since executed: nothing to run is a success, not "no tests"
        # (under pytest-xdist the controller collects nothing itself: it asks tools.execute)
        if exitstatus != pytest.ExitCode.NO_TESTS_COLLECTED:
            return
        folders = {Path(a).parent if a.endswith(".ipynb") else Path(a) for a in session.config.args}
        if self.deselected or (folders and all(f.is_dir() and list(f.glob("*.ipynb"))
                                               and not execute.pending(f, self.out) for f in folders)):
            session.exitstatus = pytest.ExitCode.OK

    def pytest_report_header(self, config):
        return f"nbval_capture: executed notebooks into {self.out}"


def pytest_configure(config):
    if config.option.executed_out is None:
        return
    if "--nbval-cell-timeout" not in " ".join(config.invocation_params.args):
        config.option.nbval_cell_timeout = execute.timeout()     # _config.yml's, as the builds'
    config.pluginmanager.register(Capture(config), "nbval_capture_run")
