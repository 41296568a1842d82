; The seed lab with the shelf taken by a plug: the box can go there only after the plug moves.
(define (problem box-to-blocked-shelf)
  (:domain seed-lab)
  (:objects r - robot box plug - movable table shelf floor - surface)
  (:init (handempty r) (on box table) (on plug shelf))
  (:goal (on box shelf)))
