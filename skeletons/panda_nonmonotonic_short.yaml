# The shortest symbolic plan: geometrically infeasible (b2 occupies the spot).
problem: panda_nonmonotonic
skeleton:
- [pick, panda, b1, table]
- [place, panda, b1, spot]
