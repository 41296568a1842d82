; Tiny pick-and-place domain: one robot moves one box between surfaces.
(define (domain lab)
  (:requirements :strips :typing)
  (:types robot movable surface - object)
  (:predicates
    (handempty ?r - robot)
    (holding ?r - robot ?o - movable)
    (on ?o - movable ?s - surface))

  (:action pick
    :parameters (?r - robot ?o - movable ?s - surface)
    :precondition (and (handempty ?r) (on ?o ?s))
    :effect (and (holding ?r ?o) (not (handempty ?r)) (not (on ?o ?s))))

  (:action place
    :parameters (?r - robot ?o - movable ?s - surface)
    :precondition (holding ?r ?o)
    :effect (and (on ?o ?s) (handempty ?r) (not (holding ?r ?o)))))
