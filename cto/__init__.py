"""cto: contact-implicit trajectory optimization (Posa, Cantu & Tedrake 2014).

The Python API (:mod:`cto.api`)::

    import cto

    run = cto.solve(cto.load("problems/brick.yaml"))
    print(run.status, run.q[:, -1])
    run.save("brick.mcap")
    run.to_npz("brick.npz")

``load``, ``solve``, ``read`` and ``Run`` are imported on first use, so that ``import cto`` (and
``cto --help``) loads neither CasADi nor pinocchio.
"""

from __future__ import annotations

TYPE_CHECKING = False  # typing.TYPE_CHECKING without importing typing (~10 ms); type checkers know the name
if TYPE_CHECKING:
    from cto.api import Run, load, read, solve

__all__ = ["Run", "load", "read", "solve"]


def __getattr__(name: str) -> object:
    if name in __all__:
        from cto import api

        return getattr(api, name)
    raise AttributeError(f"module 'cto' has no attribute {name!r}")
