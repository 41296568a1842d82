; PDDLStream's kuka kitchen, reduced: wash an item in the sink, then cook it on the stove.
(define (domain kitchen)
  (:requirements :strips :typing)
  (:types robot item surface)
  (:predicates (handempty ?r - robot) (holding ?r - robot ?b - item) (on ?b - item ?s - surface)
               (sink ?s - surface) (stove ?s - surface) (cleaned ?b - item) (cooked ?b - item))
  (:action pick
    :parameters (?r - robot ?b - item ?s - surface)
    :precondition (and (handempty ?r) (on ?b ?s))
    :effect (and (holding ?r ?b) (not (handempty ?r)) (not (on ?b ?s))))
  (:action place
    :parameters (?r - robot ?b - item ?s - surface)
    :precondition (holding ?r ?b)
    :effect (and (on ?b ?s) (handempty ?r) (not (holding ?r ?b))))
  (:action clean
    :parameters (?b - item ?s - surface)
    :precondition (and (on ?b ?s) (sink ?s))
    :effect (cleaned ?b))
  (:action cook
    :parameters (?b - item ?s - surface)
    :precondition (and (on ?b ?s) (stove ?s) (cleaned ?b))
    :effect (and (cooked ?b) (not (cleaned ?b)))))
