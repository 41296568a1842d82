problem: panda_pick_place
skeleton:
- [pick, panda, b1, table]
- [place, panda, b1, goal]
