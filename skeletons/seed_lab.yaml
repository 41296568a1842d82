problem: seed_lab
skeleton:
- [pick, r, box, table]
- [place, r, box, shelf]
