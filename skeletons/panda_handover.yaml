problem: panda_handover
skeleton:
- [pick, a, b1, table_a]
- [handover, a, b, b1]
- [place, b, b1, goal]
