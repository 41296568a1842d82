; The hand compilation of models/gantry_dual's disjunctive goal, from before lgp read (or ...)
; (tests/logic/test_logic_formulas.py compares the two).
; The gantry domain with the disjunctive goal "a block in red OR in green", compiled by hand into
; STRIPS: two purely symbolic actions (no mode switch in refinement.yaml) make (done) true once
; a (wanted ?b) block stands in red or in green.
(define (domain gantry-dual)
  (:requirements :strips :typing :negative-preconditions)
  (:types robot block region)
  (:constants red green - region)
  (:predicates
    (handempty ?r - robot)
    (holding ?r - robot ?b - block)
    (on ?b - block ?s - region)
    (wanted ?b - block)
    (done))
  (:action pick
    :parameters (?r - robot ?b - block ?s - region)
    :precondition (and (handempty ?r) (on ?b ?s))
    :effect (and (holding ?r ?b) (not (handempty ?r)) (not (on ?b ?s))))
  (:action place
    :parameters (?r - robot ?b - block ?s - region)
    :precondition (and (holding ?r ?b))
    :effect (and (on ?b ?s) (handempty ?r) (not (holding ?r ?b))))
  (:action accept-red
    :parameters (?b - block)
    :precondition (and (wanted ?b) (on ?b red))
    :effect (done))
  (:action accept-green
    :parameters (?b - block)
    :precondition (and (wanted ?b) (on ?b green))
    :effect (done)))
