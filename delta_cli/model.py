"""``delta model build|info|show``: the Delta body-model files."""

from __future__ import annotations

import argparse
from pathlib import Path

from delta_cli.common import add_json_flag, load_settings, print_json


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("model", help="build, describe or render the body-model files")
    cmds = p.add_subparsers(title="actions", metavar="ACTION", required=True)
    build = cmds.add_parser("build", help="build the model file of each sex from the assets")
    build.add_argument("--sex", choices=("female", "male"), action="append",
                       help="only this sex (repeatable; default both)")
    build.add_argument("--seed", type=int, default=0, help="sampling seed (default 0)")
    build.add_argument("--samples", type=int, default=2000, help="PCA bodies per sex")
    build.add_argument("--force", action="store_true", help="rebuild existing files")
    build.set_defaults(func=_build)
    info = cmds.add_parser("info", help="print the figures of the built model files")
    add_json_flag(info, "a list of {sex, path, size_bytes, source, meta} (the file headers)")
    info.set_defaults(func=_info)
    show = cmds.add_parser("show", help="render mean shapes and +-2 sigma along the first "
                                        "components to a PNG")
    show.add_argument("--out", type=Path, default=Path("delta-model.png"), help="PNG path")
    show.add_argument("--components", type=int, default=3, help="components per sex")
    show.set_defaults(func=_show)


def _build(args: argparse.Namespace) -> int:
    import time

    from delta_core.io.model_file import SEXES, build_model_files
    from delta_core.model.build import BuildConfig
    from delta_core.settings import CoreSettings

    settings = load_settings(CoreSettings)
    t0 = time.monotonic()
    config = BuildConfig(n_train=args.samples, seed=args.seed)
    built = build_model_files(settings.assets_dir, settings.models_dir,
                              tuple(args.sex or SEXES), config, force=args.force)
    for path in built:
        print(f"model: wrote {path}")
    if not built:
        print(f"model: files present in {settings.models_dir} (--force rebuilds)")
    print(f"model: {time.monotonic() - t0:.1f} s")
    return 0


def _info(args: argparse.Namespace) -> int:
    from delta_core.errors import AssetError
    from delta_core.io.model_file import SEXES, model_path, read_header
    from delta_core.settings import CoreSettings

    models_dir = load_settings(CoreSettings).models_dir
    files = []
    for sex in SEXES:
        path = model_path(models_dir, sex)
        if path.is_file():
            h = read_header(path)
            files.append({"sex": sex, "path": str(path), "size_bytes": path.stat().st_size,
                          "source": h["source"], "meta": h["meta"]})
    if not files:
        raise AssetError(f"no model files in {models_dir}: run `delta setup`")
    if args.json:
        print_json(files)
        return 0
    for f in files:
        src, m = f["source"], f["meta"]
        print(f"{f['path']}  ({f['size_bytes'] / 1e6:.1f} MB)")
        print(f"  source {src['wheel']}=={src['version']} "
              f"sha256 {src['sha256'][:12]}..., seed {m['seed']}")
        print(f"  fine {m['vertices_fine']} vertices / {m['faces_fine']} faces, coarse "
              f"{m['vertices_coarse']} / {m['faces_coarse']}, {m['joints']} joints, "
              f"mean height {m['height_m']:.3f} m")
        print(f"  {m['n_train']} PCA bodies, {m['n_test']} held out, {m['n_targets']} targets; "
              f"20 body comps explain {sum(m['body_explained']):.4f}, 20 head comps "
              f"{sum(m['head_explained']):.4f}")
        print(f"  held-out error {m['heldout_mean_error_mm']:.2f} mm; head region "
              f"{m['heldout_head_error_body_only_mm']:.2f} mm -> "
              f"{m['heldout_head_error_with_head_mm']:.2f} mm with head comps")
        print(f"  joint regressor {m['heldout_joint_regressor_error_mm']:.2f} mm vs rig; coarse "
              f"joints {m['heldout_coarse_joint_error_mm']:.2f} mm vs fine")
    return 0


def _show(args: argparse.Namespace) -> int:
    import jax.numpy as jnp
    import numpy as np
    import OpenImageIO as oiio

    from delta_core.io.model_file import SEXES, load_model
    from delta_core.model import rest_vertices, vertex_normals
    from delta_core.model.preview import render_front, surface_points, tile

    rows = []
    for sex in SEXES:
        body = load_model(sex).fine
        shapes = [jnp.zeros(1)]
        for k in range(args.components):
            for s in (-2.0, 2.0):
                shapes.append(jnp.zeros(k + 1).at[k].set(s))
        verts = [np.asarray(rest_vertices(body, b)) for b in shapes]
        lo, hi = np.min([v.min(0) for v in verts], 0), np.max([v.max(0) for v in verts], 0)
        faces = np.asarray(body.faces)
        extent = (lo[0] - 0.02, hi[0] + 0.02, lo[1] - 0.02, hi[1] + 0.02)
        rows.append([render_front(*surface_points(
            v, np.asarray(vertex_normals(jnp.asarray(v), body.faces)), faces), 360, extent)
            for v in verts])
    image = (tile(rows) * 255).astype(np.uint8)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    out = oiio.ImageBuf(oiio.ImageSpec(image.shape[1], image.shape[0], 1, oiio.UINT8))
    out.set_pixels(oiio.ROI(0, image.shape[1], 0, image.shape[0]), image[..., None])
    if not out.write(str(args.out)):
        from delta_core.errors import DeltaError

        raise DeltaError(f"cannot write {args.out}: {out.geterror()}")
    print(f"model: wrote {args.out} (per sex: mean, then -2/+2 sigma on components "
          f"1..{args.components})")
    return 0
