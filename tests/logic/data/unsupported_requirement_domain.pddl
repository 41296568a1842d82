; Broken on purpose: conditional effects are outside lgp's STRIPS fragment (line 3).
(define (domain lab)
  (:requirements :strips :typing :conditional-effects)
  (:types robot movable surface - object)
  (:predicates (handempty ?r - robot) (holding ?r - robot ?o - movable) (on ?o - movable ?s - surface))
  (:action place
    :parameters (?r - robot ?o - movable ?s - surface)
    :precondition (holding ?r ?o)
    :effect (and (when (handempty ?r) (on ?o ?s)) (not (holding ?r ?o)))))
