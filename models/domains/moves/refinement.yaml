# How each action schema of domain.pddl refines (seed §4, Problem 1 (b): R(s) = {q | At(q) in s}).
# moveto is free motion: no object changes mode; its keyframe is where s_k's at fluent puts the robot.
actions:
  moveto: {switch: move, robot: "?r"}
# at(r, c): robot r's joints equal the scene's configuration c (within configuration_tolerance,
# max-norm); went has no geometric meaning: it only names the plan.
fluents:
  at: at
symbolic: [went]
configuration_tolerance: 0.001   # [rad]
