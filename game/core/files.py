"""Atomic file writes: a crash never leaves a half-written or lost file.

A save writes a temporary file next to the target, fsyncs it, renames it over the
target (atomic on POSIX) and fsyncs the folder. Besides:

* the saved file keeps the old one's permission bits (and owner, where allowed); a
  new file gets the usual ``0666 & ~umask``, not the temporary's 0600;
* a path that is a symbolic link is written through: the link stays, the file it
  points to is replaced (so a level linked into a folder stays linked);
* only a regular file is ever replaced: a device, a pipe or a folder is refused (an
  OSError whose ``strerror`` says so, for the caller's one line), never turned into
  a regular file;
* temporaries are named ``.NAME.PID.RANDOM.tmp``; one left by a save that was killed
  (its process is gone) is removed the next time the same file is saved.
"""

from __future__ import annotations

import contextlib
import errno
import os
import re
import secrets
import stat
import time
from pathlib import Path

STALE_SECONDS = 600  # s; a temporary without a process id is left alone this long


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file, fsync and rename.

    The old file stays intact until the rename. OSError (no permission, disk full, a
    target that is not a regular file) propagates, for the caller to name.
    """
    target = Path(os.path.realpath(path))  # through links to the file they name
    try:
        st = os.stat(target)
    except FileNotFoundError:
        st = None
    if st is not None and not stat.S_ISREG(st.st_mode):
        if stat.S_ISDIR(st.st_mode):
            raise IsADirectoryError(errno.EISDIR, "is a folder, not a regular file", str(path))
        raise OSError(errno.EINVAL, "is a device, a pipe or a socket, not a regular file; "
                      "it was not replaced", str(path))
    folder = target.parent
    _remove_stale_temporaries(target)
    tmp = folder / f".{target.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp"
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)  # umask applies
    try:
        with os.fdopen(fd, "wb") as f:
            if st is not None:  # keep the file's mode and, where allowed, its owner
                os.fchmod(f.fileno(), stat.S_IMODE(st.st_mode))
                if (st.st_uid, st.st_gid) != (os.getuid(), os.getgid()):
                    with contextlib.suppress(OSError):
                        os.fchown(f.fileno(), st.st_uid, st.st_gid)
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, target)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    try:  # make the rename itself durable
        dfd = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(dfd)
        finally:
            os.close(dfd)
    except OSError:
        pass


def read_bounded(path: str | os.PathLike, max_bytes: int) -> bytes:
    """A small file's bytes, never more than ``max_bytes`` read.

    ValueError (with a short reason) for a device, a pipe or a folder (opening a pipe
    would wait for a writer, reading /dev/zero would never end) or a larger file;
    FileNotFoundError and other OSErrors propagate.
    """
    st = os.stat(path)
    if not stat.S_ISREG(st.st_mode):
        raise ValueError("not a regular file")
    with open(path, "rb") as f:
        data = f.read(max_bytes + 1)
    if len(data) > max_bytes:
        raise ValueError(f"over {max_bytes} bytes")
    return data


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    """UTF-8 text version of :func:`atomic_write_bytes`."""
    atomic_write_bytes(path, text.encode("utf-8"))


def check_writable(path: str | os.PathLike, option: str) -> None:
    """Refuse a file ``option`` (``--record``) will write at the end, before the work
    that makes it: a UserError naming the option if ``path`` cannot be saved there.

    Saves are atomic (a temporary file renamed over the target), so the target must be
    a regular file or not exist yet (a FIFO or /dev/full would pass a write test and
    then lose the file at exit), and its folder must take a new file.
    """
    import stat
    import tempfile

    from game.core.errors import UserError

    path = Path(path)
    if path.is_dir():
        raise UserError(f"{option}: {str(path)!r} is a folder, not a file name")
    try:
        mode = os.stat(path).st_mode  # through a link, to the file a save replaces
    except FileNotFoundError:
        mode = None
    except OSError as exc:
        raise UserError(f"{option}: cannot use {str(path)!r} ({exc.strerror})") from None
    if mode is not None and not stat.S_ISREG(mode):
        raise UserError(f"{option}: {str(path)!r} is a device, a pipe or a socket; "
                        "expected a regular file (or a new file name)")
    folder = Path(os.path.realpath(path)).parent
    if not folder.is_dir():
        raise UserError(f"{option}: folder of {str(path)!r} does not exist")
    try:  # the save makes a temporary file beside it; try that now
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
        os.close(fd)
        os.unlink(tmp)
    except OSError as exc:
        raise UserError(f"{option}: cannot write into the folder of {str(path)!r} "
                        f"({exc.strerror})") from None


def _remove_stale_temporaries(target: Path) -> None:
    """Delete ``.NAME.*.tmp`` files of ``target`` left by saves that were killed.

    One with a process id is stale when that process is gone; one without (an older
    name, ``.NAME.RANDOM.tmp``) when it is older than ``STALE_SECONDS``. A running
    save's temporary is never touched.
    """
    pattern = re.compile(rf"^\.{re.escape(target.name)}\.(?:(\d+)\.)?[A-Za-z0-9_]+\.tmp$")
    try:
        names = os.listdir(target.parent)
    except OSError:
        return
    for name in names:
        m = pattern.match(name)
        if not m:
            continue
        tmp = target.parent / name
        try:
            if m.group(1) is not None:
                if _alive(int(m.group(1))):
                    continue
            elif time.time() - os.lstat(tmp).st_mtime < STALE_SECONDS:
                continue
            if stat.S_ISREG(os.lstat(tmp).st_mode):
                os.unlink(tmp)
        except OSError:
            continue


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):
        return True  # another user's process, or a number no process has: leave it
    return True
