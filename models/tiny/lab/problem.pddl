; Move the box from the table to the shelf.
(define (problem box-to-shelf)
  (:domain lab)
  (:objects
    r - robot
    box - movable
    table shelf - surface)
  (:init
    (handempty r)
    (on box table))
  (:goal (on box shelf)))
