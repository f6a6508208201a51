"""Avatar export figures: GLB sizes and write times per option, and measurement accuracy.

    .venv/bin/python benchmarks/bench_export.py [--fixtures ../shared/fixtures]
    .venv/bin/python benchmarks/bench_export.py --work RESULT/work   # delivery options only

Part 1 builds an avatar from the built male model (mean shape, 60 animated frames) with a
colour texture (the first fixture's ground-truth texture when the fixtures are there, else a
synthetic one) and a normal map from a smooth 2 mm displacement field, and prints the file size
and write time of the GLB for the download options, and of the OBJ zip and PLY.

Part 2, when the fixtures are there, compares the measurements of each fixture's ground-truth
``scan.ply`` with those of its ``avatar.glb`` (the same body at base resolution: the method's
own sensitivity to the mesh) and, given ``--avatars DIR``, of reconstructed avatars
``DIR/<fixture>.glb``, against the ISO 20685-1 tolerances. The scan's joints come from the
fixture's ``avatar.glb`` skeleton, each GLB's from its own.

With ``--work``, it prints instead the file size, export time and texture GPU memory of each
delivery option (compression, texture format and size, the ``web`` preset, VRM) for the avatar
of one reconstruction's work folder, as ``delta export`` makes them.
"""

from __future__ import annotations

import argparse
import io
import time
import warnings
from pathlib import Path

import numpy as np
import pygltflib as gl
import trimesh
from PIL import Image
from scipy.ndimage import gaussian_filter
from scipy.spatial.transform import Rotation

from delta_core.export.from_model import animation_from_poses, rigged_mesh_from_model
from delta_core.export.gltf import write_glb
from delta_core.export.measurements import measurements
from delta_core.export.normal_map import normal_map_from_displacement, uv_scale
from delta_core.export.obj import write_obj_zip
from delta_core.export.ply import write_ply
from delta_core.io.model_file import load_model

REPO = Path(__file__).resolve().parents[1]
#: ISO 20685-1 largest allowed errors, mm: heights/breadths 4, segment lengths 5, large girths 9,
#: small girths 4.
TOLERANCE_MM = {"height": 4, "inside_leg": 4, "shoulder_width": 4, "arm_length": 5,
                "neck_girth": 4, "chest_girth": 9, "underbust_girth": 9, "waist_girth": 9,
                "hip_girth": 9, "thigh_girth": 9}


def glb_texture(path: Path) -> np.ndarray | None:
    """The base-colour image of a GLB's first material, (H, W, 3) uint8."""
    gltf = gl.GLTF2.load(str(path))
    if not gltf.images:
        return None
    view = gltf.bufferViews[gltf.images[0].bufferView]
    data = gltf.binary_blob()[view.byteOffset:view.byteOffset + view.byteLength]
    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"))


def synthetic_texture(size: int, rng: np.random.Generator) -> np.ndarray:
    base = np.array([205.0, 160.0, 135.0])
    noise = gaussian_filter(rng.normal(size=(size, size)), 6.0)
    return np.clip(base + 400.0 * noise[..., None], 0, 255).astype(np.uint8)


def glb_skeleton(path: Path) -> tuple[np.ndarray, tuple[str, ...]]:
    """World positions (J, 3) and names of a GLB's skin joints (bind pose)."""
    gltf = gl.GLTF2.load(str(path))
    parent = {c: i for i, n in enumerate(gltf.nodes) for c in n.children}
    world: dict[int, np.ndarray] = {}

    def of(i: int) -> np.ndarray:
        if i not in world:
            node, m = gltf.nodes[i], np.eye(4)
            m[:3, :3] = Rotation.from_quat(node.rotation or [0, 0, 0, 1]).as_matrix()
            m[:3, 3] = node.translation or [0, 0, 0]
            world[i] = of(parent[i]) @ m if i in parent else m
        return world[i]

    joints = gltf.skins[0].joints
    return np.array([of(j)[:3, 3] for j in joints]), tuple(gltf.nodes[j].name for j in joints)


