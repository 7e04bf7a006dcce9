"""The paper's studies, each runnable by ``impedance-transfer reproduce``/``teleop``/``ranges``:
:mod:`.table1` (Sec. IV-A), :mod:`.teleoperation` (Sec. IV-B), :mod:`.human_hitting`
(Sec. IV-C) and :mod:`.ranges` (admissible q0/k ranges of every plant)."""
