"""Closed-form eigen-decomposition of symmetric 3x3 matrices, for numba kernels.

Eigenvalues by the trigonometric method (Smith 1961), eigenvectors by cross products of the
rows of ``A - λI``: ~20x faster than a LAPACK call per matrix, which dominates otherwise.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

from sortbot.perception.kernels import kernel


@kernel
def eigvals3(a: npt.NDArray[np.float64]) -> tuple[float, float, float]:
    """Eigenvalues of the symmetric 3x3 ``a``, ascending."""
    p1 = a[0, 1] ** 2 + a[0, 2] ** 2 + a[1, 2] ** 2
    q = (a[0, 0] + a[1, 1] + a[2, 2]) / 3.0
    p2 = (a[0, 0] - q) ** 2 + (a[1, 1] - q) ** 2 + (a[2, 2] - q) ** 2 + 2.0 * p1
    if p2 <= 1e-300:
        return q, q, q
    p = math.sqrt(p2 / 6.0)
    b00 = (a[0, 0] - q) / p
    b11 = (a[1, 1] - q) / p
    b22 = (a[2, 2] - q) / p
    b01 = a[0, 1] / p
    b02 = a[0, 2] / p
    b12 = a[1, 2] / p
    det = (
        b00 * (b11 * b22 - b12 * b12)
        - b01 * (b01 * b22 - b12 * b02)
        + b02 * (b01 * b12 - b11 * b02)
    )
    r = min(max(det / 2.0, -1.0), 1.0)
    phi = math.acos(r) / 3.0
    e3 = q + 2.0 * p * math.cos(phi)
    e1 = q + 2.0 * p * math.cos(phi + 2.0 * math.pi / 3.0)
    e2 = 3.0 * q - e1 - e3
    return e1, e2, e3


@kernel
def eigvec3(a: npt.NDArray[np.float64], lam: float, out: npt.NDArray[np.float64]) -> bool:
    """Unit eigenvector of ``a`` for eigenvalue ``lam`` into ``out``; False if degenerate."""
    r0x, r0y, r0z = a[0, 0] - lam, a[0, 1], a[0, 2]
    r1x, r1y, r1z = a[1, 0], a[1, 1] - lam, a[1, 2]
    r2x, r2y, r2z = a[2, 0], a[2, 1], a[2, 2] - lam
    best = -1.0
    for c in range(3):
        if c == 0:
            ux, uy, uz, vx, vy, vz = r0x, r0y, r0z, r1x, r1y, r1z
        elif c == 1:
            ux, uy, uz, vx, vy, vz = r0x, r0y, r0z, r2x, r2y, r2z
        else:
            ux, uy, uz, vx, vy, vz = r1x, r1y, r1z, r2x, r2y, r2z
        cx = uy * vz - uz * vy
        cy = uz * vx - ux * vz
        cz = ux * vy - uy * vx
        n2 = cx * cx + cy * cy + cz * cz
        if n2 > best:
            best = n2
            out[0], out[1], out[2] = cx, cy, cz
    if best <= 1e-300:
        return False
    inv = 1.0 / math.sqrt(best)
    out[0] *= inv
    out[1] *= inv
    out[2] *= inv
    return True


@kernel
def scaled_copy(cov: npt.NDArray[np.float64], out: npt.NDArray[np.float64]) -> float:
    """``out = cov / max|cov|`` (conditioning for the closed form); returns the scale."""
    s = 0.0
    for i in range(3):
        for j in range(3):
            s = max(s, abs(cov[i, j]))
    if s == 0.0:
        s = 1.0
    for i in range(3):
        for j in range(3):
            out[i, j] = cov[i, j] / s
    return s


@kernel
def scatter3(
    pts: npt.NDArray[np.float64],
    idx: npt.NDArray[np.int64],
    m: int,
    c: npt.NDArray[np.float64],
    weights: npt.NDArray[np.float64],
    cov: npt.NDArray[np.float64],
) -> None:
    """The neighbourhood scatter ``cov = sum_k w_k (p_k - c)(p_k - c)^T`` over the points
    ``pts[idx[:m]]`` about ``c`` (their mean for normals and the plane, the query point for
    ISS and the SHOT frame); ``w_k = weights[k]``, or 1 when ``weights`` is empty."""
    weighted = weights.shape[0] > 0
    cov[:] = 0.0
    for k in range(m):
        p = idx[k]
        w = weights[k] if weighted else 1.0
        dx, dy, dz = pts[p, 0] - c[0], pts[p, 1] - c[1], pts[p, 2] - c[2]
        cov[0, 0] += w * dx * dx
        cov[0, 1] += w * dx * dy
        cov[0, 2] += w * dx * dz
        cov[1, 1] += w * dy * dy
        cov[1, 2] += w * dy * dz
        cov[2, 2] += w * dz * dz
    cov[1, 0], cov[2, 0], cov[2, 1] = cov[0, 1], cov[0, 2], cov[1, 2]


def eigh3(a: npt.ArrayLike) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """Eigenvalues (ascending) and eigenvectors (columns) of one symmetric 3x3 (for tests).

    >>> w, v = eigh3([[2.0, 0, 0], [0, 3.0, 0], [0, 0, 1.0]])
    >>> [round(float(x), 9) for x in w], [round(abs(float(x)), 9) for x in v[:, 0]]
    ([1.0, 2.0, 3.0], [0.0, 0.0, 1.0])
    """
    m = np.asarray(a, dtype=np.float64)
    s = np.empty((3, 3))
    scale = scaled_copy(m, s)
    e = eigvals3(s)
    vecs = np.zeros((3, 3))
    for k in range(3):
        v = np.zeros(3)
        eigvec3(s, e[k], v)
        vecs[:, k] = v
    return np.array(e) * scale, vecs


@kernel
def svd_small(
    a: npt.NDArray[np.float64],
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """``u, s, vt`` of a small square matrix, ``a = u @ diag(s) @ vt``, singular values
    descending (as ``np.linalg.svd``), by one-sided Jacobi rotations (Hestenes): accurate to
    rounding for any rank, and no LAPACK, whose first call in a kernel compiled ahead of time
    imports scipy.linalg (~0.2 s). Where a singular value is 0, ``u``'s column completes an
    orthonormal basis. (Matrix products in a kernel call BLAS, which imports scipy.linalg too:
    the kernels multiply by loops.)"""
    n = a.shape[0]
    b = a.copy()
    v = np.eye(n)
    for _ in range(60):
        rotated = False
        for p in range(n - 1):
            for q in range(p + 1, n):
                alpha, beta, gamma = 0.0, 0.0, 0.0
                for k in range(n):
                    alpha += b[k, p] * b[k, p]
                    beta += b[k, q] * b[k, q]
                    gamma += b[k, p] * b[k, q]
                if gamma == 0.0 or abs(gamma) <= 1e-15 * math.sqrt(alpha * beta):
                    continue
                rotated = True
                zeta = (beta - alpha) / (2.0 * gamma)
                t = math.copysign(1.0, zeta) / (abs(zeta) + math.sqrt(1.0 + zeta * zeta))
                c = 1.0 / math.sqrt(1.0 + t * t)
                s = c * t
                for k in range(n):
                    bp, bq = b[k, p], b[k, q]
                    b[k, p], b[k, q] = c * bp - s * bq, s * bp + c * bq
                    vp, vq = v[k, p], v[k, q]
                    v[k, p], v[k, q] = c * vp - s * vq, s * vp + c * vq
        if not rotated:
            break
    sv = np.empty(n)
    for j in range(n):
        sv[j] = math.sqrt((b[:, j] ** 2).sum())
    order = np.argsort(-sv)
    u = np.zeros((n, n))
    vt = np.empty((n, n))
    s_out = np.empty(n)
    top = sv[order[0]] if n else 0.0
    for j in range(n):
        col = order[j]
        s_out[j] = sv[col]
        vt[j, :] = v[:, col]
        if sv[col] > 1e-300 and sv[col] > 1e-15 * top:
            u[:, j] = b[:, col] / sv[col]
    for j in range(n):  # complete u where a singular value vanished (Gram-Schmidt on e_k)
        if (u[:, j] ** 2).sum() > 0.5:
            continue
        for k in range(n):
            e = np.zeros(n)
            e[k] = 1.0
            for i in range(n):
                if i != j and (u[:, i] ** 2).sum() > 0.5:
                    e -= (u[:, i] * e).sum() * u[:, i]
            norm = math.sqrt((e**2).sum())
            if norm > 1e-6:
                u[:, j] = e / norm
                break
    return u, s_out, vt


@kernel
def det3(a: npt.NDArray[np.float64]) -> float:
    """The determinant of a 3x3 matrix (no LAPACK: ``svd_small``)."""
    d: float = a[0, 0] * (a[1, 1] * a[2, 2] - a[1, 2] * a[2, 1])
    d -= a[0, 1] * (a[1, 0] * a[2, 2] - a[1, 2] * a[2, 0])
    d += a[0, 2] * (a[1, 0] * a[2, 1] - a[1, 1] * a[2, 0])
    return d


@kernel
def lstsq_small(a: npt.NDArray[np.float64], b: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """The minimum-norm least-squares solution of a small square system, as
    ``np.linalg.lstsq(a, b)[0]`` (singular values under machine epsilon times the largest
    count as 0), by :func:`svd_small`."""
    u, s, vt = svd_small(a)
    n = a.shape[0]
    x = np.zeros(n)
    cut = np.finfo(np.float64).eps * s[0] if n else 0.0
    for j in range(n):
        if s[j] > cut:
            x += ((u[:, j] * b).sum() / s[j]) * vt[j, :]
    return x
