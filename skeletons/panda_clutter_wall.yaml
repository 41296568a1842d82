problem: panda_clutter_wall
skeleton:
- [pick, panda, a, table]
- [place, panda, a, table]
- [pick, panda, b, table]
- [place, panda, b, table]
- [pick, panda, t, table]
- [place, panda, t, bin]
