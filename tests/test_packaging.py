"""pyproject.toml installs every package folder, and tests/ mirrors the source tree."""

from __future__ import annotations

import ast
import importlib.metadata
import re
import subprocess
import sys
from pathlib import Path

import pytest
import tomllib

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


# --- what each role installs: the imports its daemon makes, read from the source ---

ROLE_COMMANDS = {  # role -> the modules `smdt` runs on that device (smdt.cli.COMMANDS)
    "rsu": ("smdt.agents.rsu.daemon", "smdt.drivers.robosense.cli", "smdt.validate"),
    "cav": ("smdt.agents.cav.daemon", "smdt.validate"),
    "cloud": ("smdt.cloud.daemon", "smdt.cloud.routing.cli", "smdt.validate"),
}
NOT_ON_A_DEVICE = ("smdt.fakes", "smdt.sim", "smdt.demo", "smdt.bench")


def _module_file(module: str, root: Path, package_dir: dict[str, str]) -> Path | None:
    base = max((n for n in package_dir if module == n or module.startswith(f"{n}.")),
               key=len, default=None)
    if base is None:
        return None
    path = root / package_dir[base] / Path(*module[len(base):].strip(".").split(".")) \
        if module != base else root / package_dir[base]
    if (path / "__init__.py").is_file():
        return path / "__init__.py"
    return path.with_suffix(".py") if path.with_suffix(".py").is_file() else None


def _imports_of(source: Path, module: str) -> set[str]:
    """Every module named by an import anywhere in SOURCE (lazy ones in functions too)."""
    package = module if source.name == "__init__.py" else module.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(source.read_text())):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")[: len(package.split(".")) - node.level + 1]
                name = ".".join([*parts, node.module] if node.module else parts)
            else:
                name = node.module or ""
            found.add(name)
            found.update(f"{name}.{a.name}" for a in node.names)
    return found


def _closure(starts: tuple[str, ...], root: Path) -> tuple[set[str], set[str]]:
    """(the smdt modules STARTS load, the top-level third-party modules they import)."""
    package_dir = _setuptools(root)["package-dir"]
    seen: set[str] = set()
    third: set[str] = set()
    todo = list(starts)
    while todo:
        module = todo.pop()
        source = _module_file(module, root, package_dir)
        if module in seen or source is None:
            continue
        seen.add(module)
        parts = module.split(".")
        todo += [".".join(parts[:i]) for i in range(1, len(parts))]  # parents' __init__
        for name in _imports_of(source, module):
            if name.split(".")[0] == "smdt":
                todo.append(name if _module_file(name, root, package_dir)
                            else name.rpartition(".")[0])
            elif name.split(".")[0] not in sys.stdlib_module_names:
                third.add(name.split(".")[0])
    return seen, third


def _distributions(requirements: list[str]) -> set[str]:
    out = set()
    for req in requirements:
        name = re.split(r"[<>=!~\[; ]", req, maxsplit=1)[0]
        if name != "smdt":
            out.add(name.lower().replace("_", "-"))
    return out


@pytest.mark.parametrize("role", sorted(ROLE_COMMANDS))
def test_a_device_installs_only_its_role(repo_root: Path, role: str) -> None:
    """The role's extra holds every distribution its commands import, and they import no
    stand-in, simulation or demo code."""
    project = tomllib.loads((repo_root / "pyproject.toml").read_text())["project"]
    installed = _distributions(project["dependencies"] + project["optional-dependencies"][role])
    modules, third = _closure(ROLE_COMMANDS[role], repo_root)
    assert not [m for m in modules if m.startswith(NOT_ON_A_DEVICE)]
    providers = importlib.metadata.packages_distributions()
    needed = {providers[name][0].lower().replace("_", "-") for name in third}
    assert needed - installed == set(), f"the {role} extra lacks what its daemon imports"
    heavy = {"eclipse-sumo", "libsumo", "matplotlib"} | ({"fastapi", "uvicorn"}
                                                          if role != "cloud" else set())
    assert installed & heavy == set(), f"the {role} extra installs what it never runs"


def test_the_shipped_code_runs_on_python_3_10(repo_root: Path) -> None:
    """Jetsons on JetPack 6 and Humble PCs have Python 3.10; no 3.10 interpreter can be
    installed here, so the floor is checked from the syntax and the APIs used (vermin)."""
    vermin = Path(sys.executable).with_name("vermin")
    done = subprocess.run(
        [str(vermin), "-t=3.10-", "--violations", "--no-tips", "--eval-annotations",
         "--backport", "typing_extensions", *SOURCE_FOLDERS],
        cwd=repo_root, capture_output=True, text=True, timeout=240, check=False)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "Minimum required versions: 3.10" in done.stdout, done.stdout
    requires = tomllib.loads((repo_root / "pyproject.toml").read_text())["project"]
    assert requires["requires-python"] == ">=3.10"
