problem: gantry_dual
skeleton:
- [pick, g, b, left]
- [place, g, b, red]
