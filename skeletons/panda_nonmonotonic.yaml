problem: panda_nonmonotonic
skeleton:
- [pick, panda, b2, spot]
- [place, panda, b2, table]
- [pick, panda, b1, table]
- [place, panda, b1, spot]
