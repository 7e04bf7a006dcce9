"""EMG to muscle activation: filters, readers, synthetic EMG, activations -> impedance.

Re-exports :mod:`.filters` and :mod:`.io`.
"""

from .filters import (
    BIOPATREC_WRIST_CHANNELS,
    WRIST_CHANNELS,
    ActivationToImpedance,
    BioPatRecSession,
    EmgFilter,
    EmgRecording,
    FilterSettings,
    Normaliser,
    StreamingEmgFilter,
    SyntheticEmg,
    TeleopProtocol,
    as_signal,
    read_biopatrec,
    read_csv,
    read_emg,
    read_npz,
    synthesise_emg,
    synthetic_teleop_emg,
    teleop_activations,
    write_csv,
    write_npz,
)
from .io import (
    DEFAULT_CHANNELS,
    FORMAT_TAG,
    Recording,
    RecordingError,
    read_recording,
    read_recordings,
    write_recording,
)
