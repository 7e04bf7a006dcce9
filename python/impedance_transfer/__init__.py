"""impedance-transfer: transfer human impedance behaviour to variable impedance actuators."""
