"""Where shipped data is found: the checkout's top-level folders, or the wheel's copy."""

from pathlib import Path

import pytest

from parsec_tui import resources

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def fresh_root():
    resources.data_root.cache_clear()
    yield
    resources.data_root.cache_clear()


def test_a_checkout_reads_its_top_level_folders(fresh_root):
    assert resources.scenarios_dir() == ROOT / "scenarios"
    assert resources.models_dir() == ROOT / "models"
    assert (resources.models_dir() / "package.xml").is_file()


def test_an_installed_wheel_reads_the_copy_inside_the_package(fresh_root, tmp_path, monkeypatch):
    (tmp_path / "_data" / "scenarios").mkdir(parents=True)
    monkeypatch.setattr(resources, "files", lambda package: tmp_path)
    assert resources.scenarios_dir() == tmp_path / "_data" / "scenarios"
    assert resources.models_dir() == tmp_path / "_data" / "models"


def test_no_shipped_code_builds_a_path_from_its_own_location():
    # every path to shipped data goes through resources, so an installed wheel finds it
    offenders = [str(p.relative_to(ROOT)) for p in (ROOT / "parsec_tui").rglob("*.py")
                 if p.name != "resources.py" and ("parents[" in p.read_text() or "parent.parent" in p.read_text())]
    assert offenders == []
