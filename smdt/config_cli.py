"""`smdt validate FILE`: print `ok`, or every problem of a deployment YAML with its path."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from smdt.config import load_deployment, missing_files
from smdt.errors import ConfigError


def main(argv: Sequence[str]) -> int:
    parser = argparse.ArgumentParser(prog="smdt validate", description=__doc__)
    parser.add_argument("file", help="deployment YAML, e.g. deploy/field.yaml")
    args = parser.parse_args(argv)
    try:
        deployment = load_deployment(args.file)
        problems = missing_files(deployment)
        if problems:
            raise ConfigError(args.file, problems)
    except ConfigError as err:
        for path, msg in err.problems:
            print(f"{err.file}: {path}: {msg}" if path else f"{err.file}: {msg}")
        return 1
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
