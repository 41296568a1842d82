problem: ur5_pick_place
skeleton:
- [pick, ur5, b1, table]
- [place, ur5, b1, goal]
