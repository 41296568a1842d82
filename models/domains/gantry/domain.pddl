; Blocks on regions of the ground, moved by a gantry with a parallel gripper (after PDDLStream's
; continuous_tamp). Regions carry any number of blocks: whether another fits is geometry's question.
; :disjunctive-preconditions lets a problem's goal say "in red or in green" (gantry_dual).
(define (domain gantry)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions)
  (:types robot block region)
  (:predicates
    (handempty ?r - robot)
    (holding ?r - robot ?b - block)
    (on ?b - block ?s - region))
  (:action pick
    :parameters (?r - robot ?b - block ?s - region)
    :precondition (and (handempty ?r) (on ?b ?s))
    :effect (and (holding ?r ?b) (not (handempty ?r)) (not (on ?b ?s))))
  (:action place
    :parameters (?r - robot ?b - block ?s - region)
    :precondition (and (holding ?r ?b))
    :effect (and (on ?b ?s) (handempty ?r) (not (holding ?r ?b)))))
