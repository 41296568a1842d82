problem: planar2r_relay_flip
skeleton:
- [pick, arm, token, pad_c]
- [place, arm, token, pad_a]
