problem: gantry_blocked
skeleton:
- [pick, g, a, goal]
- [place, g, a, right]
- [pick, g, b, left]
- [place, g, b, goal]
