# A soda can (cylinder r 3.3 cm, 12 cm tall) goes onto a raised tray.
domain: blocks
robots:
  panda: {model: panda}
obstacles:
  table: {shape: box, size: [0.8, 1.2, 0.04], pose: [0.5, 0.0, -0.02]}
  tray_b: {shape: box, size: [0.2, 0.2, 0.1], pose: [0.45, 0.3, 0.05]}
objects:
  can: {shape: cylinder, size: [0.033, 0.12], pose: [0.5, -0.2, 0.06]}
supports:
  table: {body: table}
  tray: {body: tray_b}
