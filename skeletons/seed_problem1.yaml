problem: seed_problem1
skeleton:
- [moveto, arm, q_start, q1]
- [moveto, arm, q1, q2]
- [moveto, arm, q2, q3]
