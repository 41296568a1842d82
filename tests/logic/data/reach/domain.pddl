; A robot driving between locations over a static road map; home is a domain constant.
(define (domain reach)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types robot location - object)
  (:constants home - location)
  (:predicates
    (at ?r - robot ?l - location)
    (road ?from - location ?to - location)
    (closed ?l - location)
    (visited ?l - location))

  (:action drive
    :parameters (?r - robot ?from - location ?to - location)
    :precondition (and (at ?r ?from) (road ?from ?to) (not (closed ?to)) (not (= ?from ?to)))
    :effect (and (at ?r ?to) (visited ?to) (not (at ?r ?from))))

  (:action return
    :parameters (?r - robot ?from - location)
    :precondition (and (at ?r ?from) (road ?from home) (visited ?from))
    :effect (and (at ?r home) (not (at ?r ?from)))))
