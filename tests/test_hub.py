"""A class on a real JupyterHub: an instructor and two students, from the hub's login to the grades.

One test, marked ``coursework`` (make test-coursework), about a minute and a half on 2 cores:

* a JupyterHub (the dummy authenticator, the simple local-process spawner) and its
  configurable-http-proxy (npm, package.json) on 127.0.0.1, with free ports picked now and
  every file of theirs in the test's temp directory;
* the instructor writes the course as ``make course`` does and runs, in a kernel of their own
  single-user server (their environment, the closest stand-in for their terminal), **the
  command blocks of book/course-guide.md**: importing the roster, release, collect, autograde,
  feedback, re-grading one student, the grades' CSV for a learning-management system;
* the guide's shared nbgrader configuration is the one the servers read (``JUPYTER_CONFIG_PATH``);
* each student (the roster's first two ids) logs in through the hub's REST API (a token from
  username and password), starts a server, follows the book's JupyterHub (nbgitpuller) links of
  the reader and the student edition against a local git repository laid out as the published
  repository (branch ``main``: the chapter sources; ``gh-pages``: the notebooks), fetches the
  assignment through the nbgrader server extension (the route the JupyterLab
  assignment list takes), runs cells in a kernel of their server (which numbers they see),
  saves their answers through the contents API and submits.

The students' answers: the first student the worked solutions, run in her kernel; the second
her first answer copied as numbers, a wrong number for the second exercise and his own worked
solutions for the rest. The grades expected follow from that, not from nbgrader.
"""
from __future__ import annotations

import asyncio
import csv
import importlib.util
import json
import os
import re
import secrets
import shutil
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.parse
import urllib.request
import uuid
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parent.parent
BIN = Path(sys.executable).parent
CHP = ROOT / "node_modules" / ".bin" / "configurable-http-proxy"
GUIDE = ROOT / "book" / "course-guide.md"
ASSIGNMENT = "03-geometry"
COURSE_ID = "prp3-book"
INSTRUCTOR = "instructor"
REPO_NAME = "prp3-book"            # the GitHub repository's name: nbgitpuller's default folder
START = time.monotonic()
#: The guide's blocks that another test runs.
RUN_ELSEWHERE = {"guide-users-env": "tests/test_licence_and_binder.py::test_binder_and_the_install_cell_in_a_fresh_venv",
                 "guide-exam": "tests/test_hub.py::test_an_exam_has_numbers_of_its_own"}
pytestmark = pytest.mark.coursework


def _tool(name):
    return importlib.import_module(f"tools.{name}")


