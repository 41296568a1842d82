# The seed lesson's lab (§6) in the plane z = 0.02 m: a point robot takes a box from the
# table to the shelf around a disc obstacle. The robot's two joint values are its x and y [m].
robots:
  r:
    urdf: ../robots/point_xy/point_xy.urdf
    base: [0.0, 0.0, 0.02]
    start: [0.1, 0.1]
    gripper: gripper
obstacles:
  disc: {shape: cylinder, size: [0.2, 0.1], pose: [0.5, 0.5, 0.05]}
objects:
  box: {shape: box, size: [0.04, 0.04, 0.04], pose: [0.2, 0.2, 0.02]}
supports:
  table: {region: [0.0, 0.0, 0.3, 0.3], height: 0.0}
  shelf: {region: [0.8, 0.8, 1.0, 1.0], height: 0.0}
options: {margin: 0.02, steps: 12, substeps: 1}
