"""A minimal XDF 1.0 writer for tests: FileHeader, StreamHeader, Samples and StreamFooter
chunks (https://github.com/sccn/xdf/wiki/Specifications), double64 samples, each with its own
timestamp."""

from __future__ import annotations

import struct
from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

import numpy as np

FILE_HEADER, STREAM_HEADER, SAMPLES, STREAM_FOOTER = 1, 2, 3, 6


class Stream(NamedTuple):
    name: str
    type: str
    labels: Sequence[str]
    nominal_srate: float
    data: np.ndarray  # (N, C)
    timestamps: np.ndarray  # (N,)


def chunk(tag: int, content: bytes) -> bytes:
    """[NumLengthBytes = 8][Length (tag + content)][Tag uint16][Content]."""
    body = struct.pack("<H", tag) + content
    return struct.pack("<BQ", 8, len(body)) + body


def stream_header_xml(s: Stream) -> str:
    chans = "".join(
        f"<channel><label>{lab}</label><unit>microvolts</unit><type>EMG</type></channel>"
        for lab in s.labels
    )
    return (
        f'<?xml version="1.0"?><info><name>{s.name}</name><type>{s.type}</type>'
        f"<channel_count>{len(s.labels)}</channel_count>"
        f"<nominal_srate>{s.nominal_srate}</nominal_srate>"
        f"<channel_format>double64</channel_format><source_id>{s.name}-sid</source_id>"
        "<version>1.1000000000000001</version><created_at>0</created_at>"
        f"<uid>{s.name}-uid</uid><session_id>default</session_id><hostname>test</hostname>"
        f"<desc><channels>{chans}</channels></desc></info>"
    )


def write_xdf(path: str | Path, streams: Sequence[Stream]) -> Path:
    out = bytearray(b"XDF:")
    out += chunk(FILE_HEADER, b'<?xml version="1.0"?><info><version>1.0</version></info>')
    for sid, s in enumerate(streams, start=1):
        out += chunk(STREAM_HEADER, struct.pack("<I", sid) + stream_header_xml(s).encode())
    for sid, s in enumerate(streams, start=1):
        data = np.asarray(s.data, dtype=float).reshape(len(s.timestamps), -1)
        body = bytearray(struct.pack("<I", sid) + struct.pack("<BI", 4, data.shape[0]))
        for row, t in zip(data, s.timestamps):
            body += b"\x08" + struct.pack("<d", float(t)) + struct.pack(f"<{row.size}d", *row)
        out += chunk(SAMPLES, bytes(body))
    for sid, s in enumerate(streams, start=1):
        ts = s.timestamps
        xml = (
            f'<?xml version="1.0"?><info><first_timestamp>{ts[0]}</first_timestamp>'
            f"<last_timestamp>{ts[-1]}</last_timestamp><sample_count>{len(ts)}"
            "</sample_count><clock_offsets></clock_offsets></info>"
        )
        out += chunk(STREAM_FOOTER, struct.pack("<I", sid) + xml.encode())
    p = Path(path)
    p.write_bytes(bytes(out))
    return p
