"""Live EMG: the chunk-wise online chain (:mod:`.online`) and its LSL transport (:mod:`.lsl`,
needs pylsl, imported as ``impedance_transfer.streaming.lsl``)."""

from .online import (
    ChunkInfo,
    ChunkOutput,
    OnlinePipeline,
    OnlineSettings,
    StreamStatus,
    causal_reference,
)

__all__ = [
    "ChunkInfo",
    "ChunkOutput",
    "OnlinePipeline",
    "OnlineSettings",
    "StreamStatus",
    "causal_reference",
]
