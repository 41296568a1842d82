; Boxes on surfaces, moved by several robots with grippers, handed from one gripper to another.
; Which robot reaches what is geometry, not symbols: the trajectory program finds out.
(define (domain handover)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types robot target - object
          movable surface - target)
  (:predicates
    (handempty ?r - robot)
    (holding ?r - robot ?b - movable)
    (on ?b - movable ?s - target))
  (:action pick
    :parameters (?r - robot ?b - movable ?s - target)
    :precondition (and (handempty ?r) (on ?b ?s))
    :effect (and (holding ?r ?b) (not (handempty ?r)) (not (on ?b ?s))))
  (:action place
    :parameters (?r - robot ?b - movable ?s - surface)
    :precondition (and (holding ?r ?b))
    :effect (and (on ?b ?s) (handempty ?r) (not (holding ?r ?b))))
  (:action handover
    :parameters (?from - robot ?to - robot ?b - movable)
    :precondition (and (holding ?from ?b) (handempty ?to) (not (= ?from ?to)))
    :effect (and (holding ?to ?b) (handempty ?from) (not (holding ?from ?b)) (not (handempty ?to)))))
