; Broken on purpose: the (:predicates ...) list is not closed, so line 7 is read as a predicate.
(define (domain lab)
  (:requirements :strips :typing)
  (:types robot movable surface - object)
  (:predicates (handempty ?r - robot) (holding ?r - robot ?o - movable) (on ?o - movable ?s - surface)

  (:action pick
    :parameters (?r - robot ?o - movable ?s - surface)
    :precondition (and (handempty ?r) (on ?o ?s))
    :effect (and (holding ?r ?o) (not (handempty ?r)) (not (on ?o ?s)))))
