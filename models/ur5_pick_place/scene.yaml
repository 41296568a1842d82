# The UR5 with a suction tool (a frame 5 cm past tool0, declared here) moves a 5 cm box 40 cm.
domain: blocks
robots:
  ur5:
    model: ur5
    base: [0.0, 0.0, 0.0]
    start: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
    gripper: suction
    tool: {parent: tool0, pose: [0.0, 0.0, 0.05]}
    grasp_depth: 0.0        # the tool frame sits on the grasped face
obstacles:
  table: {shape: box, size: [0.6, 1.0, 0.04], pose: [0.55, 0.0, -0.02]}
objects:
  b1: {shape: box, size: [0.05, 0.05, 0.05], pose: [0.5, -0.2, 0.025]}
supports:
  table: {body: table}
  goal: {region: [0.45, 0.15, 0.55, 0.25], height: 0.0}
options: {margin: 0.01, steps: 10, substeps: 1}
