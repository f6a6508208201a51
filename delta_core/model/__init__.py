"""The Delta body model: data types and pure JAX forward functions (see ``body.py``)."""

from delta_core.model.body import (
    BodyModel,
    DeltaModel,
    PosePrior,
    StaticDict,
    coarse_from_fine,
    global_transforms,
    pose_vertices,
    rest_joints,
    rest_vertices,
    vertex_normals,
    with_sparse_weights,
)
from delta_core.model.priors import (
    FROZEN_JOINTS,
    UNSHAPED_JOINTS,
    joint_limit_residuals,
    pose_prior_residuals,
    shape_prior_residuals,
    shaped_share,
)
from delta_core.model.rotation import axis_angle_to_matrix

__all__ = [
    "FROZEN_JOINTS",
    "UNSHAPED_JOINTS",
    "BodyModel",
    "DeltaModel",
    "PosePrior",
    "StaticDict",
    "axis_angle_to_matrix",
    "coarse_from_fine",
    "global_transforms",
    "joint_limit_residuals",
    "pose_prior_residuals",
    "pose_vertices",
    "rest_joints",
    "rest_vertices",
    "shape_prior_residuals",
    "shaped_share",
    "vertex_normals",
    "with_sparse_weights",
]
