problem: planar2r_relay_side
skeleton:
- [pick, arm, token, pad_a]
- [place, arm, token, pad_c]
