; As models/domains/blocks, its top grasp at a free depth (refinement.yaml: grasps).
(define (domain blocks_top)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types robot target - object
          movable surface - target)
  (:predicates
    (handempty ?r - robot)
    (holding ?r - robot ?b - movable)
    (on ?b - movable ?s - target)
    (clear ?t - target))
  (:action pick
    :parameters (?r - robot ?b - movable ?s - target)
    :precondition (and (handempty ?r) (on ?b ?s) (clear ?b))
    :effect (and (holding ?r ?b) (clear ?s) (not (handempty ?r)) (not (on ?b ?s))))
  (:action place
    :parameters (?r - robot ?b - movable ?s - surface)
    :precondition (and (holding ?r ?b))
    :effect (and (on ?b ?s) (handempty ?r) (not (holding ?r ?b))))
  (:action stack
    :parameters (?r - robot ?b - movable ?c - movable)
    :precondition (and (holding ?r ?b) (clear ?c) (not (= ?b ?c)))
    :effect (and (on ?b ?c) (handempty ?r) (not (holding ?r ?b)) (not (clear ?c)))))
