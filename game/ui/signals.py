"""SIGTERM and SIGINT for a window's loop: stop it cleanly, never kill it or ask first.

A logout, ``kill PID`` or Ctrl+C in the terminal must end ``play`` and ``edit`` within
a frame or two, with the settings saved, the recording written and the window closed,
and no "Quit?" dialog waiting for an answer nobody will give. Left alone, SDL turns
SIGTERM into a window-close event (the dialog) and Python turns SIGINT into a
KeyboardInterrupt raised wherever the loop happens to be. While a :class:`StopSignals`
is entered, both only record that they came; the loop checks :attr:`StopSignals.signum`
each frame and ends itself. Entered before the window opens, its handlers are the ones
SDL finds, and SDL keeps a handler it did not install.

The exit code is 0 for SIGTERM (asked to stop, stopped as asked) and 130 for SIGINT
(128 + 2, what shells report for a program ended by Ctrl+C).
"""

from __future__ import annotations

import signal
import threading

EXIT_CODES = {signal.SIGTERM: 0, signal.SIGINT: 130}


class StopSignals:
    """While entered, SIGTERM and SIGINT set :attr:`signum` and reach the registered
    child processes (:meth:`forward`), and nothing else happens until the loop looks."""

    def __init__(self):
        self.signum: int | None = None
        self.children: list = []  # subprocess.Popen objects a loop waits for
        self._old: dict = {}
        self._depth = 0

    def __enter__(self) -> StopSignals:
        self._depth += 1
        if self._depth == 1 and threading.current_thread() is threading.main_thread():
            for sig in EXIT_CODES:  # Python delivers signals to the main thread only
                self._old[sig] = signal.signal(sig, self._handle)
        return self

    def __exit__(self, *exc) -> None:
        self._depth -= 1
        if self._depth == 0:
            for sig, old in self._old.items():  # None: a handler SDL set in C; back to default
                signal.signal(sig, old if old is not None else signal.SIG_DFL)
            self._old = {}

    def _handle(self, signum, frame) -> None:
        self.signum = signum
        for child in self.children:
            if child.poll() is None:
                child.send_signal(signum)

    def forward(self, child) -> None:
        """Pass the signals on to ``child`` (a Popen) too, so waiting for it ends as well."""
        self.children = [c for c in self.children if c.poll() is None] + [child]

    def name(self) -> str:
        """``"SIGTERM"`` or ``"SIGINT"``, for messages ("" before any came)."""
        return signal.Signals(self.signum).name if self.signum is not None else ""

    def exit_code(self, otherwise: int = 0) -> int:
        """What the process exits with: by the signal that stopped it, else ``otherwise``."""
        return EXIT_CODES.get(self.signum, otherwise) if self.signum is not None else otherwise
