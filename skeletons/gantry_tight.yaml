problem: gantry_tight
skeleton:
- [pick, g, b, left]
- [place, g, b, goal]
- [pick, g, a, left]
- [place, g, a, goal]
