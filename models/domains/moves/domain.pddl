; The seed lesson's Problem 1: a robot moves between named configurations, nothing else.
; The lesson's action MoveTo(q) = <{}, {At(q)}, {At(q') | q' in C}>: no precondition, adds At(q)
; and deletes every other At. STRIPS has no quantified or conditional effects, so "every other
; At" cannot be written as a delete list; but the lesson's states hold exactly one At (its (a)),
; so deleting every other At deletes the one At(q') that holds. moveto(?r ?from ?to) is MoveTo(?to)
; with that q' named: its precondition (at ?r ?from) only binds ?from to the configuration the
; robot is at (it always holds for one ?from, so MoveTo keeps "no precondition"), and its effects
; add (at ?r ?to) and delete (at ?r ?from). (went ?r ?from ?to) records the move, so that a goal
; can name the plan itself (the lesson's MoveTo(q1), MoveTo(q2), MoveTo(q3)); it means nothing
; geometrically (refinement.yaml declares it symbolic-only).
(define (domain moves)
  (:requirements :strips :typing :equality)
  (:types robot conf)
  (:predicates
    (at ?r - robot ?c - conf)
    (went ?r - robot ?from - conf ?to - conf))
  (:action moveto
    :parameters (?r - robot ?from - conf ?to - conf)
    :precondition (and (at ?r ?from) (not (= ?from ?to)))
    :effect (and (at ?r ?to) (went ?r ?from ?to) (not (at ?r ?from)))))
