problem: panda_ceiling
skeleton:
- [pick, panda, b1, table]
- [place, panda, b1, open]
- [pick, panda, b2, table]
- [stack, panda, b2, b1]
- [pick, panda, b3, table]
- [stack, panda, b3, b2]
