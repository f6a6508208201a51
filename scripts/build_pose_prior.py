"""Fit the Delta pose prior from CMU mocap (BVH); writes delta_core/data/pose_prior_cmu.npz.

For each cmu_mb joint the BVH rotations (rest = the converter's T-pose, world-aligned frames)
are re-expressed relative to the model's rest A-pose: with ``C_j`` the smallest rotation taking
the model's rest bone direction to the BVH rest bone direction, the model-frame local rotation
is ``theta_j = C_parent^-1 R_j C_j`` (so the posed bone directions agree). ``C_j`` is applied to
the limb bones only (``LIMBS``: where T-pose and A-pose differ); the trunk, neck, head, hip and
clavicle bones keep ``C_j = I``, since their rest directions differ by skeleton proportions,
not by pose, and aligning them would move the model's hip and shoulder joints. Over every 4th frame
(30 Hz) of all clips: mean and covariance of the axis-angles of the 30 non-root joints, plus a
variance floor, and per-component joint limits (data range, widened; wide where data are thin).

    .venv/bin/python scripts/build_pose_prior.py [--mocap ../shared/data/mocap] [--out ...]
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from delta_core.io.assets import mpfb2_dir
from delta_core.io.makehuman import read_rig
from delta_core.model.build import bone_order
from delta_core.settings import CoreSettings

REPO = Path(__file__).resolve().parents[1]
STRIDE = 4  # 120 Hz -> 30 Hz
VAR_FLOOR = 0.05**2  # rad^2 added to the covariance diagonal
LIMIT_MARGIN = 0.15  # rad beyond the data range
LIMIT_MIN_HALF_WIDTH = 0.35  # rad around the mean, at least, where data are thin
#: Bones whose rest direction is aligned (T-pose -> A-pose); all others keep C = I.
LIMBS = frozenset(f"{side}{bone}" for side in ("Left", "Right") for bone in (
    "UpLeg", "Leg", "Foot", "ToeBase", "Arm", "ForeArm", "Hand", "FingerBase", "HandFinger1"
)) | {"LThumb", "RThumb"}
#: bvh_max joint names -> cmu_mb names (bvh_mb uses cmu_mb names; LFingers = LeftHandFinger1).
MAX_NAMES = {
    "LeftHip": "LeftUpLeg", "LeftKnee": "LeftLeg", "LeftAnkle": "LeftFoot",
    "LeftToe": "LeftToeBase",
    "lowerback": "LowerBack", "Chest": "Spine", "Chest2": "Spine1", "lowerneck": "Neck",
    "Neck": "Neck1", "LeftCollar": "LeftShoulder", "LeftShoulder": "LeftArm",
    "LeftElbow": "LeftForeArm", "LeftWrist": "LeftHand", "lhand": "LeftFingerBase",
}
MAX_NAMES.update({k.replace("Left", "Right").replace("lhand", "rhand"): v.replace("Left", "Right")
                  for k, v in MAX_NAMES.items() if "Left" in k or k == "lhand"})
MB_NAMES = {"LeftHandIndex1": "LeftHandFinger1", "RightHandIndex1": "RightHandFinger1",
            "LFingers": "LeftHandFinger1", "RFingers": "RightHandFinger1"}
MAX_NAMES.update({k: v for k, v in MB_NAMES.items() if k.endswith("Fingers")})


def read_bvh(path: Path):
    """-> joint names, parents, offsets (J,3), end-site offsets {j: (3,)}, per-joint channel
    names, motion (frames, channels)."""
    names, parents, offsets, channels, ends = [], [], [], [], {}
    stack: list[int] = []
    lines = path.read_text().splitlines()
    i = 0
    in_end = False
    while i < len(lines):
        tok = lines[i].split()
        i += 1
        if not tok:
            continue
        if tok[0] in ("ROOT", "JOINT"):
            names.append(" ".join(tok[1:]).strip())
            parents.append(stack[-1] if stack else -1)
            channels.append([])
            offsets.append(np.zeros(3))
            stack.append(len(names) - 1)
        elif tok[0] == "End":
            in_end = True
        elif tok[0] == "OFFSET":
            off = np.array([float(x) for x in tok[1:4]])
            if in_end:
                ends[stack[-1]] = off
            else:
                offsets[stack[-1]] = off
        elif tok[0] == "CHANNELS":
            channels[stack[-1]] = tok[2:]
        elif tok[0] == "}":
            if in_end:
                in_end = False
            else:
                stack.pop()
        elif tok[0] == "MOTION":
            break
    frames = int(re.search(r"\d+", lines[i]).group())
    data = np.array(" ".join(lines[i + 2: i + 2 + frames]).split(), dtype=np.float64)
    return names, parents, np.array(offsets), ends, channels, data.reshape(frames, -1)


def local_rotations(channels, motion) -> np.ndarray:
    """(frames, J) scipy Rotations from each joint's rotation channels (intrinsic, degrees)."""
    out, col = [], 0
    for ch in channels:
        rot_axes = "".join(c[0] for c in ch if c.endswith("rotation"))
        idx = [col + k for k, c in enumerate(ch) if c.endswith("rotation")]
        col += len(ch)
        out.append(Rotation.from_euler(rot_axes.upper(), motion[:, idx], degrees=True))
    return out


