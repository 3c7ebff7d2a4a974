"""SIGTERM and SIGINT end play and edit cleanly: no dialog, window closed, state saved.

Each signal goes to a real process running the real command line (offscreen SDL and
EGL). The process differs from ``retro3d`` only by a line it prints once its loop has
drawn a frame, so the signal lands in the loop, not in the start-up.

"Within a second" is checked as work, not as wall time on this shared machine: the
process may use under a second of CPU between the signal and its end (what a second
of wall time is on an idle core), and it must end at all within a cap that only a
process waiting for something (a "Quit?" dialog nobody answers) reaches.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SPACE1 = ROOT / "levels" / "space" / "level1.toml"
CPU_BUDGET = 1.0  # s of CPU from the signal to the process's end (issue 20: within 1 s)
HANG = 20.0  # s of wall time after which the process is taken to wait for something

# The command line, plus one line on stdout when the window's loop is running.
HARNESS = """
import sys
from {module} import {cls} as Loop
first = Loop.{method}
def announce(self, *args, **kwargs):
    out = first(self, *args, **kwargs)
    if not getattr(self, "announced", False):
        self.announced = True
        print("looping", flush=True)
    return out
Loop.{method} = announce
from game.cli import console
console()
"""
PLAY = {"module": "game.ui.player", "cls": "Player", "method": "draw"}
EDIT = {"module": "game.editor.app", "cls": "EditorApp", "method": "draw"}


def env_for(tmp_path: Path) -> dict:
    return {**os.environ, "SDL_VIDEODRIVER": "offscreen", "PYOPENGL_PLATFORM": "egl",
            "SDL_AUDIODRIVER": "dummy", "RETRO3D_CONFIG_DIR": str(tmp_path / "config"),
            "RETRO3D_DATA_DIR": str(tmp_path / "data")}


def cpu_seconds(pid: int) -> float:
    """User plus system CPU time a running process (all its threads) has used."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def signalled(python: str, loop: dict, args: list[str], sig: int, cwd: Path,
              env: dict) -> tuple[int, float, float, str, str]:
    """Start ``python -c HARNESS args...``, wait for its loop, send ``sig``: (exit code,
    CPU seconds and wall seconds from the signal to the end, stdout after the loop's
    line, stderr)."""
    proc = subprocess.Popen([python, "-c", HARNESS.format(**loop), *args], cwd=cwd, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = proc.stdout.readline()
        assert line == "looping\n", (line, proc.stderr.read() if proc.poll() is not None else "")
        time.sleep(0.3)  # a few frames into the loop
        before = cpu_seconds(proc.pid)
        sent = time.perf_counter()
        proc.send_signal(sig)
        while True:  # wait4: the exit status and the CPU the process used in all
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if time.perf_counter() - sent > HANG:
                pytest.fail(f"{signal.Signals(sig).name} did not end the process in {HANG} s")
            time.sleep(0.01)
        wall = time.perf_counter() - sent
        proc.returncode = os.waitstatus_to_exitcode(status)
        cpu = usage.ru_utime + usage.ru_stime - before
        return proc.returncode, cpu, wall, proc.stdout.read(), proc.stderr.read()
    finally:
        if proc.returncode is None:
            proc.kill()
            proc.wait()


@pytest.mark.parametrize("sig, code", [(signal.SIGTERM, 0), (signal.SIGINT, 130)])
def test_a_signal_ends_play_within_a_second_and_the_recording_is_saved(tmp_path, sig, code):
    rec = tmp_path / "rec.jsonl"
    got, cpu, wall, out, err = signalled(sys.executable, PLAY, ["play", str(SPACE1), "--record",
                                         str(rec)], sig, tmp_path, env_for(tmp_path))
    assert (got, err) == (code, "")  # no traceback, no KeyboardInterrupt, no dialog
    assert cpu < CPU_BUDGET, f"{cpu:.2f} s of CPU ({wall:.2f} s of wall time)"
    assert rec.read_text().startswith('{"format": "retro3d-inputs"')  # closed as on quit


@pytest.mark.parametrize("sig, code", [(signal.SIGTERM, 0), (signal.SIGINT, 130)])
def test_a_signal_ends_the_editor_within_a_second(tmp_path, sig, code):
    got, cpu, wall, out, err = signalled(sys.executable, EDIT, ["edit", str(SPACE1)], sig,
                                         tmp_path, env_for(tmp_path))
    assert (got, err) == (code, "")
    assert cpu < CPU_BUDGET, f"{cpu:.2f} s of CPU ({wall:.2f} s of wall time)"


def test_sigterm_saves_options_changed_in_the_menu_and_quits_without_asking(tmp_path):
    from game.ui.settings import Store
    from tests.render_util import open_player

    p = open_player(SPACE1, tmp_path)
    p.set_option("show_fps", not p.store.settings.show_fps)  # as the options menu does
    wanted = p.store.settings.show_fps
    drawn = p.draw

    def draw_then_signal():
        drawn()
        if p.frames == 3:
            os.kill(os.getpid(), signal.SIGTERM)  # a real signal to this very process

    p.draw = draw_then_signal
    assert p.run(max_frames=100) == 0
    assert p.frames == 4 and p.running  # ended by the signal: nothing asked to quit
    assert Store.load(p.store.path).settings.show_fps == wanted
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL  # the handler is given back


def test_the_editor_forwards_a_signal_to_the_play_test_it_waits_for():
    from game.editor.tools import run_game
    from game.ui.signals import StopSignals

    child = [sys.executable, "-c", "import time; time.sleep(60)"]
    with StopSignals() as stop:
        started = time.perf_counter()
        import threading

        threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGTERM)).start()
        code = run_game(child, stop)
    assert code == -signal.SIGTERM and stop.signum == signal.SIGTERM
    assert time.perf_counter() - started < 30  # not the child's 60 s


def test_sigterm_ends_the_editor_and_says_its_unsaved_changes_were_not_saved(
        tmp_path, capsys, monkeypatch):
    from game.editor import app
    from game.editor.model import EditorModel

    level = tmp_path / "l.toml"
    level.write_text(SPACE1.read_text())
    model = EditorModel(level)
    model.move_to(0, 12.0, 3.0)
    drawn = app.EditorApp.draw

    def draw_then_signal(self):
        drawn(self)
        os.kill(os.getpid(), signal.SIGTERM)  # a real signal to this very process

    monkeypatch.setattr(app.EditorApp, "draw", draw_then_signal)
    assert app.main(model) == 0
    assert capsys.readouterr().err == (f"note: {level}: unsaved changes not saved (SIGTERM "
                                       "ended the editor)\n")
    assert level.read_text() == SPACE1.read_text() and model.dirty  # the file as it was
