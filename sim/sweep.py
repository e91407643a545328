"""`smdt sim sweep`: the two sweeps of the paper's Fig. 10 over several seeds, one process per
run (libsumo), resumable, then the tables and plots.

Runs go to local worker processes (`--jobs N`, the default) or to a Dask distributed cluster
(`--scheduler ADDRESS`, dask.distributed's Client): there each run is a task that starts a fresh
Python for its one SUMO run (a Dask worker is a daemonic process, which multiprocessing may not
fork from, and libsumo needs a process per run); the output folder must be one every worker
sees (a shared file system), as resuming reads the runs' results.json from it.

(a, c) CAV users at `sweep.events_at` events; (b, d) events at `sweep.users_at` users; every
point in every mode of `sweep.modes`, and the `full` sensing ablation at the points of
`sweep.full_sensing`. A run whose results.json exists with the same config is skipped.
"""

from __future__ import annotations

import hashlib
import json
import multiprocessing
import subprocess
import sys
import tempfile
import time
import traceback
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, TextIO

from smdt.sim.config import Mode, Sensing, SimConfig
from smdt.sim.run import RunSpec, run_to


@dataclass(frozen=True, order=True)
class Point:
    """One run of a sweep."""

    mode: Mode
    sensing: Sensing
    users: int
    events: int
    seed: int

    @property
    def key(self) -> str:
        sensing = "" if self.mode != "dt" else "-" + self.sensing.replace("+", "")
        return f"{self.mode}{sensing}-u{self.users:03d}-e{self.events:02d}-s{self.seed:03d}"

    def config(self, base: SimConfig) -> SimConfig:
        return base.with_run(cav_users=self.users, events=self.events, seed=self.seed,
                             sensing=self.sensing)


def points(cfg: SimConfig, seeds: int) -> list[Point]:
    """Every run of both sweeps (each distinct run once)."""
    sw = cfg.sweep
    grid = {(u, sw.events_at) for u in sw.cav_users} | {(sw.users_at, e) for e in sw.events}
    full = ({(u, sw.events_at) for u in sw.full_sensing.cav_users}
            | {(sw.users_at, e) for e in sw.full_sensing.events})
    out = set()
    for k in range(seeds):
        seed = cfg.seed + k
        for mode in sw.modes:
            out |= {Point(mode, "rsu+cav", u, e, seed) for u, e in grid}
        if "dt" in sw.modes:
            out |= {Point("dt", "full", u, e, seed) for u, e in full}
    return sorted(out, key=lambda p: (p.seed, p.mode != "dt", p.key))


