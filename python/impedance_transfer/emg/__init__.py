"""EMG to muscle activation (Sec. IV-B): filters and normalisation (:mod:`.filters`), recordings
and their readers (:mod:`.io`), synthetic EMG (:mod:`.synthetic`), activations -> impedance
(:mod:`.mapping`). Every reader raises :class:`RecordingError` for a file it cannot use.
This module only re-exports."""

from .filters import (
    MAX_ABS_SAMPLE,
    MAX_FILTER_ORDER,
    MAX_FILTER_RATE,
    EmgFilter,
    FilterSettings,
    Normaliser,
    StreamingEmgFilter,
    as_signal,
)
from .io import (
    BIOPATREC_WRIST_CHANNELS,
    MAX_SAMPLE_RATE,
    TRIAL_FORMAT,
    WRIST_CHANNELS,
    BioPatRecSession,
    EmgRecording,
    RecordingError,
    TrialRecording,
    read_biopatrec,
    read_csv,
    read_emg,
    read_npz,
    read_trial,
    read_trials,
    read_xdf,
    write_csv,
    write_npz,
    write_trial,
)
from .mapping import ActivationToImpedance
from .synthetic import (
    SyntheticEmg,
    TeleopProtocol,
    synthesise_emg,
    synthetic_teleop_emg,
    teleop_activations,
)

__all__ = [
    "BIOPATREC_WRIST_CHANNELS",
    "MAX_ABS_SAMPLE",
    "MAX_FILTER_ORDER",
    "MAX_FILTER_RATE",
    "MAX_SAMPLE_RATE",
    "TRIAL_FORMAT",
    "WRIST_CHANNELS",
    "ActivationToImpedance",
    "BioPatRecSession",
    "EmgFilter",
    "EmgRecording",
    "FilterSettings",
    "Normaliser",
    "RecordingError",
    "StreamingEmgFilter",
    "SyntheticEmg",
    "TeleopProtocol",
    "TrialRecording",
    "as_signal",
    "read_biopatrec",
    "read_csv",
    "read_emg",
    "read_npz",
    "read_trial",
    "read_trials",
    "read_xdf",
    "synthesise_emg",
    "synthetic_teleop_emg",
    "teleop_activations",
    "write_csv",
    "write_npz",
    "write_trial",
]
