#!/usr/bin/env bash
# Can ROLE be installed from wheels alone on a device's platform? Resolves the role's
# dependencies (pyproject.toml: the core plus the role's extra) against PyPI for a foreign
# Python and CPU without installing anything, and prints each distribution with its wheel.
#
#   deploy/check_wheels.sh ROLE [PYTHON_VERSION] [ARCH]     e.g. rsu 3.10 aarch64 (JetPack 6)
#
# Exit 0: every distribution has a wheel there. Otherwise pip's resolver error names the one
# that has none (a source build on a Jetson needs a compiler and often fails).
set -euo pipefail
role=${1:?usage: check_wheels.sh ROLE [PYTHON_VERSION] [ARCH]}
pyver=${2:-3.10}
arch=${3:-aarch64}
here=$(cd "$(dirname "$0")/.." && pwd)
py=${PYTHON:-python3}
mapfile -t reqs < <("$py" - "$here/pyproject.toml" "$role" <<'PY'
import re, sys, tomllib
project = tomllib.load(open(sys.argv[1], "rb"))["project"]
extras = project["optional-dependencies"]
if sys.argv[2] not in extras:
    sys.exit(f"check_wheels.sh: no role '{sys.argv[2]}' (extras: {', '.join(sorted(extras))})")
def expand(reqs, seen):
    for req in reqs:
        own = re.fullmatch(r"smdt\[(.+)\]", req)
        if own:
            for extra in own.group(1).split(","):
                if extra not in seen:
                    seen.add(extra)
                    yield from expand(extras[extra], seen)
        else:
            yield req
print("\n".join(dict.fromkeys(expand(project["dependencies"] + extras[sys.argv[2]], set()))))
PY
)
report=$(mktemp)
trap 'rm -rf "$report" "$report.d"' EXIT
"$py" -m pip install --dry-run --ignore-installed --quiet --only-binary=:all: \
    --platform "manylinux_2_28_$arch" --platform "manylinux2014_$arch" \
    --python-version "$pyver" --implementation cp --target "$report.d" \
    --report "$report" "${reqs[@]}"
"$py" - "$report" "$role" "$pyver" "$arch" <<'PY'
import json, sys
report, role, pyver, arch = sys.argv[1:]
rows = sorted((i["metadata"]["name"], i["metadata"]["version"],
               i["download_info"]["url"].rsplit("/", 1)[1]) for i in json.load(open(report))["install"])
print(f"{role} on Python {pyver} / {arch}: {len(rows)} distributions, all from wheels")
for name, version, wheel in rows:
    print(f"  {name:<22} {version:<14} {wheel}")
PY
