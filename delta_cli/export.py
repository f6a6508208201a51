"""``delta export RESULT --out FILE``: an avatar file from a reconstruction's results, with the
download options (format, level of detail, texture size and format, pose, animation on the
floor or in place, retarget names, quantized, Draco- or meshopt-compressed attributes, KTX2
textures, the ``web`` preset).

RESULT is the folder ``delta reconstruct --out`` wrote (its ``work`` folder holds the stages'
results) or that work folder itself.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("export", help="write the avatar of a reconstruction as GLB, VRM, OBJ "
                                      "or PLY with the download options")
    p.add_argument("result", type=Path, help="folder of `delta reconstruct --out` (or its "
                                             "work folder)")
    p.add_argument("--out", type=Path, required=True, help="file to write")
    p.add_argument("--format", choices=("glb", "vrm", "obj", "ply"), default=None,
                   help="file format (default: from the --out suffix, else glb; vrm: VRM 1.0, "
                   "T-pose)")
    p.add_argument("--lod", type=int, default=1, help="1 = fine mesh, 2 = coarse (default 1)")
    p.add_argument("--texture-size", type=int, metavar="PX",
                   help="512, 1024 or 2048 (default: as fitted)")
    p.add_argument("--pose", default=None,
                   help="a-pose, t-pose or a frame index baked in (default a-pose; VRM: "
                   "t-pose)")
    p.add_argument("--animation", action="store_true",
                   help="GLB: add the recorded motion, feet on the floor at the origin facing +Z")
    p.add_argument("--in-place", action="store_true",
                   help="with --animation: no horizontal root motion")
    p.add_argument("--rig", choices=("mixamo", "unity", "unreal", "vrm"),
                   help="GLB: name the joints after a retarget preset")
    p.add_argument("--compression", choices=("none", "quantize", "draco", "meshopt"),
                   help="GLB vertex attributes: none (float), quantize (KHR_mesh_quantization), "
                   "draco (KHR_draco_mesh_compression) or meshopt (EXT_meshopt_compression)")
    p.add_argument("--texture-format", choices=("png", "jpeg", "webp", "ktx2"),
                   help="GLB textures (default png; webp uses EXT_texture_webp, ktx2 "
                   "KHR_texture_basisu)")
    p.add_argument("--preset", choices=("web",),
                   help="web: meshopt + ktx2 + 1024 px textures (explicit options win)")
    vrm = p.add_argument_group("VRM meta (--format vrm)")
    vrm.add_argument("--vrm-name", help="the avatar's name (default: Delta avatar)")
    vrm.add_argument("--vrm-authors", help="comma-separated authors (default: Delta)")
    vrm.add_argument("--vrm-license-url",
                     help="licence URL (default: the VRM Public License 1.0)")
    vrm.add_argument("--vrm-avatar-permission",
                     choices=("onlyAuthor", "onlySeparatelyLicensedPerson", "everyone"),
                     help="who may use the avatar (default onlyAuthor)")
    vrm.add_argument("--vrm-commercial-usage",
                     choices=("personalNonProfit", "personalProfit", "corporation"),
                     help="commercial use allowed (default personalNonProfit)")
    vrm.add_argument("--vrm-credit-notation", choices=("required", "unnecessary"),
                     help="credit the authors (default required)")
    vrm.add_argument("--vrm-allow-redistribution", action="store_true", default=None,
                     help="others may redistribute the file (default: no)")
    vrm.add_argument("--vrm-modification",
                     choices=("prohibited", "allowModification",
                              "allowModificationRedistribution"),
                     help="others may modify it (default prohibited)")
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
    fmt = args.format or {".obj": "obj", ".zip": "obj", ".ply": "ply", ".vrm": "vrm"}.get(
        args.out.suffix.lower(), "glb")
    pose = int(args.pose) if args.pose and args.pose.isdigit() else args.pose
    meta = {key[len("vrm_"):]: value for key, value in vars(args).items()
            if key.startswith("vrm_") and value is not None}
    options = {"lod": args.lod, "texture_size": args.texture_size, "pose": pose,
               "animation": args.animation, "in_place": args.in_place, "rig": args.rig,
               "compression": args.compression, "texture_format": args.texture_format,
               "preset": args.preset, "anonymise_face": args.anonymise_face,
               "subdivisions": args.subdivisions, **({"vrm_meta": meta} if meta else {})}
    data = export_avatar(work, fmt, **options)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    partial = args.out.with_name(args.out.name + ".partial")
    partial.write_bytes(data)
    partial.replace(args.out)
    print(f"{args.out}: {fmt}, {len(data) / 1024:.0f} KiB")
    return 0
