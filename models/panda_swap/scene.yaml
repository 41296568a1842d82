# Swap two boxes between two pads that each fit one box: one must wait on the table.
domain: blocks
robots:
  panda: {model: panda}
obstacles:
  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.5, 0.0, -0.02]}
  pad_l: {shape: box, size: [0.08, 0.08, 0.01], pose: [0.5, 0.2, 0.005]}
  pad_r: {shape: box, size: [0.08, 0.08, 0.01], pose: [0.5, -0.2, 0.005]}
objects:
  a: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.5, 0.2, 0.035]}
  b: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.5, -0.2, 0.035]}
supports:
  table: {body: table}
  left: {body: pad_l}
  right: {body: pad_r}
