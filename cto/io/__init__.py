"""Result files: a :class:`RunRecord` written to and read from Foxglove-ready MCAP."""

from cto.io.mcap_read import read_record, read_topics
from cto.io.mcap_write import write_record
from cto.io.record import RunRecord

__all__ = ["RunRecord", "read_record", "read_topics", "write_record"]
