; Broken on purpose: the goal names shelf2, which is not an object (line 10).
(define (problem box-to-shelf2)
  (:domain lab)
  (:objects
    r - robot
    box - movable
    table shelf - surface)
  (:init (handempty r) (on box table))
  (:goal
    (on box shelf2)))
