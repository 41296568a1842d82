problem: planar2r_relay
skeleton:
- [pick, arm, token, pad_a]
- [place, arm, token, pad_c]
