problem: panda_wall
skeleton:
- [pick, panda, b1, table]
- [place, panda, b1, goal]
