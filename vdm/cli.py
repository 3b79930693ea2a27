"""Command line: ``python -m vdm report`` (Table II) and ``python -m vdm serve`` (the app)."""

from __future__ import annotations

import argparse
import json
import sys

from . import presets
from .parameters import Vehicle
from .report import format_table_ii, table_ii


def _load_vehicle(args) -> Vehicle:
    if args.vehicle:
        with open(args.vehicle, encoding="utf-8") as handle:
            return Vehicle.from_json(handle.read())
    return presets.get(args.preset)


def _report(args) -> int:
    try:
        vehicle = _load_vehicle(args)
    except (OSError, ValueError, TypeError, RecursionError) as error:
        print(f"vdm report: cannot load vehicle: {error}", file=sys.stderr)
        return 2
    table = table_ii(vehicle)
    if args.json:
        print(json.dumps(table, indent=2))
    else:
        source = args.vehicle or f"preset {args.preset!r}"
        print(f"Table II for {source}\n")
        print(format_table_ii(table))
    return 0


def _serve(args) -> int:
    from .serve import serve  # needs the app extras; imported only here

    return serve(port=args.port, host=args.host, open_browser=args.open)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m vdm", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)
    report = commands.add_parser("report", help="print the paper's Table II for a vehicle")
    report.add_argument("--preset", default="paper", choices=sorted(presets.PRESETS), help="a built-in vehicle (default: paper)")
    report.add_argument("--vehicle", metavar="FILE.json", help="a saved design (overrides --preset)")
    report.add_argument("--json", action="store_true", help="print JSON instead of the table")
    report.set_defaults(run=_report)
    serve = commands.add_parser("serve", help="serve the dashboard with Voila")
    serve.add_argument("--port", type=int, default=8866, help="port (default 8866)")
    serve.add_argument("--host", default="localhost", help="address to bind (default localhost)")
    serve.add_argument("--open", action="store_true", help="open a browser")
    serve.set_defaults(run=_serve)
    return parser


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    return args.run(args)
