# The seed lesson's Problem 1: a planar 2-DOF arm, C = [0, 2π] × [0, 2π] (planar2r_free's limits),
# no obstacles; the named configurations q_start, q1, q2, q3 [rad] (j1, j2) the plan moves through.
domain: moves
robots:
  arm:
    urdf: ../robots/planar2r_free/planar2r_free.urdf
    gripper: tip
    start: [0.5, 0.5]                    # = q_start
configurations:
  arm:
    q_start: [0.5, 0.5]
    q1: [2.0, 1.0]
    q2: [4.0, 5.0]
    q3: [5.5, 2.5]
options: {margin: 0.01, steps: 10, substeps: 1}
