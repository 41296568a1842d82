# The kitchen of PDDLStream's kuka example, on one table in front of a Panda.
robots:
  panda: {model: panda}
obstacles:
  table: {shape: box, size: [0.6, 1.2, 0.04], pose: [0.5, 0.0, -0.02]}
  sink_b: {shape: box, size: [0.15, 0.15, 0.01], pose: [0.45, 0.35, 0.005]}
  stove_b: {shape: box, size: [0.15, 0.15, 0.01], pose: [0.45, -0.35, 0.005]}
  plate_b: {shape: cylinder, size: [0.08, 0.01], pose: [0.65, 0.0, 0.005]}
objects:
  cabbage: {shape: cylinder, size: [0.03, 0.06], pose: [0.4, 0.0, 0.03]}
  radish: {shape: box, size: [0.04, 0.04, 0.06], pose: [0.5, 0.1, 0.03]}
supports:
  table: {body: table}
  sink: {body: sink_b}
  stove: {body: stove_b}
  plate: {body: plate_b}
