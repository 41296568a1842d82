problem: panda_side_grasp
skeleton:
- [pick, panda, b1, table]
- [place, panda, b1, goal]
