; The seed lesson's lab (§6): pick a box from one surface and place it on another.
(define (domain seed-lab)
  (:requirements :strips :typing :negative-preconditions)
  (:types robot movable surface)
  (:predicates
    (handempty ?r - robot)
    (holding ?r - robot ?b - movable)
    (on ?b - movable ?s - surface))
  (:action pick
    :parameters (?r - robot ?b - movable ?s - surface)
    :precondition (and (handempty ?r) (on ?b ?s))
    :effect (and (holding ?r ?b) (not (handempty ?r)) (not (on ?b ?s))))
  (:action place
    :parameters (?r - robot ?b - movable ?s - surface)
    :precondition (and (holding ?r ?b) (not (on ?b ?s)))
    :effect (and (on ?b ?s) (handempty ?r) (not (holding ?r ?b)))))
