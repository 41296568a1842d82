# The seed lesson's lab (§6): a point robot (joints: its x, y [m]; it cannot lift) slides a box from
# the table's top face to the shelf's, around a disc obstacle, in the plane z = 0.035 m.
robots:
  r:
    urdf: ../robots/point_xy/point_xy.urdf
    base: [0.0, 0.0, 0.035]
    start: [0.1, 0.1]
    gripper: gripper
obstacles:
  disc: {shape: cylinder, size: [0.2, 0.1], pose: [0.5, 0.5, 0.05]}
  table_top: {shape: box, size: [0.3, 0.3, 0.02], pose: [0.15, 0.15, -0.01]}   # the regions lie on these
  shelf_top: {shape: box, size: [0.2, 0.2, 0.02], pose: [0.9, 0.9, -0.01]}
objects:
  box: {shape: box, size: [0.04, 0.04, 0.04], pose: [0.2, 0.2, 0.02]}
supports:
  table: {region: [0.0, 0.0, 0.3, 0.3], height: 0.0}
  shelf: {region: [0.8, 0.8, 1.0, 1.0], height: 0.0}
options: {margin: 0.02, steps: 12, substeps: 1}
