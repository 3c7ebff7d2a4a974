"""Saves keep the file's mode and links, replace only regular files and clean up after a
killed save (issue 12: an editor save turned 0644 into 0600 and a link into a file)."""

import os
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path

import pytest

from game.core.files import atomic_write_text
from game.editor.model import EditorModel

ROOT = Path(__file__).resolve().parents[1]
LEVEL = (ROOT / "levels" / "space" / "level1.toml").read_text()


def mode(path) -> int:
    return stat.S_IMODE(os.stat(path).st_mode)


def new_level(*args):
    return subprocess.run([sys.executable, "-m", "game", "new-level", *map(str, args)],
                          capture_output=True, text=True, cwd=ROOT)


def temporaries(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


@pytest.mark.parametrize("bits", [0o644, 0o640, 0o664])
def test_an_editor_save_keeps_the_files_mode(tmp_path, bits):
    path = tmp_path / "level.toml"
    path.write_text(LEVEL)
    os.chmod(path, bits)
    model = EditorModel(path)
    model.move_to(0, 5.0, 5.0)
    model.save()
    assert mode(path) == bits


def test_a_new_file_gets_the_umask_mode_not_0600(tmp_path):
    old = os.umask(0o022)
    try:
        atomic_write_text(tmp_path / "new.txt", "x")
        proc = new_level("--game", "space", tmp_path / "new.toml")
    finally:
        os.umask(old)
    assert proc.returncode == 0, proc.stderr
    assert mode(tmp_path / "new.txt") == 0o644 and mode(tmp_path / "new.toml") == 0o644


def test_saving_through_a_link_keeps_the_link_and_replaces_its_file(tmp_path):
    real = tmp_path / "real" / "level.toml"
    real.parent.mkdir()
    real.write_text(LEVEL)
    link = tmp_path / "linked.toml"
    link.symlink_to(real)
    model = EditorModel(link)
    model.move_to(0, 7.0, 7.0)
    model.save()
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert real.read_text() == model.text() != LEVEL
    assert temporaries(tmp_path) == [] and temporaries(real.parent) == []


def test_force_replaces_only_regular_files(tmp_path):
    fifo = tmp_path / "pipe.toml"
    os.mkfifo(fifo)
    folder = tmp_path / "folder.toml"
    folder.mkdir()
    dangling = tmp_path / "dangling.toml"
    dangling.symlink_to(tmp_path / "nowhere.toml")
    for path in (fifo, folder, dangling, Path("/dev/null")):
        proc = new_level("--game", "space", path, "--force")
        assert proc.returncode == 2, (path, proc.stderr)
        assert proc.stderr.count("\n") == 1 and "not a regular file" in proc.stderr
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode) and folder.is_dir() and dangling.is_symlink()
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    with pytest.raises(OSError, match="is a device, a pipe or a socket"):
        atomic_write_text(fifo, "x")
    # a link to a regular file is written through, as the editor saves
    target = tmp_path / "target.toml"
    target.write_text("old")
    link = tmp_path / "link.toml"
    link.symlink_to(target)
    assert new_level("--game", "space", link, "--force").returncode == 0
    assert link.is_symlink() and "[level]" in target.read_text()


def test_temporaries_of_killed_saves_go_at_the_next_save_and_live_ones_stay(tmp_path):
    path = tmp_path / "level.toml"
    path.write_text(LEVEL)
    # a save killed while its temporary was written (fsync made to hang)
    child = subprocess.Popen([sys.executable, "-c",
        "import os, time, sys\n"
        "from game.core import files\n"
        "os.fsync = lambda fd: (print('writing', flush=True), time.sleep(60))\n"
        f"files.atomic_write_text({str(path)!r}, 'half')\n"], cwd=ROOT,
        stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline() == "writing\n"
    child.send_signal(signal.SIGKILL)
    child.wait()
    child.stdout.close()
    stale = temporaries(tmp_path)
    assert len(stale) == 1 and f".{child.pid}." in stale[0]
    old_style = tmp_path / ".level.toml.k2x_9q.tmp"  # tempfile.mkstemp's name, an hour old
    old_style.write_text("half")
    os.utime(old_style, (time.time() - 3600,) * 2)
    running = tmp_path / f".level.toml.{os.getppid()}.abcd1234.tmp"  # a live process's
    running.write_text("busy")
    other = tmp_path / ".other.toml.1.abcd.tmp"  # another file's: not ours to remove
    other.write_text("x")
    assert path.read_text() == LEVEL  # the kill lost nothing
    EditorModel(path).save()
    assert temporaries(tmp_path) == sorted([running.name, other.name])
