"""pyproject.toml installs every package folder, and tests/ mirrors the source tree."""

from __future__ import annotations

import tomllib
from pathlib import Path

SOURCE_FOLDERS = ("smdt", "cloud", "agents", "drivers", "fakes", "sim", "demo", "bench")
# tests/X mirrors X/ for these top-level folders that are not packages
OTHER_MIRRORED = ("deploy",)


def _setuptools(root: Path) -> dict:
    return tomllib.loads((root / "pyproject.toml").read_text())["tool"]["setuptools"]


def _dotted(folder: Path, root: Path, package_dir: dict[str, str]) -> str:
    """The package name `package-dir` gives FOLDER: the longest mapped folder that holds it."""
    rel = folder.relative_to(root).as_posix()
    best = max((d for d in package_dir.values() if rel == d or rel.startswith(f"{d}/")),
               key=len, default=None)
    assert best is not None, f"{rel}/ is not under any package-dir folder"
    name = next(n for n, d in package_dir.items() if d == best)
    rest = rel[len(best):].strip("/")
    return f"{name}.{rest.replace('/', '.')}" if rest else name


def test_every_folder_with_an_init_is_an_installed_package(repo_root: Path) -> None:
    cfg = _setuptools(repo_root)
    package_dir: dict[str, str] = cfg["package-dir"]
    found = {
        _dotted(init.parent, repo_root, package_dir)
        for top in SOURCE_FOLDERS
        for init in (repo_root / top).rglob("__init__.py")
        if "__pycache__" not in init.parts
    }
    listed = set(cfg["packages"])
    assert found - listed == set(), "folders with __init__.py missing from packages"
    assert listed - found == set(), "packages listed in pyproject.toml without a folder"


def test_package_dir_maps_each_source_folder(repo_root: Path) -> None:
    package_dir = _setuptools(repo_root)["package-dir"]
    assert sorted(package_dir.values()) == sorted(SOURCE_FOLDERS)
    for name, folder in package_dir.items():
        assert (repo_root / folder / "__init__.py").is_file(), f"{name} -> {folder}/"


def test_test_folders_mirror_source_folders(repo_root: Path) -> None:
    tests = repo_root / "tests"
    unmatched = [
        d.relative_to(tests).as_posix()
        for d in sorted(tests.rglob("*"))
        if d.is_dir() and d.name != "__pycache__" and "__pycache__" not in d.parts
        and not (repo_root / d.relative_to(tests)).is_dir()
    ]
    assert unmatched == [], "test folders without a source folder of the same path"
    tops = {d.name for d in tests.iterdir() if d.is_dir() and d.name != "__pycache__"}
    assert tops <= set(SOURCE_FOLDERS) | set(OTHER_MIRRORED)
