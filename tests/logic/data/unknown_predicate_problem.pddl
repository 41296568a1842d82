; Broken on purpose: onn is not a predicate of the lab domain (line 9).
(define (problem typo)
  (:domain lab)
  (:objects
    r - robot
    box - movable
    table shelf - surface)
  (:init (handempty r)
    (onn box table))
  (:goal (on box shelf)))
