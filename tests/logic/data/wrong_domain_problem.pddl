; Broken on purpose: this problem is for a domain called kitchen, not lab (line 3).
(define (problem elsewhere)
  (:domain kitchen)
  (:objects r - robot box - movable table shelf - surface)
  (:init (handempty r) (on box table))
  (:goal (on box shelf)))
