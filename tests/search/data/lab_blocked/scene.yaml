# The seed lab (models/seed_lab) with a 20 cm plug filling the shelf region and a free floor
# region: the shortest plan (pick the box, place it on the shelf) is geometrically infeasible.
domain: ../../../../models/seed_lab
robots:
  r:
    urdf: ../../../../models/robots/point_xy/point_xy.urdf
    base: [0.0, 0.0, 0.035]
    start: [0.1, 0.1]
    gripper: gripper
obstacles:
  table_top: {shape: box, size: [0.3, 0.3, 0.02], pose: [0.15, 0.15, -0.01]}
  shelf_top: {shape: box, size: [0.2, 0.2, 0.02], pose: [0.9, 0.9, -0.01]}
  floor_top: {shape: box, size: [0.3, 0.3, 0.02], pose: [0.15, 0.85, -0.01]}
  disc: {shape: cylinder, size: [0.2, 0.1], pose: [0.5, 0.5, 0.05]}
objects:
  box: {shape: box, size: [0.04, 0.04, 0.04], pose: [0.2, 0.2, 0.02]}
  plug: {shape: box, size: [0.2, 0.2, 0.04], pose: [0.9, 0.9, 0.02]}
supports:
  table: {region: [0.0, 0.0, 0.3, 0.3], height: 0.0}
  shelf: {region: [0.8, 0.8, 1.0, 1.0], height: 0.0}
  floor: {region: [0.0, 0.7, 0.3, 1.0], height: 0.0}
options: {margin: 0.02, steps: 12, substeps: 3}