def part_sizes(fixtures: Path | None) -> None:
    rng = np.random.default_rng(0)
    model = load_model("male")
    first = sorted(fixtures.glob("*/ground_truth/avatar.glb"))[:1] if fixtures else []
    texture = glb_texture(first[0]) if first else None
    source = f"{first[0].parent.parent.name} ground-truth texture" if texture is not None else ""
    if texture is None or texture.shape[0] < 2048:
        texture = synthetic_texture(2048, rng)
        source = "synthetic 2048² texture"
    mesh = rigged_mesh_from_model(model, np.zeros(10))
    su, sv = uv_scale(mesh.vertices, mesh.faces, mesh.uvs, mesh.uv_faces)
    displacement = gaussian_filter(rng.normal(size=(2048, 2048)), 8.0)
    displacement *= 0.002 / np.abs(displacement).max()
    normal_map = normal_map_from_displacement(displacement, su, sv)
    theta = rng.normal(0.0, 0.2, (60, len(model.joint_names), 3))
    animation = animation_from_poses(theta, rng.normal(0, 0.1, (60, 3)), fps=30.0)
    print(f"# GLB sizes (male mean shape, texture: {source} {texture.shape[1]}x{texture.shape[0]},"
          " normal map 2048², 60-frame animation where noted)")
    print(f"{'lod':>3} {'texture':>7} {'anim':>4} {'vertices':>8} {'MB':>6} {'write s':>7}")
    for lod in (1, 2):
        textured = rigged_mesh_from_model(model, np.zeros(10), lod=lod, texture=texture,
                                          normal_map=normal_map)
        for size in (2048, 1024, 512):
            for anim in (None, animation):
                t0 = time.perf_counter()
                glb = write_glb(textured, animation=anim, texture_size=size)
                dt = time.perf_counter() - t0
                print(f"{lod:>3} {size:>7} {'yes' if anim else 'no':>4} "
                      f"{len(textured.vertices):>8} {len(glb) / 1e6:>6.2f} {dt:>7.2f}")
    full = rigged_mesh_from_model(model, np.zeros(10), texture=texture, normal_map=normal_map)
    for name, writer in (("obj zip", write_obj_zip), ("ply", write_ply)):
        t0 = time.perf_counter()
        data = writer(full)
        print(f"# {name}: {len(data) / 1e6:.2f} MB in {time.perf_counter() - t0:.2f} s")


def part_measurements(fixtures: Path, avatars: Path | None) -> None:
    print("# measurements of each fixture's scan.ply, and the errors (mm) of the same "
          "measurements on its avatar.glb" + (f" and on {avatars}/<fixture>.glb" if avatars
                                              else ""))
    rows: dict[str, dict[str, list[float]]] = {}
    for folder in sorted(p for p in fixtures.iterdir() if (p / "ground_truth").is_dir()):
        truth = folder / "ground_truth"
        joints, names = glb_skeleton(truth / "avatar.glb")
        scan = trimesh.load(truth / "scan.ply", process=False)
        t0 = time.perf_counter()
        ref = measurements(scan.vertices, scan.faces, joints, names)
        dt = time.perf_counter() - t0
        candidates = {"glb": truth / "avatar.glb"}
        if avatars is not None and (avatars / f"{folder.name}.glb").is_file():
            candidates["reconstructed"] = avatars / f"{folder.name}.glb"
        measured = {}
        for label, path in candidates.items():
            (mesh,) = trimesh.load(path, process=False).geometry.values()
            measured[label] = measurements(mesh.vertices, mesh.faces, *glb_skeleton(path))
        print(f"## {folder.name} ({len(scan.vertices)} scan vertices measured in {dt:.1f} s)")
        print(f"{'measurement':>16} {'scan m':>7} " + " ".join(f"{k:>13}" for k in measured)
              + f" {'ISO mm':>6}")
        for key, value in ref.items():
            errors = {k: 1e3 * (m[key] - value) for k, m in measured.items()}
            for k, e in errors.items():
                rows.setdefault(k, {}).setdefault(key, []).append(e)
            print(f"{key:>16} {value:>7.4f} " + " ".join(f"{e:>13.1f}" for e in errors.values())
                  + f" {TOLERANCE_MM[key]:>6}")
    for label, table in rows.items():
        print(f"## {label}: mean |error| over the fixtures, mm (within the ISO tolerance)")
        for key, values in table.items():
            err = np.abs(values)
            print(f"{key:>16} {err.mean():>5.1f} ({(err <= TOLERANCE_MM[key]).sum()}/{len(err)})")


