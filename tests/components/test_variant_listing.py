"""The variant folders' listing is kept between runs and made again when a folder changes: a variant
file added to a folder (its modification time moves) is found, one added less than RACY_NS after the
folder last changed is found too."""
from __future__ import annotations

import os
import shutil
import time

import pytest

from gear_plugin.components import base

SOURCE = base.resources.files("gear_plugin.components") / "data" / "tyre" / "brush_dry.toml"


@pytest.fixture
def root(tmp_path, monkeypatch):
    base._load_models()
    (tmp_path / "tyre").mkdir()
    shutil.copy(SOURCE, tmp_path / "tyre" / "tyre_a.toml")
    monkeypatch.setattr(base, "_DATA_ROOTS", [("test", tmp_path)])
    monkeypatch.setattr(base, "_LISTED", {})
    return tmp_path / "tyre"


def _age(folder, seconds: float) -> None:
    old = time.time() - seconds
    os.utime(folder, (old, old))


def test_a_file_added_to_a_folder_is_listed(root):
    _age(root, 60.0)
    assert base.available_variants("tyre") == ["tyre_a"]
    assert "tyre" in base._LISTED   # kept: the folder is older than RACY_NS
    shutil.copy(SOURCE, root / "tyre_b.toml")   # the folder's time is now
    assert base.available_variants("tyre") == ["tyre_a", "tyre_b"]


def test_a_recently_changed_folder_is_listed_again(root):
    """Listed within RACY_NS of its change, the folder is not kept: a file added in the same clock tick
    (its time unchanged) is still found."""
    assert base.available_variants("tyre") == ["tyre_a"]
    assert "tyre" not in base._LISTED
    stamp = os.stat(root).st_mtime_ns
    shutil.copy(SOURCE, root / "tyre_b.toml")
    os.utime(root, ns=(stamp, stamp))   # as if in the same tick
    assert base.available_variants("tyre") == ["tyre_a", "tyre_b"]
