# How each action schema of domain.pddl refines (seed §4): the mode switch at its keyframe.
actions:
  pick: {switch: grasp, robot: "?r", object: "?b", support: "?s", grasp: point}
  place: {switch: release, robot: "?r", object: "?b", support: "?s", placement: region}
# What the predicates mean geometrically, for the certificate s_k ⊆ Φ(q_k).
fluents:
  "on": "on"            # on(object, support): resting on the support, inside its region
  holding: holding      # holding(robot, object): moving rigidly with the robot's gripper
  handempty: handempty  # handempty(robot): the robot's gripper holds nothing
