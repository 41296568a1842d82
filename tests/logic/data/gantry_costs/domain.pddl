; models/domains/gantry with :action-costs: every pick and place costs 1, so that ranking by
; path cost + action_cost_weight × action cost prefers fewer actions.
(define (domain gantry)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions :action-costs)
  (:types robot block region)
  (:predicates
    (handempty ?r - robot)
    (holding ?r - robot ?b - block)
    (on ?b - block ?s - region))
  (:functions (total-cost) - number)
  (:action pick
    :parameters (?r - robot ?b - block ?s - region)
    :precondition (and (handempty ?r) (on ?b ?s))
    :effect (and (holding ?r ?b) (not (handempty ?r)) (not (on ?b ?s)) (increase (total-cost) 1)))
  (:action place
    :parameters (?r - robot ?b - block ?s - region)
    :precondition (and (holding ?r ?b))
    :effect (and (on ?b ?s) (handempty ?r) (not (holding ?r ?b)) (increase (total-cost) 1))))
