problem: panda_tower3
skeleton:
- [pick, panda, b1, table]
- [place, panda, b1, spot]
- [pick, panda, b2, table]
- [stack, panda, b2, b1]
- [pick, panda, b3, table]
- [stack, panda, b3, b2]
