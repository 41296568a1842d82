problem: panda_home
skeleton:
- [pick, panda, b1, table]
- [place, panda, b1, goal]
- [move, panda, home]
