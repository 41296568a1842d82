# The shortest symbolic plan: geometrically infeasible (no three-box tower fits under the ceiling).
problem: panda_ceiling
skeleton:
- [pick, panda, b2, table]
- [stack, panda, b2, b1]
- [pick, panda, b3, table]
- [stack, panda, b3, b2]
