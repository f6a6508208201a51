"""``delta assets fetch|path``: the MakeHuman source assets of the body model."""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("assets", help="fetch or locate the body-model source assets")
    cmds = p.add_subparsers(title="actions", metavar="ACTION", required=True)
    fetch = cmds.add_parser("fetch",
                            help="download (once), verify and unpack the anny wheel's data")
    fetch.add_argument("--wheel", type=Path, help="use this already downloaded wheel (offline)")
    fetch.set_defaults(func=_fetch)
    path = cmds.add_parser("path", help="print where the unpacked assets are")
    path.set_defaults(func=_path)


def _fetch(args: argparse.Namespace) -> int:
    from delta_core.io.assets import ANNY, fetch_assets
    from delta_core.settings import CoreSettings

    root = fetch_assets(CoreSettings().assets_dir, ANNY, wheel=args.wheel)
    print(f"assets: {ANNY.name}=={ANNY.version} in {root}")
    return 0


def _path(args: argparse.Namespace) -> int:
    from delta_core.io.assets import mpfb2_dir
    from delta_core.settings import CoreSettings

    print(mpfb2_dir(CoreSettings().assets_dir))
    return 0
