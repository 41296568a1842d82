problem: planar2r_elbow
skeleton:
- [pick, arm, token, pad_b]
- [place, arm, token, pad_c]
