#!/usr/bin/env python3
"""Start the course's grading kernel as an unprivileged user, in a scratch copy of the submission.

tools/course_setup.py copies this file into the course's kernelspec
(``kernel/share/kernels/prp3-grading/launch.py``, beside ``launch.json``); the
kernelspec's argv runs it with the grader's interpreter (standard library only)::

    python3 {resource_dir}/launch.py {connection_file} [kernel arguments]

As root it:

1. takes the kernel user's lock (one grading kernel of that user at a time);
2. copies the working directory (``autograded/<student>/<assignment>``: regular files
   and folders only, no symbolic link followed) and the connection file into a
   fresh scratch directory owned by the kernel user, mode 0700;
3. starts ``env/bin/python -m ipykernel_launcher`` there as that user (its own
   group only, a clean environment: ``PRP3_STUDENT``, ``NBGRADER_EXECUTION``, ``JPY_PARENT_PID``,
   HOME and the caches in the scratch directory), in this process's group, so
   that jupyter_client's interrupt and kill reach it;
4. hides, in a mount namespace of its own (when the system allows one), the
   directories ``launch.json`` names (``hide``: the top folders of the course, of
   the grader's environment and of the instructor's prp3lib, so also any other
   checkout of the book there) under empty tmpfs mounts, with the kernel's
   environment bound read-only into the scratch directory first; ``/dev/shm``
   and ``/var/tmp`` are fresh too;
5. when the kernel ends, or this launcher is killed (a watcher in its own session
   notices), kills every process of the kernel user (``kill(-1)`` as that user:
   also a process that left the group) and removes the scratch directory.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import fcntl
import json
import os
import pwd
import resource
import select
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
KEEP_ENV = ("PRP3_STUDENT", "NBGRADER_EXECUTION", "JPY_PARENT_PID", "LANG", "LC_ALL", "TZ")
MAX_PROCESSES = 256
#: Left to every user in the kernel's mount namespace, whatever ``launch.json`` asks to hide.
SYSTEM = frozenset({"/", "/usr", "/bin", "/sbin", "/lib", "/lib32", "/lib64", "/etc", "/proc", "/sys", "/dev",
                    "/run", "/tmp", "/var"})
_CLONE_NEWNS, _MS_RDONLY, _MS_NOSUID, _MS_NODEV, _MS_REMOUNT, _MS_BIND, _MS_REC, _MS_PRIVATE = (
    0x20000, 0x1, 0x2, 0x4, 0x20, 0x1000, 0x4000, 0x40000)
_MNT_DETACH = 0x2


def _settings():
    return json.loads((HERE / "launch.json").read_text())


def _copy_tree(src, dst, uid, gid):
    """Copy the regular files and folders under ``src`` to ``dst`` (owned by uid:gid); links are skipped."""
    dst.mkdir(mode=0o700)
    os.chown(dst, uid, gid)
    for root, dirs, files in os.walk(src, followlinks=False):
        rel = Path(root).relative_to(src)
        for name in dirs:
            if not (Path(root) / name).is_symlink():
                (dst / rel / name).mkdir(mode=0o700)
                os.chown(dst / rel / name, uid, gid)
        for name in files:
            path = Path(root) / name
            if path.is_symlink() or not path.is_file():
                continue
            target = dst / rel / name
            shutil.copyfile(path, target, follow_symlinks=False)
            os.chown(target, uid, gid)
            target.chmod(0o600)
        dirs[:] = [d for d in dirs if not (Path(root) / d).is_symlink()]


def _processes_of(uid):
    pids = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            if entry.stat().st_uid != uid:
                continue
            state = (entry / "stat").read_text().rsplit(")", 1)[1].split()[0]
        except (OSError, IndexError):
            continue
        if state not in ("Z", "X"):
            pids.append(int(entry.name))
    return pids


def kill_user(uid, gid, rounds=100):
    """Kill every process of ``uid`` (``kill(-1, SIGKILL)`` from a child that has become ``uid``)."""
    for _ in range(rounds):
        if not _processes_of(uid):
            return True
        child = os.fork()
        if child == 0:
            try:
                os.setgroups([])
                os.setgid(gid)
                os.setuid(uid)
                os.kill(-1, signal.SIGKILL)
            finally:
                os._exit(0)
        os.waitpid(child, 0)
        time.sleep(0.02)
    return not _processes_of(uid)


def _cleanup(uid, gid, scratch):
    kill_user(uid, gid)
    shutil.rmtree(scratch, ignore_errors=True)
    for shared in ("/tmp", "/var/tmp", "/dev/shm"):     # nothing left there for the next student's kernel
        for entry in Path(shared).iterdir() if Path(shared).is_dir() else ():
            try:
                if entry.lstat().st_uid == uid:
                    shutil.rmtree(entry) if entry.is_dir() and not entry.is_symlink() else entry.unlink()
            except OSError:
                pass


def _libc_call(name, *args):
    libc = ctypes.CDLL(ctypes.util.find_library("c"), use_errno=True)
    if getattr(libc, name)(*args) != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"{name}: {os.strerror(err)}")


def _mount(source, target, fstype, flags, data=None):
    enc = lambda x: None if x is None else str(x).encode()  # noqa: E731
    _libc_call("mount", enc(source), enc(target), enc(fstype), ctypes.c_ulong(flags), enc(data))


def hide(paths, env, view):
    """In a new mount namespace of this process: ``env`` read-only at ``view``, an empty tmpfs over ``paths``.

    Returns the paths hidden; raises OSError where mount namespaces are not allowed
    (a container without CAP_SYS_ADMIN): the launcher then goes on with the file
    permissions alone and says so.
    """
    _libc_call("unshare", _CLONE_NEWNS)
    _mount(None, "/", None, _MS_REC | _MS_PRIVATE)
    view.mkdir(exist_ok=True)
    _mount(env, view, None, _MS_BIND | _MS_REC)
    _mount(None, view, None, _MS_REMOUNT | _MS_BIND | _MS_RDONLY)
    hidden = []
    for path in [*(p for p in paths if str(p) not in SYSTEM), "/dev/shm", "/var/tmp"]:
        if Path(path).is_dir():
            _mount("tmpfs", path, "tmpfs", _MS_NOSUID | _MS_NODEV, "size=1m,mode=0755")
            hidden.append(str(path))
    return hidden


def _watch(launcher_pid, uid, gid, scratch):
    """The watcher: wait for the launcher to end (even by SIGKILL), then clean up; holds the lock until then."""
    try:
        fd = os.pidfd_open(launcher_pid)
        select.select([fd], [], [])
    except (OSError, AttributeError):
        while Path(f"/proc/{launcher_pid}").exists():
            time.sleep(0.2)
    _cleanup(uid, gid, scratch)


def _lock(user):
    lock_dir = Path("/run/prp3-grading")
    lock_dir.mkdir(mode=0o700, exist_ok=True)
    fd = os.open(lock_dir / f"{user}.lock", os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW, 0o600)
    deadline = time.monotonic() + 120
    while True:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            return fd
        except BlockingIOError:
            if time.monotonic() > deadline:
                sys.exit(f"prp3 grading kernel: the lock of user {user!r} is still held after 120 s")
            time.sleep(0.1)


def _limits():
    resource.setrlimit(resource.RLIMIT_NPROC, (MAX_PROCESSES, MAX_PROCESSES))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def main(argv):
    if len(argv) >= 5 and argv[0] == "--watch":
        _watch(int(argv[1]), int(argv[2]), int(argv[3]), Path(argv[4]))
        return 0
    if not argv:
        sys.exit("usage: launch.py CONNECTION_FILE [kernel arguments]")
    settings = _settings()
    user = pwd.getpwnam(settings["user"])
    if os.geteuid() != 0:
        sys.exit(f"prp3 grading kernel: the grader must run as root to start the kernel as {user.pw_name!r}")
    uid, gid = user.pw_uid, user.pw_gid
    python = Path(os.path.normpath(HERE / settings["python"]))     # the venv's own link, not resolved
    lock_fd = _lock(user.pw_name)
    kill_user(uid, gid)                                  # nothing of an earlier kernel survives
    scratch = Path(tempfile.mkdtemp(prefix=f"prp3-kernel-{user.pw_name}-"))
    os.chown(scratch, uid, gid)
    subprocess.Popen([sys.executable, str(Path(__file__).resolve()), "--watch", str(os.getpid()),
                                str(uid), str(gid), str(scratch)],
                               start_new_session=True, pass_fds=(lock_fd,), stdin=subprocess.DEVNULL)
    hidden = []
    try:
        work = scratch / "work"
        _copy_tree(Path.cwd(), work, uid, gid)
        connection = scratch / "connection.json"
        shutil.copyfile(argv[0], connection)
        os.chown(connection, uid, gid)
        connection.chmod(0o600)
        home = scratch / "home"
        home.mkdir(mode=0o700)
        os.chown(home, uid, gid)
        try:     # from here on this process sees the kernel's view: the environment in scratch, no course
            hidden = hide(settings.get("hide", []), python.parent.parent, scratch / "env")
            python = scratch / "env" / "bin" / python.name
        except OSError as err:
            print(f"prp3 grading kernel: no mount namespace ({err}); the file permissions alone keep "
                  "the kernel out of the grader's files", file=sys.stderr)
        env = {k: os.environ[k] for k in KEEP_ENV if k in os.environ}
        env.update(HOME=str(home), TMPDIR=str(home), USER=user.pw_name, LOGNAME=user.pw_name,
                   PATH=f"{Path(python).parent}:/usr/bin:/bin", PYTHONNOUSERSITE="1",
                   MPLCONFIGDIR=str(home / ".matplotlib"), IPYTHONDIR=str(home / ".ipython"),
                   JUPYTER_RUNTIME_DIR=str(home / ".runtime"))
        signal.signal(signal.SIGINT, lambda *_: None)    # an interrupt is the kernel's (same group)
        kernel = subprocess.Popen([str(python), "-m", "ipykernel_launcher", "-f", str(connection), *argv[1:]],
                                  cwd=work, env=env, user=uid, group=gid, extra_groups=[], umask=0o077,
                                  preexec_fn=_limits, stdin=subprocess.DEVNULL)
        signal.signal(signal.SIGTERM, lambda *_: kernel.terminate())
        code = kernel.wait()
    finally:
        kill_user(uid, gid)
        try:             # never remove through the environment's (read-only) bind mount
            _libc_call("umount2", str(scratch / "env").encode(), _MNT_DETACH)
        except OSError:
            pass
        _cleanup(uid, gid, scratch)
    return code                                          # the watcher cleans up again, then frees the lock


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
