; Block B must go into the goal region, where block A stands and leaves no room beside it.
(define (problem gantry-blocked)
  (:domain gantry)
  (:objects g - robot a b - block left right goal - region)
  (:init (handempty g) (on a goal) (on b left))
  (:goal (on b goal)))
