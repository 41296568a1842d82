; The UR5 with its two-jaw gripper puts the box b1 from the table onto the shelf, over its lip.
(define (problem ur5-gripper-shelf)
  (:domain blocks)
  (:objects ur5 - robot b1 - movable table shelf - surface)
  (:init (handempty ur5) (on b1 table) (clear b1))
  (:goal (on b1 shelf)))
