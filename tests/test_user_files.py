"""The options and best-scores files play reads: a bad one is one warning line, never a
traceback or a hang (issue 12's rule for every input file; these came after it)."""

import os

import pytest

from game.core.files import read_bounded
from game.ui import progress, settings

BAD_TOML = ["a = " + "[" * 5000 + "]" * 5000, "a = " + "9" * 5000,
            "[keys]\n" + ".".join(["k"] * 5000) + " = 1\n", "x" * 300_000]
BAD_JSON = ['{"levels": ' + "[" * 100_000 + "]" * 100_000 + "}",
            '{"levels": {"a": {"best_score": ' + "9" * 5000 + "}}}", "\xff\xfe"]


@pytest.mark.parametrize("text", BAD_TOML)
def test_a_bad_options_file_is_one_warning_and_the_defaults(tmp_path, text):
    path = tmp_path / "settings.toml"
    path.write_text(text, encoding="latin-1")
    said = []
    store = settings.Store.load(path, warn=said.append)
    assert store.settings == settings.Settings() and store.problem
    assert len(said) == 1 and "\n" not in said[0] and said[0].startswith("warning: ")


@pytest.mark.parametrize("text", BAD_JSON)
def test_a_bad_best_scores_file_is_one_warning_and_a_fresh_start(tmp_path, text):
    path = tmp_path / "progress.json"
    path.write_text(text, encoding="latin-1")
    said = []
    assert progress.Progress.load(path, warn=said.append).levels == {}
    assert len(said) == 1 and said[0].startswith("warning: ")


def test_a_pipe_or_a_device_is_never_read(tmp_path):
    fifo = tmp_path / "settings.toml"
    os.mkfifo(fifo)  # opening it would wait for a writer forever
    said = []
    settings.Store.load(fifo, warn=said.append)
    assert "not a regular file" in said[0]
    with pytest.raises(ValueError, match="not a regular file"):
        read_bounded("/dev/zero", 10)
    (tmp_path / "big").write_bytes(b"x" * 11)
    with pytest.raises(ValueError, match="over 10 bytes"):
        read_bounded(tmp_path / "big", 10)
