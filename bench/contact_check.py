"""One physics check for any solver's legged plan: numpy only, so cto's process and crocoddyl's
venv both import it (bench/crocoddyl_trot.py applies it to both solutions).

Samples are (foot, knot) pairs: p (nf, 3, K) m, the world position of the foot's lowest point
(for a sphere foot, its centre − r ẑ), paired with f (nf, 3, K) N, the world force of the floor
on it at that knot. The floor is the plane z = floor with normal +ẑ, so f_n = f_z,
|f_t| = √(f_x² + f_y²) and a foot's height is z − floor. Counted, with the tolerances below:

- outside the cone: |f_t| − μ f_n > CONE_TOL (Coulomb's circular cone, whatever pyramid a
  solver models it with);
- pulling: f_n < −NORMAL_TOL;
- loaded off the floor: f_n > LOAD and z − floor > HEIGHT_TOL;
- through the floor: floor − z > DEPTH_TOL, loaded or not.
"""

from __future__ import annotations

import numpy as np

CONE_TOL = 1e-3  # N, |f_t| − μ f_n above this is outside the friction cone
NORMAL_TOL = 1e-3  # N, f_n below −NORMAL_TOL pulls on the floor
LOAD = 0.5  # N, a foot pushed by more than this is loaded (2 % of solo12's 24.5 N weight)
HEIGHT_TOL = 1e-3  # m, a loaded foot higher than this above the floor is off it
DEPTH_TOL = 1e-4  # m, a foot lower than this below the floor is through it


def contact_violations(points: np.ndarray, forces: np.ndarray, mu: float, floor: float = 0.0) -> dict[str, float]:
    """The counts of the module docstring for points and forces (nf, 3, K) (m, N), friction
    coefficient ``mu`` and floor height ``floor`` (m); heights and depths in mm."""
    f_n = forces[:, 2]
    f_t = np.hypot(forces[:, 0], forces[:, 1])
    height = points[:, 2] - floor
    loaded = f_n > LOAD
    loaded_height = np.where(loaded, height, -np.inf)
    return {
        "samples": int(f_n.size),
        "loaded": int(loaded.sum()),
        "outside_cone": int((f_t - mu * f_n > CONE_TOL).sum()),
        "worst_cone_ratio": float(np.max(f_t[loaded] / (mu * f_n[loaded]), initial=0.0)),  # |f_t| / (μ f_n)
        "pulling": int((f_n < -NORMAL_TOL).sum()),
        "loaded_off_floor": int((loaded_height > HEIGHT_TOL).sum()),
        "max_loaded_height_mm": float(1e3 * max(loaded_height.max(initial=0.0), 0.0)),
        "through_floor": int((-height > DEPTH_TOL).sum()),
        "max_depth_mm": float(1e3 * max(-height.min(initial=0.0), 0.0)),
    }
