; Four-operator blocksworld; the hand is free iff (hand-full) is false.
(define (domain blocks)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types block)
  (:predicates
    (on ?x - block ?y - block)
    (ontable ?x - block)
    (clear ?x - block)
    (holding ?x - block)
    (hand-full))

  (:action pickup
    :parameters (?x - block)
    :precondition (and (clear ?x) (ontable ?x) (not (hand-full)))
    :effect (and (holding ?x) (hand-full) (not (ontable ?x)) (not (clear ?x))))

  (:action putdown
    :parameters (?x - block)
    :precondition (holding ?x)
    :effect (and (ontable ?x) (clear ?x) (not (holding ?x)) (not (hand-full))))

  (:action stack
    :parameters (?x - block ?y - block)
    :precondition (and (holding ?x) (clear ?y) (not (= ?x ?y)))
    :effect (and (on ?x ?y) (clear ?x) (not (holding ?x)) (not (clear ?y)) (not (hand-full))))

  (:action unstack
    :parameters (?x - block ?y - block)
    :precondition (and (on ?x ?y) (clear ?x) (not (hand-full)) (not (= ?x ?y)))
    :effect (and (holding ?x) (clear ?y) (hand-full) (not (on ?x ?y)) (not (clear ?x)))))
