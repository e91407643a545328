"""Networks for the benchmarks, by name: a file, `field`, `city` (SUMO's DRT game: a real OSM
city), `rand:N` (netgenerate random network of N nodes, seeded) or `grid:K` (K x K grid; above
K = 100 without junction-internal lanes, which keeps a 50,000-node grid loadable).

Generated networks are cached under the system temp folder, keyed by their parameters.
"""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

from smdt.errors import SmdtError
from smdt.sumo_home import sumo_binary, sumo_tools_dir

ROOT = Path(__file__).resolve().parents[1]
CACHE = Path(tempfile.gettempdir()) / "smdt-bench-nets"


def _generate(name: str, args: list[str]) -> Path:
    CACHE.mkdir(parents=True, exist_ok=True)
    out = CACHE / f"{name}.net.xml"
    if not out.is_file():
        tmp = out.with_suffix(".tmp.xml")
        done = subprocess.run([sumo_binary("netgenerate"), *args, "--seed", "42",
                               "--no-turnarounds", "true", "--default.speed", "13.89",
                               "-o", str(tmp)], capture_output=True, text=True, check=False)
        if done.returncode != 0:
            raise SmdtError(f"netgenerate failed for {name}: {done.stderr.strip()[-500:]}")
        tmp.replace(out)
    return out


def resolve_net(spec: str) -> Path:
    """A network file for a benchmark spec (see the module docstring)."""
    if spec == "field":
        return ROOT / "deploy" / "field.net.xml"
    if spec == "city":
        return sumo_tools_dir() / "game" / "DRT" / "osm.net.xml"
    kind, _, size = spec.partition(":")
    if kind == "rand" and size.isdigit():
        n = int(size)
        # netgenerate adds about one node per iteration at these distances
        return _generate(f"rand{n}", ["--rand", "--rand.iterations", str(n),
                                      "--rand.connectivity", "0.95", "--rand.min-distance", "80",
                                      "--rand.max-distance", "200", "--rand.min-angle", "45"])
    if kind == "grid" and size.isdigit():
        k = int(size)
        # city-sized grids without junction-internal lanes: a tenth of the file, same routes
        flat = ["--no-internal-links", "true"] if k > 100 else []
        return _generate(f"grid{k}", ["--grid", "--grid.number", str(k), "--grid.length", "100",
                                      *flat])
    path = Path(spec)
    if not path.is_file():
        raise SmdtError(f"no network {spec!r}: give a file, field, city, rand:N or grid:K")
    return path
