"""Result files: a :class:`RunRecord` written to and read from Foxglove-ready MCAP.

Reading needs only the MCAP reader and numpy; ``write_record`` (the 3D scene: pinocchio, the
contact geometries, CasADi) is imported when first used, so ``cto inspect`` stays light.
"""

from typing import Any

from cto.io.mcap_read import read_record, read_topics
from cto.io.record import RunRecord

__all__ = ["RunRecord", "read_record", "read_topics", "write_record"]


def __getattr__(name: str) -> Any:
    if name == "write_record":
        from cto.io.mcap_write import write_record

        return write_record
    raise AttributeError(f"module 'cto.io' has no attribute {name!r}")
