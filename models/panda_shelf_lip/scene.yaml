# ur5_gripper_shelf's scene with the Panda in place of the UR5: the Panda (its own two-finger
# hand) takes a 5 cm box from the table and puts it onto a shelf board 2 cm thick, 20 cm above
# the table, behind a 1 cm thin, 3 cm tall lip along the board's front edge (the edge facing the
# robot), the board between two side panels 35 cm tall. The box stands between the robot and
# the shelf: it must be lifted over the lip. The thin lip and board are what this problem tests.
domain: blocks
robots:
  panda: {model: panda, base: [0.0, 0.0, 0.0]}   # start: the known arm's ready pose
obstacles:
  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.55, 0.0, -0.02]}          # x 0.25-0.85, top at z = 0
  shelf: {shape: box, size: [0.22, 0.36, 0.02], pose: [0.61, 0.0, 0.19]}         # x 0.5-0.72, y ±0.18, z 0.18-0.2
  lip: {shape: box, size: [0.01, 0.36, 0.03], pose: [0.505, 0.0, 0.215]}         # x 0.5-0.51, z 0.2-0.23
  panel_left: {shape: box, size: [0.22, 0.02, 0.35], pose: [0.61, -0.19, 0.175]}  # y -0.2 to -0.18, z 0-0.35
  panel_right: {shape: box, size: [0.22, 0.02, 0.35], pose: [0.61, 0.19, 0.175]}  # y 0.18-0.2
objects:
  b1: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.36, 0.0, 0.025]}           # 11.5 cm in front of the shelf
supports:
  table: {body: table}
  shelf: {body: shelf}      # the board's top face (the lip stands on it, along its front edge)
options: {margin: 0.01, steps: 10, substeps: 1}