def _extension(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "book" / "_ext" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def log(msg):
    print(f"[{time.monotonic() - START:6.1f} s] {msg}", flush=True)


# ------------------------------------------------------------------ the guide's blocks
_BLOCK = re.compile(r"^```\{code-block\} (?P<lang>\w+)\n(?P<options>(?::\w+:[^\n]*\n)*)\n?(?P<body>.*?)^```$", re.M | re.S)


def guide_blocks(text):
    """The guide's ``{code-block}`` blocks: ``{name: (language, body)}``; every block has a ``:name:``."""
    out = {}
    for m in _BLOCK.finditer(text):
        options = dict(re.findall(r"^:(\w+):\s*(.*)$", m.group("options"), re.M))
        assert "name" in options, f"a code block of the guide has no :name: ({m.group('body')[:60]!r})"
        assert options["name"] not in out, f"two blocks of the guide are named {options['name']}"
        out[options["name"]] = (m.group("lang"), m.group("body"))
    return out


# ------------------------------------------------------------------ HTTP and the kernel
def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Http:
    """A tiny REST client of the hub (``token`` sent as ``Authorization: token ...``)."""

    def __init__(self, base, token=None):
        self.base, self.token = base.rstrip("/"), token

    def request(self, method, path, body=None, token=None, expect=(200, 201, 202, 204), timeout=300,
                redirect=True, raw=False):
        token = token or self.token
        data = None if body is None else json.dumps(body).encode()
        req = urllib.request.Request(self.base + path, data=data, method=method)
        if token:
            req.add_header("Authorization", f"token {token}")
        if data is not None:
            req.add_header("Content-Type", "application/json")
        opener = urllib.request.build_opener() if redirect else urllib.request.build_opener(_NoRedirect)
        try:
            with opener.open(req, timeout=timeout) as res:
                status, text, headers = res.status, res.read().decode(), res.headers
        except urllib.error.HTTPError as err:
            status, text, headers = err.code, err.read().decode(errors="replace"), err.headers
        assert status in expect, f"{method} {path}: {status} {text[:1500]}"
        if raw:
            return status, text, headers
        return json.loads(text) if text.strip() else None


class _NoRedirect(urllib.request.HTTPRedirectHandler):
    def redirect_request(self, *args, **kwargs):
        return None


async def _execute(ws_url, token, code, timeout):
    """Run ``code`` in a kernel over its websocket; returns (stdout, error or None)."""
    from tornado.httpclient import HTTPRequest
    from tornado.websocket import websocket_connect
    conn = await websocket_connect(HTTPRequest(ws_url, headers={"Authorization": f"token {token}"}))
    msg_id = uuid.uuid4().hex
    conn.write_message(json.dumps({
        "header": {"msg_id": msg_id, "username": "test", "session": uuid.uuid4().hex,
                   "msg_type": "execute_request", "version": "5.3"},
        "parent_header": {}, "metadata": {}, "channel": "shell", "buffers": [],
        "content": {"code": code, "silent": False, "store_history": False, "user_expressions": {},
                    "allow_stdin": False, "stop_on_error": True}}))
    out, error, replied, idle = [], None, False, False
    deadline = time.monotonic() + timeout
    pending = conn.read_message()
    try:
        while not (replied and idle):
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError(f"the kernel did not finish within {timeout} s: {''.join(out)[-2000:]}")
            # a receive timeout well under the server's 30 s ping; the pending read is kept, not cancelled
            done, _ = await asyncio.wait({pending}, timeout=min(10.0, left))
            if not done:
                continue
            raw, pending = pending.result(), conn.read_message()
            if raw is None:
                raise ConnectionError(f"the kernel's websocket closed: {''.join(out)[-2000:]}")
            msg = json.loads(raw)
            if msg.get("parent_header", {}).get("msg_id") != msg_id:
                continue
            kind, content = msg["msg_type"], msg["content"]
            if kind == "stream":
                out.append(content["text"])
            elif kind == "error":
                error = f"{content['ename']}: {content['evalue']}"
            elif kind == "execute_reply":
                replied = True
                if content.get("status") != "ok" and error is None:
                    error = f"{content.get('ename')}: {content.get('evalue')}"
            elif kind == "status" and content.get("execution_state") == "idle":
                idle = True
    finally:
        conn.close()
    return "".join(out), error


class Server:
    """A user's single-user server behind the hub's proxy, reached with the user's own token."""

    def __init__(self, hub, name, token, password):
        self.hub, self.name, self.token, self.password = hub, name, token, password
        self.http = Http(f"{hub.public}/user/{name}", token)
        self.kernel = None

    def run(self, code, timeout=240, path=""):
        """Run ``code`` in the user's kernel (started in folder ``path`` of their server on first use)."""
        if self.kernel is None:
            self.kernel = self.http.request("POST", "/api/kernels", {"name": "python3", "path": path})["id"]
        ws = f"ws://127.0.0.1:{self.hub.port}/user/{self.name}/api/kernels/{self.kernel}/channels"
        out, error = asyncio.run(_execute(ws, self.token, code, timeout))
        assert error is None, f"{self.name}'s kernel: {error}\n{out[-3000:]}"
        return out

    def shell(self, script, cwd, timeout=300):
        """A bash script run from the user's kernel (their server's environment); returns its output."""
        code = ("import subprocess\n"
                f"r = subprocess.run({script!r}, shell=True, executable='/bin/bash', cwd={str(cwd)!r}, "
                "stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)\n"
                "print(r.stdout)\nprint('EXIT', r.returncode)")
        out = self.run(code, timeout=timeout)
        assert out.rstrip().endswith("EXIT 0"), f"{self.name} ran\n{script}\nand got\n{out[-4000:]}"
        return out

    def browser(self):
        """A cookie session logged in through the hub's login form, as a browser is (username, password)."""
        import http.cookiejar
        if getattr(self, "_browser", None) is None:
            jar = http.cookiejar.CookieJar()
            self._browser = urllib.request.build_opener(urllib.request.HTTPCookieProcessor(jar), _NoRedirect)
            with self._browser.open(f"{self.hub.public}/hub/login", timeout=60) as res:
                form = res.read().decode()
            xsrf = re.search(r'name="_xsrf" value="([^"]+)"', form).group(1)
            data = urllib.parse.urlencode({"username": self.name, "password": self.password, "_xsrf": xsrf})
            try:
                self._browser.open(f"{self.hub.public}/hub/login", data.encode(), timeout=60)
                raise AssertionError(f"{self.name}: the login form did not redirect")
            except urllib.error.HTTPError as err:
                assert err.code == 302, f"{self.name}: login answered {err.code}"
        return self._browser

    def pull(self, link):
        """Follow a hub (nbgitpuller) link as a logged-in browser: the hub's redirect, then the puller's API."""
        location, hops = link, []
        while not hops or urllib.parse.urlsplit(location).path.startswith("/hub/"):
            assert len(hops) < 5, f"{link}: redirected {hops}"
            try:
                self.browser().open(urllib.parse.urljoin(self.hub.public, location), timeout=120)
                raise AssertionError(f"{location} did not redirect")
            except urllib.error.HTTPError as err:
                assert err.code == 302, f"{location}: {err.code}"
                location = err.headers["Location"]
                hops.append(location)
        target = urllib.parse.urlsplit(location)
        assert target.path == f"/user/{self.name}/git-pull", location
        self.pull_api(target.query)
        return urllib.parse.parse_qs(target.query)

    def pull_api(self, query):
        """nbgitpuller's API (what its page calls): an event stream that must end in ``finished``."""
        _, text, _ = self.http.request("GET", f"/git-pull/api?{query}", raw=True, timeout=120)
        phases = [json.loads(line[5:]) for line in text.splitlines() if line.startswith("data:")]
        assert phases and phases[-1].get("phase") == "finished", text[-2000:]


class Hub:
    """JupyterHub and its proxy on 127.0.0.1, every file in ``tmp``; stopped by ``stop``."""

    def __init__(self, tmp, config_path):
        self.tmp = tmp
        self.port, hub_port, api_port = free_port(), free_port(), free_port()
        self.public = f"http://127.0.0.1:{self.port}"
        self.admin_token = secrets.token_hex(32)
        self.home = tmp / "home"
        self.home.mkdir()
        self.home.chmod(0o711)
        args = ["--allow-root"] if os.geteuid() == 0 else []
        config = f"""
c = get_config()  # noqa
c.JupyterHub.ip = "127.0.0.1"
c.JupyterHub.port = {self.port}
c.JupyterHub.hub_ip = "127.0.0.1"
c.JupyterHub.hub_port = {hub_port}
c.ConfigurableHTTPProxy.api_url = "http://127.0.0.1:{api_port}"
c.ConfigurableHTTPProxy.command = [{str(CHP)!r}]
c.ConfigurableHTTPProxy.pid_file = {str(tmp / 'proxy.pid')!r}
c.JupyterHub.pid_file = {str(tmp / 'hub.pid')!r}
c.JupyterHub.cookie_secret_file = {str(tmp / 'cookie_secret')!r}
c.JupyterHub.db_url = "sqlite:///{tmp / 'hub.sqlite'}"
c.JupyterHub.authenticator_class = "dummy"
c.Authenticator.allow_all = True
c.JupyterHub.spawner_class = "simple"
c.SimpleLocalProcessSpawner.home_dir_template = {str(self.home / '{username}')!r}
c.Spawner.cmd = [{str(BIN / 'jupyterhub-singleuser')!r}]
c.Spawner.args = {args!r}
c.Spawner.default_url = "/lab"
c.Spawner.start_timeout = 120
c.Spawner.http_timeout = 120
c.Spawner.environment = {{"JUPYTER_CONFIG_PATH": {str(config_path)!r}, "MPLBACKEND": "Agg",
                          "PATH": {f"{BIN}{os.pathsep}/usr/local/bin:/usr/bin:/bin"!r}}}
c.JupyterHub.services = [{{"name": "course-admin", "api_token": {self.admin_token!r}}}]
c.JupyterHub.load_roles = [{{"name": "course-admin", "services": ["course-admin"],
                             "scopes": ["admin:users", "admin:servers", "tokens"]}}]
"""
        (tmp / "jupyterhub_config.py").write_text(config)
        env = {k: v for k, v in os.environ.items()
               if not k.startswith(("JUPYTER", "PRP3_", "PYTHONPATH", "CONFIGPROXY"))}
        env["PATH"] = f"{BIN}{os.pathsep}{env.get('PATH', '')}"
        self.log_file = open(tmp / "hub.log", "w")
        self.proc = subprocess.Popen([str(BIN / "jupyterhub"), "-f", str(tmp / "jupyterhub_config.py")],
                                     cwd=tmp, env=env, stdout=self.log_file, stderr=subprocess.STDOUT,
                                     start_new_session=True)
        self.api = Http(f"{self.public}/hub/api", self.admin_token)
        deadline = time.monotonic() + 60
        while True:
            try:
                self.api.request("GET", "/", timeout=5)
                break
            except (OSError, AssertionError):
                if self.proc.poll() is not None or time.monotonic() > deadline:
                    raise RuntimeError(f"the hub did not start:\n{self.log()}")
                time.sleep(0.3)
        self.processes = set()

    def log(self):
        self.log_file.flush()
        return (self.tmp / "hub.log").read_text()[-6000:]

    def login(self, name, password):
        """Create the user (as the admin service), then get their token by username and password."""
        self.api.request("POST", f"/users/{name}", expect=(201, 409))
        token = self.api.request("POST", f"/users/{name}/tokens", {
            "auth": {"username": name, "password": password}, "note": "test login"}, token="-")["token"]
        assert self.api.request("GET", "/user", token=token)["name"] == name
        self.api.request("POST", f"/users/{name}/server", token=token, expect=(201, 202))
        deadline = time.monotonic() + 120
        while not self.api.request("GET", f"/users/{name}")["servers"].get("", {}).get("ready"):
            assert time.monotonic() < deadline, f"{name}'s server did not start:\n{self.log()}"
            time.sleep(0.3)
        self._record()
        return Server(self, name, token, password)

    def memory_mb(self, name):
        """Resident memory (MB) of ``name``'s single-user server and its kernels."""
        import psutil
        total = 0
        for p in psutil.Process(self.proc.pid).children(recursive=True):
            try:
                if p.environ().get("JUPYTERHUB_USER") == name and "jupyterhub-singleuser" in " ".join(p.cmdline()):
                    total += sum(q.memory_info().rss for q in [p, *p.children(recursive=True)])
            except psutil.Error:
                continue
        assert total > 0, f"no server of {name} found"
        return total / 2**20

    def _record(self):
        import psutil
        try:
            self.processes |= {p.pid for p in psutil.Process(self.proc.pid).children(recursive=True)}
        except psutil.NoSuchProcess:
            pass

    def stop(self):
        """SIGTERM to the hub (it stops the servers and the proxy), then end what remains, by id."""
        import psutil
        self._record()
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
        for pid in self.processes:
            try:
                p = psutil.Process(pid)
                p.terminate()
                p.wait(5)
            except psutil.NoSuchProcess:
                pass
            except psutil.TimeoutExpired:
                p.kill()
        self.log_file.close()


# ------------------------------------------------------------------ the course repository
def git(cwd, *args):
    env = dict(os.environ, GIT_AUTHOR_NAME="prp3", GIT_AUTHOR_EMAIL="prp3@localhost",
               GIT_COMMITTER_NAME="prp3", GIT_COMMITTER_EMAIL="prp3@localhost")
    subprocess.run(["git", *args], cwd=cwd, check=True, capture_output=True, env=env)


def published_repository(path, chapters):
    """A git repository laid out as the book's: ``main`` (chapter sources), ``gh-pages`` (the notebooks).

    On ``gh-pages``, as ``make pages`` publishes them: the reader notebooks in ``book/`` and the
    student notebooks in ``student/book/`` (tools/editions.py writes both).
    """
    editions = _tool("editions")
    path.mkdir(parents=True)
    git(path, "init", "-q", "-b", "main")
    (path / "book").mkdir()
    for ch in chapters:
        shutil.copy2(ch, path / "book" / ch.name)
    git(path, "add", "-A")
    git(path, "commit", "-q", "-m", "the chapters")
    git(path, "checkout", "-q", "--orphan", "gh-pages")
    git(path, "rm", "-rq", "--cached", ".")
    shutil.rmtree(path / "book")
    for edition, out in (("reader", path / "book"), ("student", path / "student" / "book")):
        written, problems = editions.write_edition(chapters, ROOT / "book", out, edition)
        assert written and not problems, problems
    git(path, "add", "-A")
    git(path, "commit", "-q", "-m", "the published notebooks")
    git(path, "checkout", "-q", "main")


# ------------------------------------------------------------------ the test
@pytest.fixture
def course_tmp():
    """A temporary folder the grading kernel's user can traverse (pytest's own are 0700, as a home
    the kernel's user cannot enter would be: the course set-up then refuses), outside /tmp (the
    grading kernel's mount namespace empties /tmp of other users' files)."""
    import tempfile
    (ROOT / "_build").mkdir(exist_ok=True)
    path = Path(tempfile.mkdtemp(prefix="hub-test-", dir=ROOT / "_build"))
    path.chmod(0o711)
    yield path
    if os.environ.get("PRP3_KEEP_HUB_TMP"):          # to read the course and the logs after a failure
        print(f"kept {path}")
    else:
        shutil.rmtree(path, ignore_errors=True)


def _grades_csv(path):
    with open(path, newline="") as f:
        return {row["student_id"]: row for row in csv.DictReader(f)}


def _solution_code(cell_source):
    return cell_source.replace("### BEGIN SOLUTION\n", "").replace("\n### END SOLUTION", "")


def test_a_class_on_a_hub(course_tmp):
    tmp_path = course_tmp
    assert CHP.is_file(), "configurable-http-proxy is not installed: run `npm ci` (make setup)"
    blocks = guide_blocks(GUIDE.read_text())
    ran = set()

    # the guide's exchange and shared nbgrader configuration, the exchange in the temp directory
    exchange = tmp_path / "exchange"
    lang, script = blocks["guide-exchange"]
    assert "/srv/nbgrader/exchange" in script
    subprocess.run(["bash", "-c", script.replace("sudo ", "").replace("/srv/nbgrader/exchange", str(exchange))],
                   check=True)
    assert exchange.stat().st_mode & 0o777 == 0o777
    ran.add("guide-exchange")
    etc = tmp_path / "etc-jupyter"
    etc.mkdir()
    lang, shared = blocks["guide-shared-config"]
    assert lang == "python" and '"/srv/nbgrader/exchange"' in shared
    (etc / "nbgrader_config.py").write_text(shared.replace('"/srv/nbgrader/exchange"', repr(str(exchange))))
    ran.add("guide-shared-config")
    lang, roster_text = blocks["guide-roster-csv"]
    roster = list(csv.DictReader(roster_text.splitlines()))
    students = [row["id"] for row in roster][:2]
    assert len(students) == 2 and INSTRUCTOR not in students
    assert f'INSTRUCTORS = {{"{INSTRUCTOR}"}}' in shared
    ran.add("guide-roster-csv")

    hub = Hub(tmp_path, etc)
    try:
        log("hub and proxy up")
        home = hub.home / INSTRUCTOR
        course = home / "prp3-book"
        with ThreadPoolExecutor(4) as pool:
            # the three log in and their servers start, while the instructor writes the course
            logins = {name: pool.submit(hub.login, name, "any password") for name in [INSTRUCTOR, *students]}
            # the course as `make course` writes it, from the instructor's clone of the repository
            home.mkdir(parents=True, exist_ok=True)
            home.chmod(0o711)                  # the grading kernel's user reaches the course
            (home / "prp3-book-src").symlink_to(ROOT)
            (home / "students.csv").write_text(roster_text)
            lang, make_course = blocks["guide-make-course"]
            env = {k: v for k, v in os.environ.items() if not k.startswith(("PRP3_", "JUPYTER"))}
            res = subprocess.run(["bash", "-c", make_course], cwd=home, env=dict(env, HOME=str(home)),
                                 capture_output=True, text=True, timeout=900)
            assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
            assert (course / "source" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb").is_file()
            ran.add("guide-make-course")
            repo = tmp_path / "github" / REPO_NAME
            chapters = [ROOT / "book" / f"{ASSIGNMENT}.md", ROOT / "book" / "01-robot.md"]
            published_repository(repo, chapters)
            servers = {name: f.result() for name, f in logins.items()}
            teacher = servers.pop(INSTRUCTOR)
            log(f"the servers of {INSTRUCTOR}, {', '.join(students)} are up; the course is written")

            def instructor_releases():
                for name in ("guide-roster", "guide-release"):
                    teacher.shell(blocks[name][1], course)
                    ran.add(name)
                    log(f"{INSTRUCTOR} ran {name}")

            released = pool.submit(instructor_releases)
            ext = _extension("prp3_course")
            cfg = _tool("bookconfig").BookConfig(repository_url=f"https://github.com/test-org/{REPO_NAME}")
            source = nbformat.read(course / "source" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb", as_version=4)
            solutions = [(c.metadata["nbgrader"]["grade_id"].removesuffix("-answer"), _solution_code(c.source))
                         for c in source.cells
                         if c.cell_type == "code" and c.metadata.get("nbgrader", {}).get("solution")]
            labels = [label for label, _ in solutions]
            # the chapter's set-up cell and the imports of its later cells (a student runs them on the way
            # to the exercises)
            setup = next(c.source for c in source.cells[1:] if c.cell_type == "code" and "import" in c.source)
            setup += "\n" + "\n".join(line for c in source.cells if c.cell_type == "code" and "nbgrader" not in c.metadata
                                       for line in c.source.splitlines() if re.match(r"(import|from) \w", line))

            def student_works(student):
                """Follow the book's hub links and the student Binder link's pull."""
                server = servers[student]
                folders = {}
                for edition in ("reader", "student"):
                    for ch in chapters:
                        link = ext.launch_url(cfg, edition, "jupyterhub", hub.public, f"book/{ch.stem}")
                        link = link.replace(urllib.parse.quote(cfg.repository_url, safe="/"),
                                            urllib.parse.quote(str(repo), safe="/"))
                        query = server.pull(link)
                        opened = query["urlpath"][0].removeprefix("lab/tree/")
                        model = server.http.request("GET", f"/api/contents/{urllib.parse.quote(opened)}?content=0")
                        assert model["type"] in ("notebook", "file") and Path(opened).stem == ch.stem
                        folders.setdefault(edition, set()).add(opened.split("/")[0])
                assert all(len(f) == 1 for f in folders.values()) and folders["reader"] != folders["student"]
                # the student Binder link: Binder's image has nbgitpuller, the link's urlpath pulls the notebook
                binder = ext.launch_url(cfg, "student", "binder", "https://mybinder.org", f"book/{ASSIGNMENT}")
                inner = urllib.parse.parse_qs(urllib.parse.urlsplit(binder).query)["urlpath"][0]
                assert inner.startswith("git-pull?")
                query = urllib.parse.parse_qs(inner.removeprefix("git-pull?"))
                query["repo"] = [str(repo)]
                server.pull_api(urllib.parse.urlencode(query, doseq=True))
                opened = query["urlpath"][0].removeprefix("lab/tree/")
                assert server.http.request("GET", f"/api/contents/{urllib.parse.quote(opened)}?content=0")["type"] == "notebook"
                log(f"{student} pulled {2 * len(chapters)} chapter links into "
                    f"{sorted(set().union(*folders.values()))}")

            def student_fetches(student):
                """Fetch from the Assignments tab's API; in a kernel in the assignment's folder, the
                numbers this student sees and the answers of the worked solutions for them."""
                server = servers[student]
                listed = server.http.request("GET", f"/assignments?course_id={COURSE_ID}")
                assert [a["assignment_id"] for a in listed["value"] if a["status"] == "released"] == [ASSIGNMENT]
                server.http.request("POST", "/assignments/fetch", {"course_id": COURSE_ID, "assignment_id": ASSIGNMENT})
                code = [setup, "import json, numpy", "from prp3lib.exercises import values",
                        f"print('SEEN', json.dumps({{l: values(l) for l in {labels!r}}}))"]
                for label, solution in solutions:
                    code += [solution, f"print('ANSWER', {label!r}, "
                                       "json.dumps(numpy.asarray(answer, dtype=float).tolist()))"]
                out = server.run("\n".join(code), path=ASSIGNMENT)
                seen = json.loads(re.search(r"^SEEN (.*)$", out, re.M).group(1))
                mine = {m.group(1): json.loads(m.group(2)) for m in re.finditer(r"^ANSWER (\S+) (.*)$", out, re.M)}
                return seen, mine

            pulls = [pool.submit(student_works, student) for student in students]
            released.result()
            assert (exchange / COURSE_ID / "outbound" / ASSIGNMENT / f"{ASSIGNMENT}.ipynb").is_file()
            for f in pulls:
                f.result()
            work = {student: pool.submit(student_fetches, student) for student in students}
            seen = {s: f.result()[0] for s, f in work.items()}
            answers = {s: f.result()[1] for s, f in work.items()}

            def student_submits(student):
                """Write the answers into the fetched notebook, save it (contents API), submit."""
                server = servers[student]
                path = f"/api/contents/{ASSIGNMENT}/{ASSIGNMENT}.ipynb"
                nb = server.http.request("GET", path)
                cells = [c for c in nb["content"]["cells"] if c["cell_type"] == "code"
                         and c.get("metadata", {}).get("nbgrader", {}).get("solution")]
                assert len(cells) == len(solutions) >= 3
                # the first student: her worked solutions; the second: her first answer as numbers
                # (copied), a wrong second answer, his own worked solutions for the rest
                for k, (cell, (label, solution)) in enumerate(zip(cells, solutions)):
                    assert "".join(cell["source"]).strip() == "answer = ...  # YOUR CODE HERE"
                    if student == students[1] and k == 0:
                        cell["source"] = f"answer = {answers[students[0]][label]!r}  # copied"
                    elif student == students[1] and k == 1:
                        cell["source"] = "answer = 12345.678  # a wrong answer"
                    else:
                        cell["source"] = solution
                server.http.request("PUT", path, {"type": "notebook", "format": "json", "content": nb["content"]})
                server.http.request("POST", "/assignments/submit",
                                    {"course_id": COURSE_ID, "assignment_id": ASSIGNMENT})
                log(f"{student} saw {seen[student]} and submitted")

            for f in [pool.submit(student_submits, s) for s in students]:
                f.result()
        assert len(list((exchange / COURSE_ID / "inbound").iterdir())) == 2
        log("memory of each student's server and kernel after the work: "
            + ", ".join(f"{s} {hub.memory_mb(s):.0f} MB" for s in students))

        # the instructor: collect, autograde, feedback, re-grade one student, export (the guide's blocks)
        for name in ("guide-collect", "guide-feedback"):
            teacher.shell(blocks[name][1], course)
            log(f"{INSTRUCTOR} ran {name}")
            ran.add(name)
        for student in students:
            assert (course / "autograded" / student / ASSIGNMENT / f"{ASSIGNMENT}.ipynb").is_file()
            servers[student].http.request("POST", "/assignments/fetch_feedback",
                                          {"course_id": COURSE_ID, "assignment_id": ASSIGNMENT})
            fb = list((hub.home / student / ASSIGNMENT / "feedback").rglob(f"{ASSIGNMENT}.html"))
            assert len(fb) == 1, fb
        lang, regrade = blocks["guide-regrade"]
        assert f"--student {students[1]}" in regrade
        teacher.shell(regrade, course)
        ran.add("guide-regrade")
        teacher.shell(blocks["guide-export"][1], course)
        ran.add("guide-export")
        log(f"{INSTRUCTOR} re-graded {students[1]} and exported the grades")

        # each student's own numbers: different for every exercise with parameters
        with_params = [label for label in labels if seen[students[0]][label]]
        assert with_params and labels[0] in with_params
        for label in with_params:
            assert seen[students[0]][label] != seen[students[1]][label], label
        # what each submitted answer deserves, judged here against the instructor's references (course
        # secret + student id, prp3lib.exercises.answer_key), not by nbgrader: a point when it equals
        # the reference to 1e-3 (a worked solution read off a fine grid is that close: well inside three
        # significant figures), none when it is off by more than 1 % (no answer lies in between)
        import numpy as np
        from prp3lib.exercises import answer_key, read_secret
        secret = read_secret(course)
        submitted = {students[0]: dict(answers[students[0]]),
                     students[1]: {**answers[students[1]], labels[0]: answers[students[0]][labels[0]],
                                   labels[1]: [12345.678]}}
        expected, verdicts = {}, {}
        for student in students:
            key = answer_key(student, secret)
            for label in labels:
                mine, ref = np.ravel(submitted[student][label]), np.ravel(key[label])
                err = float(np.max(np.abs(mine - ref) / np.maximum(np.abs(ref), 1e-9))) if mine.shape == ref.shape else np.inf
                assert err < 1e-3 or err > 1e-2, (student, label, mine, ref)
                verdicts[student, label] = err < 1e-3
            expected[student] = float(sum(verdicts[student, label] for label in labels))
        log("verdicts from answer_key: " + ", ".join(f"{s} {l} {'right' if v else 'wrong'}"
                                                     for (s, l), v in verdicts.items()))
        # the copied answer (another student's numbers) and the wrong number are wrong; the second
        # student's own worked solutions earn what the first student's earn
        assert not verdicts[students[1], labels[0]] and not verdicts[students[1], labels[1]]
        assert all(verdicts[students[1], l] == verdicts[students[0], l] for l in labels[2:])
        # the worked solutions are right for every student's numbers (the instructor's notebook earns every point)
        assert all(verdicts[students[0], label] for label in labels), verdicts
        grades = _grades_csv(course / "grades.csv")
        got = {s: float(grades[s]["score"]) for s in students}
        log(f"grades.csv: {got} (expected {expected}); max {grades[students[0]]['max_score']}")
        assert got == expected
        lms = list(csv.DictReader((course / "grades-lms.csv").read_text().splitlines()))
        assert {row["student_id"]: float(row[ASSIGNMENT]) for row in lms if row["student_id"] in students} == expected
        assert ran | set(RUN_ELSEWHERE) == set(blocks), f"blocks of the guide no test runs: {sorted(set(blocks) - ran)}"
    except BaseException:
        print(f"hub log (tail):\n{hub.log()}")
        raise
    finally:
        hub.stop()
    log("hub stopped")


def test_the_guide_is_an_instructors_page():
    """In the book's table of contents, left out of the student site's."""
    import yaml
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    site = _tool("student_site")
    assert "book/course-guide" in site.toc_files(toc)
    assert "book/course-guide" not in site.toc_files(site.student_toc(toc))
    assert "book/instructors" not in site.toc_files(site.student_toc(toc))


def test_an_exam_has_numbers_of_its_own(course_tmp):
    """The guide's exam block, as the instructor (no hub: their environment and the shared config).

    The exam's secret and numbers are compared with a coursework directory written for the same
    roster and chapter (tools/course.py): every student's every parameterised exercise differs.
    """
    import json as _json
    tmp_path = course_tmp
    blocks = guide_blocks(GUIDE.read_text())
    home, etc, exchange = tmp_path / "home", tmp_path / "etc", tmp_path / "exchange"
    for d in (home, etc, exchange):
        d.mkdir()
    home.chmod(0o711)
    exchange.chmod(0o777)
    (home / "prp3-book-src").symlink_to(ROOT)
    roster_text = blocks["guide-roster-csv"][1]
    (home / "students.csv").write_text(roster_text)
    ids = [row["id"] for row in csv.DictReader(roster_text.splitlines())]
    shared = blocks["guide-shared-config"][1]
    (etc / "nbgrader_config.py").write_text(shared.replace('"/srv/nbgrader/exchange"', repr(str(exchange))))
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PRP3_", "JUPYTER"))}
    env.update(HOME=str(home), JUPYTER_CONFIG_PATH=str(etc), JUPYTERHUB_USER=INSTRUCTOR,
               PATH=f"{BIN}{os.pathsep}{env.get('PATH', '')}")
    lang, script = blocks["guide-exam"]
    res = subprocess.run(["bash", "-e", "-c", script], cwd=home, env=env, capture_output=True, text=True, timeout=900)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    exam = home / "prp3-exam"
    m = re.search(r"CHAPTERS=(\S+)", script)
    chapter = ROOT / m.group(1)
    name = re.search(r"generate_assignment (\S+)", script).group(1)
    released = exchange / COURSE_ID / "outbound" / name
    assert (released / f"{chapter.stem}.ipynb").is_file() and (released / "prp3-params.json").is_file()
    from nbgrader.api import Gradebook
    with Gradebook(f"sqlite:///{exam / 'gradebook.db'}") as gb:
        assert sorted(s.id for s in gb.students) == sorted(ids)
    coursework = tmp_path / "coursework"
    _tool("course").write_course(coursework, [chapter], roster=ids)
    from prp3lib.exercises import read_secret
    assert read_secret(exam) != read_secret(coursework)
    tables = [_json.loads((d / "prp3-params.json").read_text())["students"]
              for d in (released, coursework / "source" / chapter.stem)]
    # drawn from another secret: most rows differ (a parameter with a grid of a few values may
    # fall on the same value by chance), and the exam's table is the exam secret's
    from prp3lib.exercises import params_table
    assert tables[0] == params_table(ids, read_secret(exam))["students"]
    rows = [(tables[0][s][label], tables[1][s][label]) for s in ids for label, row in tables[0][s].items() if row]
    differ = sum(a != b for a, b in rows)
    assert len(rows) >= len(ids) and differ >= 0.8 * len(rows), (differ, len(rows))
    log(f"exam {name}: {differ} of {len(rows)} exercise rows unlike the coursework's")
