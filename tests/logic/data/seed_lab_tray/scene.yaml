# models/seed_lab's scene with a tray beside the table (its region on the tray_top slab).
domain: ../../../../models/seed_lab
robots:
  r:
    urdf: ../../../../models/robots/point_xy/point_xy.urdf
    base: [0.0, 0.0, 0.035]
    start: [0.1, 0.1]
    gripper: gripper
obstacles:
  disc: {shape: cylinder, size: [0.2, 0.1], pose: [0.5, 0.5, 0.05]}
  table_top: {shape: box, size: [0.3, 0.3, 0.02], pose: [0.15, 0.15, -0.01]}
  shelf_top: {shape: box, size: [0.2, 0.2, 0.02], pose: [0.9, 0.9, -0.01]}
  tray_top: {shape: box, size: [0.2, 0.2, 0.02], pose: [0.15, 0.85, -0.01]}
objects:
  box: {shape: box, size: [0.04, 0.04, 0.04], pose: [0.2, 0.2, 0.02]}
supports:
  table: {region: [0.0, 0.0, 0.3, 0.3], height: 0.0}
  shelf: {region: [0.8, 0.8, 1.0, 1.0], height: 0.0}
  tray: {region: [0.05, 0.75, 0.25, 0.95], height: 0.0}
options: {margin: 0.02, steps: 12, substeps: 1}