def min_rotation(a: np.ndarray, b: np.ndarray) -> Rotation:
    """Smallest rotation taking direction ``a`` to direction ``b`` (identity if either is 0)."""
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    if na < 1e-9 or nb < 1e-9:
        return Rotation.identity()
    a, b = a / na, b / nb
    axis = np.cross(a, b)
    s, c = np.linalg.norm(axis), float(a @ b)
    if s < 1e-12:
        return Rotation.identity() if c > 0 else Rotation.from_rotvec(np.pi * _perp(a))
    return Rotation.from_rotvec(axis / s * np.arctan2(s, c))


def _perp(a):
    v = np.cross(a, [1.0, 0.0, 0.0])
    if np.linalg.norm(v) < 1e-6:
        v = np.cross(a, [0.0, 1.0, 0.0])
    return v / np.linalg.norm(v)


def model_bones(rig):
    """cmu_mb names, parents, rest heads (J,3) and tails (J,3), model frame (A-pose)."""
    names, parents = bone_order(rig)
    heads = np.stack([rig[n]["head"]["default_position"] for n in names])
    tails = np.stack([rig[n]["tail"]["default_position"] for n in names])
    return names, parents, heads, tails


def clip_thetas(path: Path, names, parents, heads, tails, rename) -> np.ndarray:
    """(frames, J, 3) model-frame axis-angles of one clip (first frame dropped if T-pose)."""
    b_names, b_parents, offsets, ends, channels, motion = read_bvh(path)
    b_names = [rename.get(n, n) for n in b_names]
    missing = set(names) - set(b_names)
    if missing:
        raise SystemExit(f"{path}: no joints {sorted(missing)}")
    index = {n: k for k, n in enumerate(b_names)}
    rots = local_rotations(channels, motion)
    model_index = {n: k for k, n in enumerate(names)}
    corr = []
    for j, name in enumerate(names):
        b = index[name]
        kids = [k for k, p in enumerate(b_parents) if p == b]
        if b in ends:
            d_bvh = ends[b]
        else:  # the child whose model head is nearest this bone's model tail
            best = min(kids, key=lambda k: np.linalg.norm(
                heads[model_index[b_names[k]]] - tails[j]))
            d_bvh = offsets[best]
        corr.append(min_rotation(tails[j] - heads[j], d_bvh) if name in LIMBS
                    else Rotation.identity())
    start = 1 if np.allclose(motion[0, 3:], 0.0, atol=1e-6) else 0
    sel = np.arange(start, motion.shape[0], STRIDE)
    out = np.zeros((len(sel), len(names), 3))
    for j, name in enumerate(names):
        r = rots[index[name]][sel]
        p = parents[j]
        c_p = corr[p] if p >= 0 else Rotation.identity()
        out[:, j] = (c_p.inv() * r * corr[j]).as_rotvec()
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mocap", type=Path, default=REPO.parent / "shared" / "data" / "mocap")
    parser.add_argument("--out", type=Path, default=REPO / "delta_core" / "data" /
                        "pose_prior_cmu.npz")
    args = parser.parse_args()
    rig = read_rig(mpfb2_dir(CoreSettings().assets_dir) / "rigs" / "standard" / "rig.cmu_mb.json")
    names, parents, heads, tails = model_bones(rig)
    clips = sorted((args.mocap / "bvh_mb").glob("*.bvh"))
    max_clips = sorted((args.mocap / "bvh_max").glob("*.bvh"))
    thetas = [clip_thetas(p, names, parents, heads, tails, MB_NAMES) for p in clips]
    thetas += [clip_thetas(p, names, parents, heads, tails, MAX_NAMES) for p in max_clips]
    x = np.concatenate(thetas)[:, 1:].reshape(-1, 3 * (len(names) - 1))
    mean = x.mean(axis=0)
    cov = np.cov(x, rowvar=False) + VAR_FLOOR * np.eye(x.shape[1])
    chol = np.linalg.cholesky(np.linalg.inv(cov))
    lo, hi = x.min(axis=0) - LIMIT_MARGIN, x.max(axis=0) + LIMIT_MARGIN
    lo = np.minimum(lo, mean - LIMIT_MIN_HALF_WIDTH)
    hi = np.maximum(hi, mean + LIMIT_MIN_HALF_WIDTH)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    np.savez(args.out, mean=mean.astype(np.float32), precision_cholesky=chol.astype(np.float32),
             lower=lo.astype(np.float32), upper=hi.astype(np.float32),
             joint_index=np.arange(1, len(names), dtype=np.int32),
             joint_names=np.array(names), n_frames=np.int64(len(x)),
             clips=np.array([p.name for p in clips + max_clips]))
    std = np.sqrt(np.diag(cov)).reshape(-1, 3)
    print(f"{len(x)} frames from {len(clips) + len(max_clips)} clips -> {args.out}")
    for j, name in enumerate(names[1:]):
        print(f"  {name:18s} mean {np.round(mean.reshape(-1, 3)[j], 2)} std {np.round(std[j], 2)}")


if __name__ == "__main__":
    main()