def config_hash(cfg: SimConfig) -> str:
    """What makes a run: its config without the sweep's grid and the setup's name (adding
    points or seeds to a sweep keeps the runs already done)."""
    text = json.dumps(cfg.model_dump(mode="json", exclude={"sweep", "name"}), sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def finished(run_dir: Path, digest: str) -> bool:
    try:
        body = json.loads((run_dir / "results.json").read_text())
    except (OSError, ValueError):
        return False
    return isinstance(body, dict) and body.get("config_hash") == digest


def run_point(point: Point, base: SimConfig, out: Path) -> dict[str, Any]:
    """One sweep run in this (fresh) process; its results.json records its config and hash."""
    cfg = point.config(base)
    results = run_to(RunSpec(cfg, mode=point.mode), out,
                     extra={"run_key": point.key, "config_hash": config_hash(cfg)})
    return {"key": point.key, "wall_s": results["wall_s"], "sim_s": results["sim_s"]}


def run_point_in_child(point: Point, base: SimConfig, out: Path) -> dict[str, Any]:
    """`run_point` in a fresh Python process (how a Dask task runs one SUMO run)."""
    with tempfile.NamedTemporaryFile("w", suffix=".json", prefix="smdt-point-",
                                     delete=False) as f:
        json.dump({"point": asdict(point), "base": base.model_dump(mode="json"),
                   "out": str(out)}, f)
    try:
        done = subprocess.run([sys.executable, "-m", "smdt.sim.sweep", f.name],
                              capture_output=True, text=True, check=False)
    finally:
        Path(f.name).unlink(missing_ok=True)
    if done.returncode != 0:
        raise RuntimeError(f"{point.key} exited {done.returncode}: {done.stderr[-2000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


class Progress:
    """A one-line progress bar on a text stream (stderr)."""

    def __init__(self, total: int, stream: TextIO = sys.stderr, width: int = 30) -> None:
        self.total, self.stream, self.width = total, stream, width
        self.done, self.t0 = 0, time.monotonic()

    def advance(self, note: str = "") -> None:
        self.done += 1
        elapsed = time.monotonic() - self.t0
        eta = elapsed / self.done * (self.total - self.done) if self.done else 0.0
        fill = int(self.width * self.done / max(self.total, 1))
        bar = "#" * fill + "-" * (self.width - fill)
        self.stream.write(f"\r[{bar}] {self.done}/{self.total} runs  {elapsed:5.0f}s elapsed"
                          f"  eta {eta:5.0f}s  {note:<28}")
        if self.done >= self.total:
            self.stream.write("\n")
        self.stream.flush()


def sweep(base: SimConfig, out: Path, *, seeds: int | None = None, jobs: int = 1,
          scheduler: str | None = None,
          stream: TextIO = sys.stderr) -> tuple[list[Point], list[str]]:
    """Run every missing point with `jobs` worker processes (one libsumo run per process), or
    on the Dask cluster at `scheduler`; returns (the points run now, failures as "key: error")."""
    runs = out / "runs"
    todo_all = points(base, seeds or base.sweep.seeds)
    todo = [p for p in todo_all
            if not finished(runs / p.key, config_hash(p.config(base)))]
    out.mkdir(parents=True, exist_ok=True)
    (out / "sweep.json").write_text(json.dumps(
        {"config": base.model_dump(mode="json"), "seeds": seeds or base.sweep.seeds,
         "runs": [p.key for p in todo_all]}, indent=1) + "\n")
    stream.write(f"{len(todo_all)} runs, {len(todo_all) - len(todo)} already done\n")
    progress = Progress(len(todo), stream)
    failures: list[str] = []

    def record(point: Point, err: BaseException | None) -> None:
        if err is not None:
            trace = "".join(traceback.format_exception(err))
            failures.append(f"{point.key}: {type(err).__name__}: {err}\n{trace}")
        progress.advance(point.key)

    if scheduler is not None:
        _on_cluster(scheduler, todo, base, runs, record)
    else:
        _on_processes(jobs, todo, base, runs, record)
    for line in failures:
        stream.write(f"failed: {line}\n")
    return todo, failures


def _on_processes(jobs: int, todo: list[Point], base: SimConfig, runs: Path,
                  record: Callable[[Point, BaseException | None], None]) -> None:
    ctx = multiprocessing.get_context("spawn")
    # a fresh process per point keeps libsumo's process-global state apart; Python 3.10 has
    # no max_tasks_per_child, so there a worker runs several points one after another
    fresh = {"max_tasks_per_child": 1} if sys.version_info >= (3, 11) else {}
    with ProcessPoolExecutor(max_workers=max(1, jobs), mp_context=ctx, **fresh) as pool:
        futures: dict[Future[dict[str, Any]], Point] = {
            pool.submit(run_point, p, base, runs / p.key): p for p in todo}
        pending = set(futures)
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                record(futures[fut], fut.exception())


def _on_cluster(address: str, todo: list[Point], base: SimConfig, runs: Path,
                record: Callable[[Point, BaseException | None], None]) -> None:
    from distributed import Client, as_completed  # noqa: PLC0415  (only with --scheduler)

    with Client(address, timeout="30s") as client:
        futures = {client.submit(run_point_in_child, p, base, runs / p.key, key=f"smdt-{p.key}",
                                 pure=False): p for p in todo}
        for fut in as_completed(list(futures)):
            record(futures[fut], fut.exception())


def _main(argv: list[str]) -> int:
    """`python -m smdt.sim.sweep SPEC.json`: one point, in this process (run_point_in_child)."""
    spec = json.loads(Path(argv[0]).read_text())
    point = Point(**spec["point"])
    result = run_point(point, SimConfig.model_validate(spec["base"]), Path(spec["out"]))
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(_main(sys.argv[1:]))
