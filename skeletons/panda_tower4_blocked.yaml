problem: panda_tower4_blocked
skeleton:
- [pick, panda, b5, spot]
- [place, panda, b5, table]
- [pick, panda, b1, table]
- [place, panda, b1, spot]
- [pick, panda, b2, table]
- [stack, panda, b2, b1]
- [pick, panda, b3, table]
- [stack, panda, b3, b2]
- [pick, panda, b4, table]
- [stack, panda, b4, b3]