#: Delivery options measured by :func:`part_delivery`: label -> export options.
DELIVERY = {
    "default (float, PNG)": {},
    "quantize, PNG": {"compression": "quantize"},
    "draco, PNG": {"compression": "draco"},
    "meshopt, PNG": {"compression": "meshopt"},
    "float, JPEG": {"texture_format": "jpeg"},
    "float, WebP": {"texture_format": "webp"},
    "float, KTX2": {"texture_format": "ktx2"},
    "meshopt, WebP": {"compression": "meshopt", "texture_format": "webp"},
    "meshopt, KTX2": {"compression": "meshopt", "texture_format": "ktx2"},
    "meshopt, WebP, 1024²": {"compression": "meshopt", "texture_format": "webp",
                            "texture_size": 1024},
    "web preset (meshopt, KTX2, 1024²)": {"preset": "web"},
    "web preset, animation": {"preset": "web", "animation": True},
    "VRM 1.0 (float, PNG)": {"fmt": "vrm"},
}


def texture_bytes(glb: bytes) -> tuple[int, int]:
    """The bytes of a GLB's textures in the file, and their GPU memory with full mipmap
    chains: 4 bytes a texel once decoded (PNG, JPEG, WebP: RGBA8), 1 byte a texel transcoded
    from KTX2 (BC7 or ASTC 4x4)."""
    gltf = gl.GLTF2.load_from_bytes(glb)
    total = stored = 0
    for image in gltf.images or []:
        view = gltf.bufferViews[image.bufferView]
        data = gltf.binary_blob()[view.byteOffset:view.byteOffset + view.byteLength]
        stored += len(data)
        if image.mimeType == "image/ktx2":
            width, height = np.frombuffer(data[20:28], "<u4")
            per_texel = 1
        else:
            width, height = Image.open(io.BytesIO(data)).size
            per_texel = 4
        total += int(width) * int(height) * per_texel * 4 // 3
    return stored, total


def part_delivery(work: Path) -> None:
    from delta_core.pipeline import export_avatar, load_fitted

    load_fitted(work)  # the model and results once, before the timings
    print(f"# delivery options of the avatar in {work}")
    print("| option | file KiB | of which textures KiB | export s | texture GPU MiB |\n"
          "|---|---:|---:|---:|---:|")
    for label, options in DELIVERY.items():
        options = dict(options)
        fmt = options.pop("fmt", "glb")
        t0 = time.perf_counter()
        data = export_avatar(work, fmt, **options)
        dt = time.perf_counter() - t0
        stored, gpu = texture_bytes(data)
        print(f"| {label} | {len(data) / 1024:,.0f} | {stored / 1024:,.0f} | {dt:.1f} | "
              f"{gpu / 2**20:.1f} |", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fixtures", type=Path, default=REPO.parent / "shared" / "fixtures")
    parser.add_argument("--avatars", type=Path, default=None,
                        help="folder of reconstructed avatars named <fixture>.glb to compare too")
    parser.add_argument("--work", type=Path, default=None,
                        help="a reconstruction's work folder: measure its delivery options only")
    args = parser.parse_args()
    warnings.filterwarnings("ignore", module="jax")
    if args.work is not None:
        part_delivery(args.work)
        return
    fixtures = args.fixtures if args.fixtures.is_dir() else None
    part_sizes(fixtures)
    if fixtures is None:
        print(f"# measurements: skipped ({args.fixtures} absent)")
    else:
        part_measurements(fixtures, args.avatars)


if __name__ == "__main__":
    main()
