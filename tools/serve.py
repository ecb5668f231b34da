"""A local static HTTP server, for the PDF editions (``tools.pdf``) and the tests.

>>> import tempfile, urllib.request
>>> from pathlib import Path
>>> with tempfile.TemporaryDirectory() as folder:
...     _ = (Path(folder) / "a.txt").write_text("hi")
...     with serve(folder) as base:
...         urllib.request.urlopen(base + "/a.txt").read()
b'hi'
"""
from __future__ import annotations

import contextlib
import functools
import http.server
import threading
from pathlib import Path

HOST = "127.0.0.1"


class QuietHandler(http.server.SimpleHTTPRequestHandler):
    """The standard library's static file handler, without a log line per request."""

    def log_message(self, format, *args):  # noqa: A002 - signature of the base class
        pass


@contextlib.contextmanager
def serve(folder, host: str = HOST):
    """Serve ``folder`` on ``host`` at a free port, in a daemon thread; yields the base URL (no trailing ``/``).

    The server stops and closes its socket when the ``with`` block ends, even on an exception.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise FileNotFoundError(f"serve: no folder {folder} to serve")
    handler = functools.partial(QuietHandler, directory=str(folder))
    server = http.server.ThreadingHTTPServer((host, 0), handler)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://{host}:{server.server_address[1]}"
    finally:
        server.shutdown()
        server.server_close()
        thread.join()
