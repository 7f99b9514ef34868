"""3-D perception (the paper's Section IV-B, Figs. 9-11, eqs. 5-13): frame to semantic map.

Stages, each a pure function on numpy arrays: ``preprocess`` (pass-through, voxel grid,
outliers), ``plane`` (table removal), ``cluster``, ``normals``, ``iss`` (keypoints), ``lrf`` and
``shot`` (CSHOT descriptors), ``color`` and ``geometry`` (colour and size from the cluster),
``models`` (eq. 5 database), ``matching`` (eqs. 6-8), ``pose`` (eqs. 9-11), ``verify``, and
``pipeline`` wiring them into :func:`~sortbot.perception.pipeline.perceive`.

Needs the ``perception`` extra (numba, scipy).
"""

from sortbot.perception import numba_env
from sortbot.perception.errors import PerceptionError

numba_env.configure()  # before any kernel module is imported

__all__ = ["PerceptionError"]
