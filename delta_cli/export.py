"""``delta export RESULT --out FILE``: an avatar file from a reconstruction's results, with the
download options (format, level of detail, texture size and format, pose, animation on the
floor or in place, retarget names, quantized or Draco-compressed attributes, the ``web``
preset).

RESULT is the folder ``delta reconstruct --out`` wrote (its ``work`` folder holds the stages'
results) or that work folder itself.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("export", help="write the avatar of a reconstruction as GLB, OBJ or PLY "
                                      "with the download options")
    p.add_argument("result", type=Path, help="folder of `delta reconstruct --out` (or its "
                                             "work folder)")
    p.add_argument("--out", type=Path, required=True, help="file to write")
    p.add_argument("--format", choices=("glb", "obj", "ply"), default=None,
                   help="file format (default: from the --out suffix, else glb)")
    p.add_argument("--lod", type=int, default=1, help="1 = fine mesh, 2 = coarse (default 1)")
    p.add_argument("--texture-size", type=int, metavar="PX",
                   help="512, 1024 or 2048 (default: as fitted)")
    p.add_argument("--pose", default="a-pose",
                   help="a-pose, t-pose or a frame index baked in (default a-pose)")
    p.add_argument("--animation", action="store_true",
                   help="GLB: add the recorded motion, feet on the floor at the origin facing +Z")
    p.add_argument("--in-place", action="store_true",
                   help="with --animation: no horizontal root motion")
    p.add_argument("--rig", choices=("mixamo", "unity", "unreal", "vrm"),
                   help="GLB: name the joints after a retarget preset")
    p.add_argument("--compression", choices=("none", "quantize", "draco"),
                   help="GLB vertex attributes: none (float), quantize (KHR_mesh_quantization) "
                   "or draco (KHR_draco_mesh_compression, needs DracoPy)")
    p.add_argument("--texture-format", choices=("png", "jpeg", "webp"),
                   help="GLB textures (default png; webp uses EXT_texture_webp)")
    p.add_argument("--preset", choices=("web",),
                   help="web: quantize + webp + 1024 px textures (explicit options win)")
    p.add_argument("--anonymise-face", action="store_true",
                   help="blur the face in the texture and use the mean face shape")
    p.add_argument("--subdivisions", type=int, default=0,
                   help="1 or 2: bake stage 3's displacement into a subdivided mesh")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from delta_core.errors import DeltaError
    from delta_core.pipeline import export_avatar

    work = args.result / "work" if (args.result / "work").is_dir() else args.result
    if not work.is_dir():
        raise DeltaError(f"{args.result}: no such folder")
    fmt = args.format or {".obj": "obj", ".zip": "obj", ".ply": "ply"}.get(
        args.out.suffix.lower(), "glb")
    pose: str | int = int(args.pose) if args.pose.isdigit() else args.pose
    options = {"lod": args.lod, "texture_size": args.texture_size, "pose": pose,
               "animation": args.animation, "in_place": args.in_place, "rig": args.rig,
               "compression": args.compression, "texture_format": args.texture_format,
               "preset": args.preset, "anonymise_face": args.anonymise_face,
               "subdivisions": args.subdivisions}
    data = export_avatar(work, fmt, **options)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    partial = args.out.with_name(args.out.name + ".partial")
    partial.write_bytes(data)
    partial.replace(args.out)
    print(f"{args.out}: {fmt}, {len(data) / 1024:.0f} KiB")
    return 0
