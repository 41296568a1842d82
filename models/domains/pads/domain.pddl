; A token moved between pads by a robot with a point (suction-like) grasp.
(define (domain pads)
  (:requirements :strips :typing :negative-preconditions)
  (:types robot token pad)
  (:predicates
    (handempty ?r - robot)
    (holding ?r - robot ?t - token)
    (on ?t - token ?p - pad))
  (:action pick
    :parameters (?r - robot ?t - token ?p - pad)
    :precondition (and (handempty ?r) (on ?t ?p))
    :effect (and (holding ?r ?t) (not (handempty ?r)) (not (on ?t ?p))))
  (:action place
    :parameters (?r - robot ?t - token ?p - pad)
    :precondition (and (holding ?r ?t) (not (on ?t ?p)))
    :effect (and (on ?t ?p) (handempty ?r) (not (holding ?r ?t)))))
