# As models/domains/blocks, the top grasp's gripper frame 1 to 3 cm below the top face (the
# Panda's palm sits 3.7 cm above its frame: at the centre of an 8 cm cylinder it would press on
# its top face).
actions:
  pick: {switch: grasp, robot: "?r", object: "?b", support: "?s", grasp: top}
  place: {switch: release, robot: "?r", object: "?b", support: "?s", placement: region}
  stack: {switch: release, robot: "?r", object: "?b", support: "?c", placement: stack}
fluents:
  "on": "on"
  holding: holding
  handempty: handempty
symbolic: [clear]
grasps:
  top: {depth: [0.01, 0.03]}   # [m] of the gripper frame below the top face
