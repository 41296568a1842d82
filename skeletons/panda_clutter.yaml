problem: panda_clutter
skeleton:
- [pick, panda, n1, table]
- [place, panda, n1, table]
- [pick, panda, n2, table]
- [place, panda, n2, table]
- [pick, panda, t, table]
- [place, panda, t, goal]
