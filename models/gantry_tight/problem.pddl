; Two blocks at the left go into a goal region that fits exactly two of them side by side.
(define (problem gantry-tight)
  (:domain gantry)
  (:objects g - robot a b - block left goal - region)
  (:init (handempty g) (on a left) (on b left))
  (:goal (and (on a goal) (on b goal))))
