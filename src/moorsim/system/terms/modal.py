"""The radiation state space in real modal form, block by block: a real pole's state
alone, a complex pair ``a +- i b`` as ``[[a, b], [-b, a]]``, so the compiled kernel steps
each block in O(order) (:mod:`moorsim.system.terms.radiation`)."""

from __future__ import annotations

import numpy as np


def modal_radiation(ss) -> dict[str, np.ndarray] | None:
    """The radiation state space ``ss`` (a :class:`RadiationStateSpace`) block by block
    in real modal form ``z = T zh``: a real pole's state alone, a complex pair
    ``a +- i b`` as ``[[a, b], [-b, a]]``; the arrays of :class:`Model` (``ss_*``,
    ``blocks``), or None when a block's eigenvectors are too ill-conditioned (> 1e8)
    for the transform to be exact to rounding."""
    blocks = np.array(ss.blocks, np.int64).reshape(-1, 4)
    nr = ss.order
    mmax = int(blocks[:, 3].max()) if blocks.size else 0
    out = {"blocks": blocks, "ss_diag": np.zeros(nr), "ss_off": np.zeros(nr),
           "ss_partner": np.arange(nr, dtype=np.int64), "ss_b": np.zeros(nr),
           "ss_c": np.zeros(nr), "ss_t": np.zeros((nr, mmax)),
           "ss_tinv": np.zeros((nr, mmax))}
    for i, j, s0, m in blocks:
        sl = slice(s0, s0 + m)
        t, lam = _real_modal_basis(ss.A[sl, sl])
        if t is None:
            return None
        tinv = np.linalg.inv(t)
        _modal_rows(out, s0, lam)
        out["ss_b"][sl] = tinv @ ss.B[sl, j]
        out["ss_c"][sl] = ss.C[i, sl] @ t
        out["ss_t"][sl, :m] = t
        out["ss_tinv"][sl, :m] = tinv
    return out


def _real_modal_basis(a: np.ndarray):
    """(T, eigenvalues in T's order) with ``T^-1 a T`` in real modal form, or
    (None, None) when the eigenvector matrix is ill-conditioned."""
    lam, vec = np.linalg.eig(a)
    if np.linalg.cond(vec) > 1e8:
        return None, None
    cols, vals = [], []
    used = np.zeros(lam.size, bool)
    for k in range(lam.size):
        if used[k]:
            continue
        used[k] = True
        if abs(lam[k].imag) <= 1e-12 * max(abs(lam[k]), 1.0):
            cols.append(vec[:, k].real)
            vals.append(lam[k].real + 0j)
            continue
        mate = int(np.argmin(np.where(used, np.inf, np.abs(lam - lam[k].conjugate()))))
        used[mate] = True
        top = k if lam[k].imag > 0 else mate
        cols += [vec[:, top].real, vec[:, top].imag]
        vals += [lam[top], lam[top].conjugate()]
    t = np.array(cols).T
    return (t, np.array(vals)) if np.linalg.cond(t) <= 1e8 else (None, None)


def _modal_rows(out: dict, s0: int, lam: np.ndarray) -> None:
    """Fill the diagonal, coupling and partner of one block's modal states."""
    k = 0
    while k < lam.size:
        r = s0 + k
        out["ss_diag"][r] = lam[k].real
        if lam[k].imag == 0.0:
            k += 1
            continue
        b = lam[k].imag
        out["ss_diag"][r + 1] = lam[k].real
        out["ss_off"][r], out["ss_off"][r + 1] = b, -b
        out["ss_partner"][r], out["ss_partner"][r + 1] = r + 1, r
        k += 2
