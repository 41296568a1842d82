# panda_pick_place, and the arm must end where it starts: at home. The start is the SRDF's default
# pose with the fingers open (0.04 m each), as they are whenever the hand holds nothing: home
# names all nine joints, so it can hold at the start and again at the end.
domain: blocks_home
robots:
  panda:
    model: panda            # example-robot-data
    base: [0.0, 0.0, 0.0]
    start: [0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398, 0.04, 0.04]
configurations:
  panda:
    home: [0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398, 0.04, 0.04]
obstacles:
  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.55, 0.0, -0.02]}
objects:
  b1: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.5, -0.2, 0.025]}
supports:
  table: {body: table}
  goal: {region: [0.45, 0.15, 0.55, 0.25], height: 0.0}
options: {margin: 0.01, steps: 10, substeps: 1}
